/// @file
/// Numeric fields with fast_float; the slow path (quotes, errors) only when the fast one fails.
#include "validate/number_field.hpp"

#include "validate/input_error.hpp"

#include <fast_float/fast_float.h>

#include <cmath>
#include <cstring>

namespace rotproof::validate {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

std::string shown(const char* begin, const char* end) {
  std::string text(begin, end);
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return "'" + text + "'";
}

[[noreturn]] void not_a_number(const char* begin, const char* end, long line, long column, const std::string& name) {
  while (begin < end && is_space(*begin)) ++begin;
  while (end > begin && is_space(end[-1])) --end;
  if (begin == end) throw input_error(line, column, "empty field (" + name + ")");
  throw input_error(line, column, "not a number (" + name + "): " + shown(begin, end));
}

// Parses a number at [p, end): optional '+', then fast_float. Returns the end of the number,
// or nullptr when none starts at p.
const char* scan_number(const char* p, const char* end, double& value) {
  if (p < end && *p == '+' && p + 1 < end && *(p + 1) != '-' && *(p + 1) != '+') ++p;  // fast_float refuses '+'
  const auto result = fast_float::from_chars(p, end, value);
  if (result.ec != std::errc() || result.ptr == p) return nullptr;
  return result.ptr;
}

void check_finite(double value, const char* begin, const char* end, long line, long column, const std::string& name) {
  if (std::isfinite(value)) return;
  while (begin < end && (is_space(*begin) || *begin == '"' || *begin == '+' || *begin == '-')) ++begin;
  const bool spelled = begin < end && (*begin == 'n' || *begin == 'N' || *begin == 'i' || *begin == 'I');
  throw input_error(line, column, std::string(spelled ? "NaN or infinity is not a value (" : "out of the double range (") +
                                      name + ")");
}

}  // namespace

double parse_number_text(const char* begin, const char* end, long line, long column, const std::string& name) {
  const char* p = begin;
  while (p < end && is_space(*p)) ++p;
  double value = 0;
  const char* after = scan_number(p, end, value);
  if (after == nullptr) not_a_number(begin, end, line, column, name);
  while (after < end && is_space(*after)) ++after;
  if (after != end) not_a_number(begin, end, line, column, name);
  check_finite(value, begin, end, line, column, name);
  return value;
}

double parse_number_field(const char*& p, const char* end, char delimiter, long line, long column,
                          const std::string& name) {
  const char* begin = p;
  while (p < end && is_space(*p)) ++p;
  if (p < end && *p == '"') {
    // Quoted: the number between the quotes, spaces allowed inside and outside.
    const char* open = p + 1;
    const char* close = static_cast<const char*>(std::memchr(open, '"', static_cast<std::size_t>(end - open)));
    if (close == nullptr) throw input_error(line, column, "unterminated quote (" + name + ")");
    const double value = parse_number_text(open, close, line, column, name);
    p = close + 1;
    while (p < end && is_space(*p)) ++p;
    if (p < end && *p != delimiter)
      throw input_error(line, column, "text after the closing quote (" + name + "): " + shown(begin, end));
    return value;
  }
  double value = 0;
  const char* after = scan_number(p, end, value);
  if (after == nullptr) {
    const char* field_end = static_cast<const char*>(std::memchr(p, delimiter, static_cast<std::size_t>(end - p)));
    not_a_number(begin, field_end ? field_end : end, line, column, name);
  }
  p = after;
  while (p < end && is_space(*p)) ++p;
  if (p < end && *p != delimiter) {
    const char* field_end = static_cast<const char*>(std::memchr(p, delimiter, static_cast<std::size_t>(end - p)));
    not_a_number(begin, field_end ? field_end : end, line, column, name);
  }
  check_finite(value, begin, p, line, column, name);
  return value;
}

}  // namespace rotproof::validate
