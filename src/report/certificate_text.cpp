/// @file
/// Plain-text emitter for theorem certificates.
#include "report/certificate_text.hpp"

#include "rotproof/parallel.hpp"

#include <algorithm>

namespace rotproof {
namespace {

// Appends text with indent after every newline in it (not before its first line), in place:
// step-15 certificates run to megabytes.
void append_indented(std::string& out, const std::string& text, const std::string& indent) {
  std::size_t start = 0;
  for (std::size_t newline = text.find('\n'); newline != std::string::npos; newline = text.find('\n', start)) {
    out.append(text, start, newline + 1 - start);
    out += indent;
    start = newline + 1;
  }
  out.append(text, start, std::string::npos);
}

// Continuation lines of a multi-line value line up under its first line, so a step never
// looks like the start of the next one.
void append_line(std::string& out, const std::string& label, const std::string& text) {
  out += label;
  append_indented(out, text, std::string(label.size(), ' '));
  out += '\n';
}

void append_certificate_text(std::string& out, const certificate& c) {
  append_line(out, "theorem: ", c.name);
  append_line(out, "statement: ", c.statement);
  append_line(out, "method: ", c.method);
  out += "steps:\n";
  for (std::size_t i = 0; i < c.steps.size(); ++i) {
    const std::string number = "  " + std::to_string(i + 1) + ". ";
    const std::string indent(number.size(), ' ');
    out += number;
    append_indented(out, c.steps[i].description, indent);
    out += '\n';
    append_line(out, indent + "result: ", c.steps[i].result);
  }
  out += std::string("verdict: ") + to_string(c.outcome) + "\n";
  if (c.outcome == verdict::refuted) append_line(out, "counterexample: ", c.counterexample);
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
  // Each certificate on its own (plain strings, so any thread may): at step 15 the grid and
  // encodings certificates are megabytes each, and they then print at once.
  std::vector<std::string> texts(certificates.size());
  parallel_for(certificates.size(), 1, [&](std::size_t i) {
    append_certificate_text(texts[i], certificates[i]);
    texts[i] += '\n';
  });
  std::size_t size = 0;
  for (const std::string& text : texts) size += text.size();
  std::string out;
  out.reserve(size + 128);
  for (const std::string& text : texts) out += text;
  out += summary_line(certificates);  // in place: `out + ...` would copy megabytes
  out += '\n';
  return out;
}

}  // namespace rotproof
