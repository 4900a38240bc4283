/// @file
/// Plain-text emitter for theorem certificates.
#include "report/certificate_text.hpp"

#include "report/text_pieces.hpp"
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string_view>

namespace rotproof {
namespace {

// n spaces (n up to 64), from one constant buffer: the indents of every step (20,000 of them
// at step 15; a string per indent was a tenth of this file's time).
std::string_view spaces(std::size_t n) {
  static const std::string buffer(64, ' ');
  if (n > buffer.size()) throw std::logic_error("certificate text: indent wider than 64");
  return std::string_view(buffer).substr(0, n);
}

// Appends text with indent after every newline in it (not before its first line), in place:
// step-15 certificates run to megabytes.
void append_indented(std::string& out, const std::string& text, std::string_view indent) {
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
void append_line(std::string& out, std::string_view label, const std::string& text) {
  out += label;
  append_indented(out, text, spaces(label.size()));
  out += '\n';
}

// Steps [begin, end) of c, with its head (name, statement, method) before them when head and
// its verdict after them when tail.
void append_certificate_part(std::string& out, const certificate& c, std::size_t begin, std::size_t end, bool head,
                             bool tail) {
  std::size_t size = 128;
  if (head) size += c.name.size() + c.statement.size() + c.method.size();
  if (tail) size += c.counterexample.size();
  for (std::size_t i = begin; i < end; ++i) size += c.steps[i].description.size() + c.steps[i].result.size() + 32;
  out.reserve(out.size() + size);
  if (head) {
    append_line(out, "theorem: ", c.name);
    append_line(out, "statement: ", c.statement);
    append_line(out, "method: ", c.method);
    out += "steps:\n";
  }
  for (std::size_t i = begin; i < end; ++i) {
    // "  12. " and then "      result: ", continuation lines under the first character.
    char number[32] = {' ', ' '};
    char* last = std::to_chars(number + 2, number + sizeof number - 2, i + 1).ptr;
    *last++ = '.';
    *last++ = ' ';
    const auto width = static_cast<std::size_t>(last - number);
    const std::string_view indent = spaces(width);
    out.append(number, width);
    append_indented(out, c.steps[i].description, indent);
    out += '\n';
    out += indent;
    out += "result: ";
    append_indented(out, c.steps[i].result, spaces(width + 8));
    out += '\n';
  }
  if (tail) {
    out += std::string("verdict: ") + to_string(c.outcome) + "\n";
    if (c.outcome == verdict::refuted) append_line(out, "counterexample: ", c.counterexample);
  }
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

std::string conventions_summary_line(std::size_t conventions, std::size_t fully_proven) {
  fully_proven = std::min(fully_proven, conventions);
  return std::to_string(conventions) + (conventions == 1 ? " convention: " : " conventions: ") +
         std::to_string(fully_proven) + " with every theorem proven, " + std::to_string(conventions - fully_proven) +
         " with a theorem refuted or undecided";
}

std::vector<std::string> certificates_to_text_pieces(const std::vector<certificate>& certificates) {
  // Pieces of at most 512 steps (plain strings, so any thread may build any): the grid and
  // encodings certificates of a fine step hold thousands of steps, and pieces of bounded size
  // keep every core busy where one piece per certificate would leave a core idle.
  constexpr std::size_t block = 512;
  struct part {
    const certificate* c;
    std::size_t begin, end;
  };
  std::vector<part> parts;
  for (const certificate& c : certificates) {
    std::size_t begin = 0;
    do {
      const std::size_t end = std::min(c.steps.size(), begin + block);
      parts.push_back({&c, begin, end});
      begin = end;
    } while (begin < c.steps.size());
  }
  std::vector<std::string> pieces(parts.size() + 1);
  parallel_for(parts.size(), 1, [&](std::size_t k) {
    const part& p = parts[k];
    const bool tail = p.end == p.c->steps.size();
    append_certificate_part(pieces[k], *p.c, p.begin, p.end, p.begin == 0, tail);
    if (tail) pieces[k] += '\n';
  });
  pieces.back() = summary_line(certificates) + "\n";
  return pieces;
}

std::string certificates_to_text(const std::vector<certificate>& certificates) {
  return joined(certificates_to_text_pieces(certificates));
}

}  // namespace rotproof
