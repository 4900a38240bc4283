/// @file
/// CSV lines: the header split into names; data lines parsed field by field with fast_float.
#include "validate/csv_reader.hpp"

#include "validate/input_error.hpp"
#include "validate/number_field.hpp"

#include <fast_float/fast_float.h>

#include <cmath>

namespace rotproof::validate {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

long count_fields(std::string_view line) {
  long fields = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

[[noreturn]] void wrong_field_count(std::string_view line, long line_number, std::size_t expected, bool unterminated) {
  const long found = count_fields(line);
  const std::string counts = std::to_string(found) + " fields, expected " + std::to_string(expected);
  if (unterminated && found < static_cast<long>(expected))
    throw input_error(line_number, 0, "truncated last line: " + counts + " (the file ends without a newline)");
  throw input_error(line_number, 0, "wrong number of fields: " + counts);
}

// A text field up to the next comma, spaces and one pair of quotes around it removed; p is left
// at the comma or end. Labels hold no commas, so quoting only ever wraps the whole field.
std::string_view text_field(const char*& p, const char* end) {
  const char* start = p;
  while (p != end && *p != ',') ++p;
  std::string_view text(start, static_cast<std::size_t>(p - start));
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
  return text;
}

}  // namespace

std::vector<std::string> split_csv_header(std::string_view line, long line_number) {
  std::vector<std::string> names;
  std::size_t start = 0;
  bool blank = true;
  for (char c : line) blank = blank && (is_space(c) || c == ',');
  if (blank) throw input_error(line_number, 0, "empty header line (expected column names)");
  while (start <= line.size()) {
    std::size_t end = line.find(',', start);
    if (end == std::string_view::npos) end = line.size();
    std::string_view name = line.substr(start, end - start);
    while (!name.empty() && is_space(name.front())) name.remove_prefix(1);
    while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
    while (!name.empty() && is_space(name.front())) name.remove_prefix(1);
    while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    names.emplace_back(name);
    start = end + 1;
  }
  return names;
}

void parse_csv_row(std::string_view line, long line_number, const schema& s, row& r, bool unterminated) {
  r.line = line_number;
  const char* p = line.data();
  const char* end = p + line.size();
  const std::size_t columns = s.slot_of_column.size();
  if (line.empty()) throw input_error(line_number, 0, "empty line (expected " + std::to_string(columns) + " fields)");
  for (std::size_t i = 0; i < columns; ++i) {
    if (i > 0) {
      if (p == end) wrong_field_count(line, line_number, columns, unterminated);
      ++p;  // the comma
    }
    const int slot = s.slot_of_column[i];
    if (slot == slot_family) {
      r.family = text_field(p, end);
      continue;
    }
    double value = 0;
    // Fast path: a bare finite number right up to the comma; anything else (spaces, quotes,
    // '+', errors) goes through parse_number_field.
    const auto fast = fast_float::from_chars(p, end, value);
    if (fast.ec == std::errc() && fast.ptr != p && (fast.ptr == end || *fast.ptr == ',') && std::isfinite(value)) {
      p = fast.ptr;
    } else {
      value = parse_number_field(p, end, ',', line_number, static_cast<long>(i) + 1, s.column_names[i]);
    }
    if (slot >= 0) r.v[static_cast<std::size_t>(slot)] = value;
  }
  if (p != end) wrong_field_count(line, line_number, columns, unterminated);
}

}  // namespace rotproof::validate
