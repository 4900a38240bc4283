/// @file
/// The json_text writer: nlohmann's pretty layout without building a document.
#include "report/json_text.hpp"

#include <nlohmann/json.hpp>

#include <charconv>

namespace rotproof {

void json_text::element() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (empty_.empty()) return;  // the top-level value
  out_ += empty_.back() ? "\n" : ",\n";
  empty_.back() = false;
  out_.append(2 * static_cast<std::size_t>(depth_), ' ');
}

void json_text::open(char bracket) {
  element();
  out_ += bracket;
  empty_.push_back(true);
  ++depth_;
}

void json_text::close(char bracket) {
  --depth_;
  if (!empty_.back()) {
    out_ += '\n';
    out_.append(2 * static_cast<std::size_t>(depth_), ' ');
  }
  empty_.pop_back();
  out_ += bracket;
}

void json_text::quoted(std::string_view text) {
  // Exact values and names are plain ASCII: copied as they are. Anything JSON escapes (quotes,
  // backslashes, control characters, bytes beyond ASCII) is left to nlohmann.
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7f || c == '"' || c == '\\') {
      out_ += nlohmann::ordered_json(std::string(text)).dump();
      return;
    }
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
