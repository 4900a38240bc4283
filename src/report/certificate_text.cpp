/// @file
/// Plain-text emitter for theorem certificates.
#include "report/certificate_text.hpp"

#include <algorithm>

namespace rotproof {
namespace {

// Continuation lines of a multi-line value line up under its first line, so a step never
// looks like the start of the next one.
std::string indented(const std::string& text, const std::string& indent) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '\n') out += indent;
  }
  return out;
}

std::string certificate_text(const certificate& c) {
  std::string out;
  out += "theorem: " + indented(c.name, "         ") + "\n";
  out += "statement: " + indented(c.statement, "           ") + "\n";
  out += "method: " + indented(c.method, "        ") + "\n";
  out += "steps:\n";
  for (std::size_t i = 0; i < c.steps.size(); ++i) {
    const std::string number = "  " + std::to_string(i + 1) + ". ";
    const std::string indent(number.size(), ' ');
    out += number + indented(c.steps[i].description, indent) + "\n";
    out += indent + "result: " + indented(c.steps[i].result, indent + "        ") + "\n";
  }
  out += std::string("verdict: ") + to_string(c.outcome) + "\n";
  if (c.outcome == verdict::refuted) {
    out += "counterexample: " + indented(c.counterexample, "                ") + "\n";
  }
  return out;
}

}  // namespace

std::string summary_line(const std::vector<certificate>& certificates) {
  auto count = [&](verdict v) {
    return std::to_string(std::count_if(certificates.begin(), certificates.end(),
                                        [v](const certificate& c) { return c.outcome == v; }));
  };
  const std::size_t n = certificates.size();
  return std::to_string(n) + (n == 1 ? " theorem: " : " theorems: ") + count(verdict::proven) + " proven, " +
         count(verdict::refuted) + " refuted, " + count(verdict::undecided) + " undecided";
}

std::string certificates_to_text(const std::vector<certificate>& certificates) {
  std::string out;
  for (const certificate& c : certificates) out += certificate_text(c) + "\n";
  return out + summary_line(certificates) + "\n";
}

}  // namespace rotproof
