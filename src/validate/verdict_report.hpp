/// @file
/// Writes validate's verdicts as they come, in text or JSON: each failure with its line,
/// check, expected (exact when known), found and error; the likely causes; notes; then the
/// file's causes at a glance, failing rows by family, and a summary.
#pragma once

#include "validate/cause_summary.hpp"
#include "validate/checks.hpp"
#include "validate/columns.hpp"
#include "validate/input_error.hpp"
#include "validate/validation.hpp"

#include <functional>
#include <limits>
#include <ostream>
#include <string>

namespace rotproof::validate {

class verdict_writer {
 public:
  /// json: one JSON document ({"input", "convention", "angles", "tolerance", "failures": [...],
  /// "notes": [...], "causes": [...], "unexplained": {...}, "families": [...], "summary": {...}})
  /// streamed as rows come; else text lines, the first `show_rows` failing rows in detail.
  verdict_writer(std::ostream& out, bool json, const check_options& options, std::string input_name,
                 long show_rows = std::numeric_limits<long>::max());
  /// Rows named by something other than their line: word "row" for arrays (0-based indices),
  /// detail(n) (when set) added in parentheses, as "row 17 (pole: 90, 90, 0)". The hints at
  /// command-line flags (--show, --format, --canonical) are then worded for an API.
  void name_rows(std::string word, std::function<std::string(long)> detail = {});
  void begin(const schema& s);
  void row(const row_outcome& outcome);
  /// all_causes: the causes of every failing row when not every row was handed to row() (arrays
  /// with a cap on the rows kept); by default those of the rows seen.
  void end(const validation_summary& summary, const cause_summary* all_causes = nullptr);
  /// Bad input met after (or before) begin(): in JSON the document is still closed, with an
  /// "error" object ({"line", "column", "message"}) in place of "summary", so a consumer
  /// never reads half a document. Text output has nothing to add (the error goes to stderr).
  void abort(const input_error& error);

  static constexpr long notes_shown = 20;   ///< text: notes listed before "... more"
  static constexpr long notes_in_json = 1000;

 private:
  void text_row(const row_outcome& o);
  std::string label(long n) const;
  void write_json_head();
  std::ostream& out_;
  bool json_;
  check_options options_;
  std::string input_;
  long show_rows_;
  bool begun_ = false;
  long failures_written_ = 0;
  long failing_rows_ = 0;
  long notes_seen_ = 0;
  std::string notes_json_;
  cause_summary causes_;
  std::string row_word_ = "line";
  std::function<std::string(long)> row_detail_;
  bool cli_hints_ = true;
};

/// The note validate gives when it took the angle columns by position.
std::string angles_by_position_note(const schema& s, const convention& conv);

}  // namespace rotproof::validate
