/// @file
/// The json_text writer: nlohmann's pretty layout without building a document.
#include "report/json_text.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>

namespace rotproof {

namespace {

// A newline and the indent of a depth, appended from one constant buffer (appending n spaces
// one by one was a tenth of the step-15 table's time).
void newline_and_indent(std::string& out, int depth) {
  static const std::string spaces = "\n" + std::string(256, ' ');
  const std::size_t width = 2 * static_cast<std::size_t>(depth);
  if (width + 1 <= spaces.size()) {
    out.append(spaces, 0, width + 1);
  } else {
    out += '\n';
    out.append(width, ' ');
  }
}

// Whether JSON must escape a byte of text (quotes, backslashes, control characters) or
// nlohmann must check it (bytes beyond ASCII): one table look-up per byte.
bool needs_escaping(std::string_view text) {
  static const std::array<bool, 256> special = [] {
    std::array<bool, 256> table{};
    for (std::size_t b = 0; b < table.size(); ++b) table[b] = b < 0x20 || b >= 0x7f || b == '"' || b == '\\';
    return table;
  }();
  for (const char c : text)
    if (special[static_cast<unsigned char>(c)]) return true;
  return false;
}

}  // namespace

void json_text::element() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (empty_.empty()) return;  // the top-level value
  if (!empty_.back()) out_ += ',';
  empty_.back() = false;
  newline_and_indent(out_, depth_);
}

void json_text::open(char bracket) {
  element();
  out_ += bracket;
  empty_.push_back(true);
  ++depth_;
}

void json_text::close(char bracket) {
  --depth_;
  if (!empty_.back()) newline_and_indent(out_, depth_);
  empty_.pop_back();
  out_ += bracket;
}

void json_text::quoted(std::string_view text) {
  // Exact values and names are plain ASCII: copied as they are. Anything JSON escapes (quotes,
  // backslashes, control characters, bytes beyond ASCII) is left to nlohmann.
  if (needs_escaping(text)) {
    out_ += nlohmann::ordered_json(std::string(text)).dump();
    return;
  }
  out_ += '"';
  out_ += text;
  out_ += '"';
}

void json_text::key(std::string_view name) {
  element();
  quoted(name);
  out_ += ": ";
  after_key_ = true;
}

void json_text::value(std::string_view text) {
  element();
  quoted(text);
}

void json_text::value(long number) {
  element();
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, number).ptr;
  out_.append(digits, end);
}

void json_text::value(bool truth) {
  element();
  out_ += truth ? "true" : "false";
}

void json_text::null() {
  element();
  out_ += "null";
}

}  // namespace rotproof
