/// @file
/// Counting checked rows and merging the counts of blocks in order.
#include "validate/row_tally.hpp"

#include <algorithm>
#include <string>

namespace rotproof::validate {
namespace {

// Adds to the count of a family (a handful per input: a linear search is enough).
void tally_family(std::vector<validation_summary::family_count>& list, std::string_view family, long rows, long failed) {
  auto it = std::find_if(list.begin(), list.end(), [&](const auto& f) { return f.family == family; });
  if (it == list.end()) it = list.insert(list.end(), {std::string(family), 0, 0});
  it->rows += rows;
  it->failed += failed;
}

}  // namespace

void row_tally::add(const row_outcome& o, std::string_view family, bool count_family) {
  ++rows;
  if (o.failed()) ++failed;
  notes += static_cast<long>(o.notes.size());
  if (o.precise) ++precise;
  if (o.translation) ++translation;
  if (o.max_error > max_error || rows == 1) {
    max_error = o.max_error;
    max_line = o.line;
  }
  if (count_family) tally_family(families, family, 1, o.failed() ? 1 : 0);
}

void row_tally::merge_into(validation_summary& summary, long line_offset) const {
  for (const auto& f : families) tally_family(summary.families, f.family, f.rows, f.failed);
  if (rows > 0 && (max_error > summary.max_error || summary.rows == 0)) {
    summary.max_error = max_error;
    summary.max_error_line = max_line + line_offset;
  }
  summary.rows += rows;
  summary.failed += failed;
  summary.passed += rows - failed;
  summary.notes += notes;
  summary.precise_rows += precise;
  summary.translation_rows += translation;
}

void check_into(const row_checker& checker, const row& r, bool count_family, checked_block& block) {
  row_outcome o = checker.check(r);
  block.tally.add(o, r.family, count_family);
  if (o.failed() || !o.notes.empty()) block.kept.push_back(std::move(o));
}

bool has_numeric_failure(const row_outcome& o) {
  for (const failure& f : o.failures)
    if (f.kind != check_kind::canonical_range && f.kind != check_kind::free_angle) return true;
  return false;
}

}  // namespace rotproof::validate
