/// @file
/// Writes validate's verdicts as they come, in text or JSON: each failure with its line,
/// check, expected (exact when known), found and error; the likely cause; notes; a summary.
#pragma once

#include "validate/checks.hpp"
#include "validate/input_error.hpp"
#include "validate/validation.hpp"

#include <ostream>
#include <string>

namespace rotproof::validate {

class verdict_writer {
 public:
  /// json: one JSON document ({"convention", "tolerance", "failures": [...], "notes": [...],
  /// "summary": {...}}) streamed as rows come; else text lines.
  verdict_writer(std::ostream& out, bool json, const check_options& options, std::string input_name);
  void begin();
  void row(const row_outcome& outcome);
  void end(const validation_summary& summary);
  /// Bad input met after (or before) begin(): in JSON the document is still closed, with an
  /// "error" object ({"line", "column", "message"}) in place of "summary", so a consumer
  /// never reads half a document. Text output has nothing to add (the error goes to stderr).
  void abort(const input_error& error);

  static constexpr long notes_shown = 20;   ///< text: notes listed before "... more"
  static constexpr long notes_in_json = 1000;

 private:
  std::ostream& out_;
  bool json_;
  check_options options_;
  std::string input_;
  bool begun_ = false;
  long failures_written_ = 0;
  long notes_seen_ = 0;
  std::string notes_json_;
};

}  // namespace rotproof::validate
