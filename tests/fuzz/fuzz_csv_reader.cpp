/// @file
/// libFuzzer target of the CSV reader: any bytes as a file (header, then rows); the only
/// acceptable failure is an input_error.
#include "validate/block_reader.hpp"
#include "validate/columns.hpp"
#include "validate/csv_reader.hpp"
#include "validate/input_error.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotproof::validate;
  text_block block;
  block.data.assign(reinterpret_cast<const char*>(data), size);
  block.unterminated = !block.data.empty() && block.data.back() != '\n';
  for (bool any_names : {false, true}) {
    try {
      schema s;
      bool have_schema = false;
      for_each_line(block, [&](std::string_view line, long number, bool unterminated) {
        if (!have_schema) {
          if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
          s = make_schema(split_csv_header(line, number), angle_naming{{"heading", "attitude", "bank"}, any_names}, number);
          have_schema = true;
          return;
        }
        row r;
        parse_csv_row(line, number, s, r, unterminated);
      });
    } catch (const input_error&) {
    }
  }
  return 0;
}
