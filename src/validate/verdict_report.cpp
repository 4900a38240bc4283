/// @file
/// Text and JSON verdicts; numbers with 17 significant digits so nothing is lost in printing.
#include "validate/verdict_report.hpp"

#include "validate/row_tally.hpp"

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

std::string joined_causes(const row_outcome& o) {
  std::string out;
  for (const cause& c : o.causes) out += (out.empty() ? "" : "; ") + c.text;
  return out;
}

std::string line_list(const std::vector<long>& lines, long rows) {
  std::string out;
  for (long l : lines) out += (out.empty() ? "" : ", ") + std::to_string(l);
  if (rows > static_cast<long>(lines.size())) out += ", ...";
  return out;
}

nlohmann::ordered_json tally_json(const cause_tally& t) {
  nlohmann::ordered_json j{{"rows", t.rows}, {"lines", t.first_lines}};
  return j;
}

}  // namespace

std::string angles_by_position_note(const schema& s, const convention& conv) {
  return fmt::format("angle columns taken by position: {}, {}, {} as {}, {}, {} (the three columns of no other role, in "
                     "file order; --angle-columns names them)",
                     s.angle_names[0], s.angle_names[1], s.angle_names[2], conv.angle_names[0], conv.angle_names[1],
                     conv.angle_names[2]);
}

verdict_writer::verdict_writer(std::ostream& out, bool json, const check_options& options, std::string input_name,
                               long show_rows)
    : out_(out), json_(json), options_(options), input_(std::move(input_name)), show_rows_(show_rows) {}

void verdict_writer::name_rows(std::string word, std::function<std::string(long)> detail) {
  row_word_ = std::move(word);
  cli_hints_ = false;
  row_detail_ = std::move(detail);
}

std::string verdict_writer::label(long n) const {
  std::string text = row_word_ + " " + std::to_string(n);
  if (row_detail_) text += " (" + row_detail_(n) + ")";
  return text;
}

void verdict_writer::begin(const schema& s) {
  begun_ = true;
  const std::string position_note = s.angles_by_position ? angles_by_position_note(s, options_.conv) : "";
  if (!json_) {
    if (!position_note.empty()) out_ << "note: " << position_note << "\n";
    return;
  }
  if (!position_note.empty()) notes_json_ = nlohmann::ordered_json{{"line", 1}, {"note", position_note}}.dump();
  write_json_head();
}

void verdict_writer::write_json_head() {
  nlohmann::ordered_json head{{"input", input_},
                              {"convention", options_.conv.full_id()},
                              {"angles", options_.degrees ? "deg" : "rad"},
                              {"tolerance", options_.tolerance}};
  std::string text = head.dump();
  text.pop_back();  // the closing brace: failures follow
  out_ << text << ",\"failures\":[";
}

void verdict_writer::text_row(const row_outcome& o) {
  // One line per failing check, at its largest error: a row of nine wrong entries stays readable.
  for (std::size_t i = 0; i < o.failures.size(); ++i) {
    const failure& f = o.failures[i];
    bool largest = true;
    long others = 0;
    for (std::size_t j = 0; j < o.failures.size(); ++j) {
      const failure& g = o.failures[j];
      if (g.kind != f.kind || j == i) continue;
      ++others;
      if (g.error > f.error || (g.error == f.error && j < i)) largest = false;
    }
    if (!largest) continue;
    const bool exact_differs = !f.expected_exact.empty() && f.expected_exact != number(f.expected);
    out_ << label(o.line) << ": FAIL " << check_name(f.kind) << " " << f.item << ": expected "
         << (exact_differs ? f.expected_exact + " = " : "") << number(f.expected) << ", found " << number(f.found)
         << ", error " << fmt::format("{:.3g}", f.error);
    if (f.allowed != options_.tolerance) out_ << fmt::format(" (allowed {:.3g})", f.allowed);
    if (others > 0) out_ << " (and " << others << " more " << (others == 1 ? "entry" : "entries") << ")";
    out_ << "\n";
  }
  if (!o.causes.empty()) out_ << label(o.line) << ": likely cause: " << joined_causes(o) << "\n";
  else if (has_numeric_failure(o))
    out_ << label(o.line) << ": likely cause: none found (no single known mistake explains the values)\n";
}

void verdict_writer::row(const row_outcome& o) {
  for (const std::string& note : o.notes) {
    ++notes_seen_;
    if (json_) {
      if (notes_seen_ <= notes_in_json)
        notes_json_ += (notes_json_.empty() ? "" : ",\n") + nlohmann::ordered_json{{"line", o.line}, {"note", note}}.dump();
    } else if (notes_seen_ <= notes_shown) {
      out_ << label(o.line) << ": note: " << note << "\n";
    }
  }
  if (!o.failed()) return;
  if (has_numeric_failure(o)) causes_.add(o);
  ++failing_rows_;
  if (!json_) {
    if (failing_rows_ <= show_rows_) text_row(o);
    return;
  }
  nlohmann::ordered_json ids = nlohmann::ordered_json::array();
  for (const cause& c : o.causes) ids.push_back(cause_id(c.kind));
  const std::string text = joined_causes(o);
  for (const failure& f : o.failures) {
    nlohmann::ordered_json j{{"line", o.line}, {"check", check_name(f.kind)}, {"entry", f.item},
                             {"expected", json_number(f.expected)}};
    if (!f.expected_exact.empty()) j["expected_exact"] = f.expected_exact;
    j["found"] = json_number(f.found);
    j["error"] = json_number(f.error);
    j["allowed"] = json_number(f.allowed);
    if (!o.family.empty()) j["family"] = o.family;
    if (!text.empty()) j["cause"] = text;
    j["causes"] = ids;
    out_ << (failures_written_++ ? ",\n" : "\n") << j.dump();
  }
}

void verdict_writer::end(const validation_summary& s, const cause_summary* all_causes) {
  const cause_summary& tallies = all_causes != nullptr ? *all_causes : causes_;
  if (json_) {
    nlohmann::ordered_json causes = nlohmann::ordered_json::array();
    for (int k = 0; k < cause_kind_count; ++k) {
      const auto kind = static_cast<cause_kind>(k);
      const cause_tally& t = tallies.of(kind);
      if (t.rows == 0) continue;
      nlohmann::ordered_json j{{"id", cause_id(kind)}, {"title", cause_title(kind)}};
      j.update(tally_json(t));
      if (t.measured) j["measure"] = {{"name", cause_measure_name(kind)}, {"low", t.low}, {"high", t.high}};
      j["text"] = cause_summary::describe(kind, t);
      causes.push_back(j);
    }
    nlohmann::ordered_json families = nlohmann::ordered_json::array();
    for (const auto& f : s.families) families.push_back({{"family", f.family}, {"rows", f.rows}, {"failed", f.failed}});
    nlohmann::ordered_json summary{{"rows", s.rows},
                                   {"passed", s.passed},
                                   {"failed", s.failed},
                                   {"largest_error", json_number(s.max_error)},
                                   {"largest_error_line", s.max_error_line},
                                   {"notes", s.notes},
                                   {"precise_rows", s.precise_rows}};
    if (s.matrix_size == 4) summary["translation_rows"] = s.translation_rows;
    out_ << (failures_written_ ? "\n" : "") << "],\"notes\":[" << notes_json_ << "],\"causes\":" << causes.dump()
         << ",\"unexplained\":" << tally_json(tallies.unexplained()).dump() << ",\"families\":" << families.dump()
         << ",\"summary\":" << summary.dump() << "}\n";
    return;
  }
  if (failing_rows_ > show_rows_)
    out_ << "... " << failing_rows_ - show_rows_ << " more failing rows not shown ("
         << (cli_hints_ ? "--show all lists them; --format json has every failure" : "the result holds every failure")
         << ")\n";
  if (notes_seen_ > notes_shown) out_ << "... " << notes_seen_ - notes_shown << " more notes\n";
  if (!tallies.empty()) {
    out_ << "causes:\n";
    // "(line 4)" for one row, "(lines 4, 9)" for more.
    const auto lines = [this](long rows) { return rows == 1 ? row_word_ : row_word_ + "s"; };
    for (int k = 0; k < cause_kind_count; ++k) {
      const auto kind = static_cast<cause_kind>(k);
      const cause_tally& t = tallies.of(kind);
      if (t.rows == 0) continue;
      out_ << "  " << t.rows << (t.rows == 1 ? " row: " : " rows: ") << cause_summary::describe(kind, t) << " (" << lines(t.rows) << " "
           << line_list(t.first_lines, t.rows) << ")\n";
    }
    const cause_tally& u = tallies.unexplained();
    if (u.rows > 0)
      out_ << "  " << u.rows << (u.rows == 1 ? " row" : " rows") << " with no known cause (" << lines(u.rows) << " "
           << line_list(u.first_lines, u.rows) << ")\n";
  }
  std::string failing_families;
  for (const auto& f : s.families)
    if (f.failed > 0) failing_families += fmt::format("{}{} {} of {}", failing_families.empty() ? "" : ", ", f.family, f.failed, f.rows);
  if (!failing_families.empty()) out_ << "failing rows by family: " << failing_families << "\n";
  out_ << "rows: " << s.rows << ", passed: " << s.passed << ", failed: " << s.failed << ", largest error: "
       << fmt::format("{:.3g}", s.max_error) << " at " << row_word_ << " " << s.max_error_line << "\n";
  if (s.notes > 0)
    out_ << "notes: " << s.notes << " (angles outside the canonical ranges or another free angle at a singularity; "
         << "not failures, " << (cli_hints_ ? "--canonical" : "canonical checking") << " makes them failures)\n";
  if (s.matrix_size == 4)
    out_ << "4x4 matrices: rotation block and bottom row checked; translation column (m03 m13 m23) non-zero in "
         << s.translation_rows << " rows (reported, not judged)\n";
  if (s.precise_rows > 0)
    out_ << "precise rechecks: " << s.precise_rows << " rows had a verdict within rounding of the tolerance, decided in CLN\n";
}

void verdict_writer::abort(const input_error& error) {
  if (!json_) return;
  if (!begun_) {
    begun_ = true;
    write_json_head();
  }
  const nlohmann::ordered_json why{{"line", error.line}, {"column", error.column}, {"message", error.reason}};
  out_ << (failures_written_ ? "\n" : "") << "],\"notes\":[" << notes_json_ << "],\"error\":" << why.dump() << "}\n";
}

}  // namespace rotproof::validate
