/// @file
/// The counters of a run of checked rows (passed, failed, notes, largest error, per family),
/// summed per block on a worker thread and merged into the summary in order: one tally for
/// files and for arrays.
#pragma once

#include "validate/checks.hpp"
#include "validate/validation.hpp"

#include <string_view>
#include <vector>

namespace rotproof::validate {

struct row_tally {
  long rows = 0, failed = 0, notes = 0, precise = 0, translation = 0;
  double max_error = 0;
  long max_line = 0;  ///< the line (or index) of the largest error; meaningful once rows > 0
  std::vector<validation_summary::family_count> families;

  /// Counts one checked row; family is the row's label (counted only when count_family).
  void add(const row_outcome& o, std::string_view family, bool count_family);
  /// Adds this block's counts to summary, its lines shifted by line_offset. Blocks are merged in
  /// order, so the first of equal largest errors wins, as a serial run gives.
  void merge_into(validation_summary& summary, long line_offset) const;
};

/// A block of rows checked: their tally and the outcomes worth reporting (failed or with notes).
struct checked_block {
  row_tally tally;
  std::vector<row_outcome> kept;
};
/// Checks r and counts it into block: the one step of files and arrays alike.
void check_into(const row_checker& checker, const row& r, bool count_family, checked_block& block);

/// A failing row that fails more than --canonical's checks: one that a cause is sought for.
bool has_numeric_failure(const row_outcome& o);

}  // namespace rotproof::validate
