/// @file
/// validate on arrays: rows gathered from the arrays, checked by the row checker of the file
/// path on several threads, tallied and diagnosed the same way; the text validate prints.
#include "validate/arrays.hpp"

#include "validate/array_rows.hpp"
#include "validate/row_tally.hpp"
#include "validate/verdict_report.hpp"

#include <memory>
#include <sstream>

namespace rotproof::validate {

array_validation validate_arrays(const rotation_arrays& input, const check_options& options, unsigned threads,
                                 long keep_rows) {
  array_validation result;
  result.layout = array_schema(input, options.conv);
  const schema& s = result.layout;
  result.summary.matrix_size = s.matrix_size;
  const row_checker checker(s, options);
  for_each_array_chunk(input.rows, threads, [&](long begin, long end) -> merge_step {
    auto block = std::make_shared<checked_block>();
    row r;
    for (long i = begin; i < end; ++i) {
      gather_row(input, s, i, r);
      check_into(checker, r, s.has_family, *block);
    }
    return [block, &result, keep_rows](long offset) {
      block->tally.merge_into(result.summary, offset);
      for (row_outcome& o : block->kept) {
        if (o.failed() && has_numeric_failure(o)) result.causes.add(o);
        if (static_cast<long>(result.reported.size()) < keep_rows) result.reported.push_back(std::move(o));
      }
    };
  });
  return result;
}

std::string verdict_text(const array_validation& result, const check_options& options, long show_rows) {
  return verdict_text(result, options, show_rows, {});
}

std::string verdict_text(const array_validation& result, const check_options& options, long show_rows,
                         const std::function<std::string(long)>& row_detail) {
  std::ostringstream out;
  verdict_writer writer(out, false, options, "arrays", show_rows);
  writer.name_rows("row", row_detail);
  writer.begin(result.layout);
  for (const row_outcome& o : result.reported) writer.row(o);
  writer.end(result.summary, &result.causes);
  return out.str();
}

}  // namespace rotproof::validate
