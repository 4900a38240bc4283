/// @file
/// The file's causes at a glance: per cause its rows, first lines and the range of its measure;
/// the rows no cause explains; failing rows by stress family.
#pragma once

#include "validate/checks.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotproof::validate {

struct cause_tally {
  long rows = 0;
  std::vector<long> first_lines;  ///< at most cause_summary::lines_kept
  double low = 0, high = 0;       ///< range of the measure over the rows (when it has one)
  bool measured = false;
  std::string text;               ///< the rows' text while every row has the same one
  bool same_text = true;
};

class cause_summary {
 public:
  static constexpr std::size_t lines_kept = 5;
  /// Counts a failing row (rows in file order, so the first lines are the file's first).
  void add(const row_outcome& failing);
  const cause_tally& of(cause_kind kind) const { return by_kind_[static_cast<std::size_t>(kind)]; }
  const cause_tally& unexplained() const { return unexplained_; }
  bool empty() const;
  /// "the third angle forced to 0 near, not at, the pole; 1.2e-07 to 0.026 degrees from the pole"
  static std::string describe(cause_kind kind, const cause_tally& tally);

 private:
  std::array<cause_tally, cause_kind_count> by_kind_{};
  cause_tally unexplained_;
};

}  // namespace rotproof::validate
