/// @file
/// The validation run: format by the first character, schema from the first line, rows
/// parsed and checked block by block on worker threads, results merged in file order.
#include "validate/validation.hpp"

#include "validate/block_reader.hpp"
#include "validate/csv_reader.hpp"
#include "validate/input_error.hpp"
#include "validate/jsonl_reader.hpp"
#include "validate/parallel_blocks.hpp"
#include "validate/row_tally.hpp"

#include <algorithm>
#include <memory>

namespace rotproof::validate {

schema for_each_row_block(const row_stream& stream, input_format& format,
                          const std::function<void(const schema&)>& schema_ready,
                          const std::function<merge_step(std::vector<row>&&)>& per_block) {
  block_reader reader(stream.path);
  std::string first;
  bool unterminated = false;
  if (!reader.first_line(first, unterminated)) throw input_error(1, 0, "empty file (expected a header line or JSON objects)");
  const std::size_t start = first.find_first_not_of(" \t");
  format = start != std::string::npos && first[start] == '{' ? input_format::jsonl : input_format::csv;

  schema s;
  std::unique_ptr<jsonl_parser> json;
  std::vector<row> first_rows;
  if (format == input_format::csv) {
    s = make_schema(split_csv_header(first, 1), stream.naming, 1);
  } else {
    s = make_schema(jsonl_keys(first, 1, unterminated), stream.naming, 1, {"exact"});
    json = std::make_unique<jsonl_parser>(s);
    first_rows.emplace_back();
    json->parse(first, 1, first_rows.back(), unterminated);
  }
  if (schema_ready) schema_ready(s);

  long rows = static_cast<long>(first_rows.size());
  if (!first_rows.empty()) per_block(std::move(first_rows))(0);
  long lines = 1;  // lines before the next block: the header, or the first object
  // A worker's result: its rows' merge step, how many lines it read, or the error it met
  // (with the line within the block).
  struct block_done {
    long lines = 0;
    merge_step merge;
    std::optional<input_error> error;
  };
  const auto work = [&](text_block& block) {
    block_done done;
    std::vector<row> parsed;
    parsed.reserve(block.data.size() / 64 + 1);
    try {
      for_each_line(block, [&](std::string_view line, long number, bool last_unterminated) {
        parsed.emplace_back();
        if (json) json->parse(line, number, parsed.back(), last_unterminated);
        else parse_csv_row(line, number, s, parsed.back(), last_unterminated);
      });
    } catch (const input_error& e) {
      done.error = e;
      return done;
    }
    done.lines = static_cast<long>(parsed.size());
    done.merge = per_block(std::move(parsed));
    return done;
  };
  process_blocks(reader, stream.threads, work, [&](block_done&& done) {
    if (done.error) throw input_error(done.error->line + lines, done.error->column, done.error->reason);
    done.merge(lines);
    lines += done.lines;
    rows += done.lines;
    if (stream.progress && reader.size() > 0)
      stream.progress(static_cast<double>(reader.consumed()) / static_cast<double>(reader.size()));
  });
  if (rows == 0) throw input_error(2, 0, "no data rows (the file has only a header)");
  return s;
}

validation_summary run_validation(const validation_request& request,
                                  const std::function<void(const schema&, input_format)>& schema_ready,
                                  const std::function<void(const row_outcome&)>& sink) {
  validation_summary summary;
  std::unique_ptr<row_checker> checker;
  bool checker_schema_has_family = false;
  input_format format = input_format::csv;
  const angle_naming naming = request.angles_named ? angle_naming{request.angle_columns, false, false}
                                                  : angle_naming{request.options.conv.angle_names, false, true};
  const row_stream stream{request.path, naming, request.threads, request.progress};
  for_each_row_block(
      stream, format,
      [&](const schema& s) {
        checker = std::make_unique<row_checker>(s, request.options);
        checker_schema_has_family = s.has_family;
        summary.matrix_size = s.matrix_size;
        if (schema_ready) schema_ready(s, format);
      },
      [&](std::vector<row>&& rows) -> merge_step {
        auto block = std::make_shared<checked_block>();
        for (const row& r : rows) check_into(*checker, r, checker_schema_has_family, *block);
        return [block, &summary, &sink](long offset) {
          block->tally.merge_into(summary, offset);
          for (row_outcome& o : block->kept) {
            o.line += offset;
            sink(o);
          }
        };
      });
  return summary;
}

}  // namespace rotproof::validate
