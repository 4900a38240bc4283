/// @file
/// Tallies of causes over a file, and their one-line descriptions.
#include "validate/cause_summary.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rotproof::validate {
namespace {

void count(cause_tally& t, long line, double measure, const std::string& text) {
  if (t.rows == 0) t.text = text;
  else if (t.same_text && text != t.text) t.same_text = false;
  ++t.rows;
  if (t.first_lines.size() < cause_summary::lines_kept) t.first_lines.push_back(line);
  if (std::isnan(measure)) return;
  if (!t.measured || measure < t.low) t.low = measure;
  if (!t.measured || measure > t.high) t.high = measure;
  t.measured = true;
}

}  // namespace

void cause_summary::add(const row_outcome& o) {
  if (o.causes.empty()) {
    count(unexplained_, o.line, std::nan(""), "");
    return;
  }
  std::array<bool, cause_kind_count> seen{};  // a row counts once per kind
  for (const cause& c : o.causes) {
    const auto k = static_cast<std::size_t>(c.kind);
    if (seen[k]) continue;
    seen[k] = true;
    count(by_kind_[k], o.line, c.measure, c.text);
  }
}

bool cause_summary::empty() const {
  if (unexplained_.rows > 0) return false;
  for (const cause_tally& t : by_kind_)
    if (t.rows > 0) return false;
  return true;
}

std::string cause_summary::describe(cause_kind kind, const cause_tally& t) {
  std::string out = cause_title(kind);
  if (!t.measured) return t.same_text && !t.text.empty() ? t.text : out;  // "another convention: the row fits ..."
  const std::string name = cause_measure_name(kind);
  const std::string low = fmt::format("{:.3g}", t.low), high = fmt::format("{:.3g}", t.high);
  out += "; " + (low == high ? low : low + " to " + high) + " " + name;
  return out;
}

}  // namespace rotproof::validate
