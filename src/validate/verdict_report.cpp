/// @file
/// Text and JSON verdicts; numbers with 17 significant digits so nothing is lost in printing.
#include "validate/verdict_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace rotproof::validate {
namespace {

std::string number(double x) { return std::isfinite(x) ? fmt::format("{:.17g}", x) : (x > 0 ? "inf" : "-inf"); }
// JSON has no infinity: an overflowed error (inputs near 1e308 squared) is written as a string.
nlohmann::ordered_json json_number(double x) {
  if (std::isfinite(x)) return x;
  return x > 0 ? "inf" : "-inf";
}

}  // namespace

verdict_writer::verdict_writer(std::ostream& out, bool json, const check_options& options, std::string input_name)
    : out_(out), json_(json), options_(options), input_(std::move(input_name)) {}

void verdict_writer::begin() {
  if (!json_) return;
  begun_ = true;
  nlohmann::ordered_json head{{"input", input_},
                              {"convention", options_.conv.full_id()},
                              {"angles", options_.degrees ? "deg" : "rad"},
                              {"tolerance", options_.tolerance}};
  std::string text = head.dump();
  text.pop_back();  // the closing brace: failures follow
  out_ << text << ",\"failures\":[";
}

void verdict_writer::row(const row_outcome& o) {
  for (const std::string& note : o.notes) {
    ++notes_seen_;
    if (json_) {
      if (notes_seen_ <= notes_in_json)
        notes_json_ += (notes_json_.empty() ? "" : ",\n") + nlohmann::ordered_json{{"line", o.line}, {"note", note}}.dump();
    } else if (notes_seen_ <= notes_shown) {
      out_ << "line " << o.line << ": note: " << note << "\n";
    }
  }
  for (const failure& f : o.failures) {
    if (json_) {
      nlohmann::ordered_json j{{"line", o.line}, {"check", check_name(f.kind)}, {"entry", f.item},
                               {"expected", json_number(f.expected)}};
      if (!f.expected_exact.empty()) j["expected_exact"] = f.expected_exact;
      j["found"] = json_number(f.found);
      j["error"] = json_number(f.error);
      if (!o.cause.empty()) j["cause"] = o.cause;
      out_ << (failures_written_++ ? ",\n" : "\n") << j.dump();
    } else {
      const bool exact_differs = !f.expected_exact.empty() && f.expected_exact != number(f.expected);
      out_ << "line " << o.line << ": FAIL " << check_name(f.kind) << " " << f.item << ": expected "
           << (exact_differs ? f.expected_exact + " = " : "") << number(f.expected) << ", found " << number(f.found)
           << ", error " << fmt::format("{:.3g}", f.error) << "\n";
    }
  }
  if (!json_ && o.failed()) {
    if (!o.cause.empty()) out_ << "line " << o.line << ": likely cause: " << o.cause << "\n";
    else out_ << "line " << o.line << ": likely cause: none found (no single known mistake explains the values)\n";
  }
}

void verdict_writer::end(const validation_summary& s) {
  if (json_) {
    nlohmann::ordered_json summary{{"rows", s.rows},
                                   {"passed", s.passed},
                                   {"failed", s.failed},
                                   {"largest_error", json_number(s.max_error)},
                                   {"largest_error_line", s.max_error_line},
                                   {"notes", s.notes},
                                   {"precise_rows", s.precise_rows}};
    if (s.matrix_size == 4) summary["translation_rows"] = s.translation_rows;
    out_ << (failures_written_ ? "\n" : "") << "],\"notes\":[" << notes_json_ << "],\"summary\":" << summary.dump() << "}\n";
    return;
  }
  if (notes_seen_ > notes_shown) out_ << "... " << notes_seen_ - notes_shown << " more notes\n";
  out_ << "rows: " << s.rows << ", passed: " << s.passed << ", failed: " << s.failed << ", largest error: "
       << fmt::format("{:.3g}", s.max_error) << " at line " << s.max_error_line << "\n";
  if (s.notes > 0)
    out_ << "notes: " << s.notes << " (angles outside the canonical ranges or another free angle at a singularity; "
         << "not failures, --canonical makes them failures)\n";
  if (s.matrix_size == 4)
    out_ << "4x4 matrices: rotation block and bottom row checked; translation column (m03 m13 m23) non-zero in "
         << s.translation_rows << " rows (reported, not judged)\n";
  if (s.precise_rows > 0)
    out_ << "precise rechecks: " << s.precise_rows << " rows had a verdict within rounding of the tolerance, decided in CLN\n";
}

void verdict_writer::abort(const input_error& error) {
  if (!json_) return;
  if (!begun_) begin();
  const nlohmann::ordered_json why{{"line", error.line}, {"column", error.column}, {"message", error.reason}};
  out_ << (failures_written_ ? "\n" : "") << "],\"notes\":[" << notes_json_ << "],\"error\":" << why.dump() << "}\n";
}

}  // namespace rotproof::validate
