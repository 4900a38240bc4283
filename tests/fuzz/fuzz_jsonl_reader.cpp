/// @file
/// libFuzzer target of the JSON Lines reader: any bytes as a file (the first object fixes the
/// keys); the only acceptable failure is an input_error.
#include "validate/block_reader.hpp"
#include "validate/columns.hpp"
#include "validate/input_error.hpp"
#include "validate/jsonl_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotproof::validate;
  text_block block;
  block.data.assign(reinterpret_cast<const char*>(data), size);
  block.unterminated = !block.data.empty() && block.data.back() != '\n';
  try {
    schema s;
    std::unique_ptr<jsonl_parser> parser;
    for_each_line(block, [&](std::string_view line, long number, bool unterminated) {
      if (!parser) {
        s = make_schema(jsonl_keys(line, number, unterminated), angle_naming{{"heading", "attitude", "bank"}, false},
                        number, {"exact"});
        parser = std::make_unique<jsonl_parser>(s);
      }
      row r;
      parser->parse(line, number, r, unterminated);
    });
  } catch (const input_error&) {
  }
  return 0;
}
