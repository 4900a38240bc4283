/// @file
/// A small scanner for flat JSON objects: exact byte columns in errors, numbers by fast_float.
#include "validate/jsonl_reader.hpp"

#include "validate/input_error.hpp"
#include "validate/number_field.hpp"

#include <fast_float/fast_float.h>

#include <cmath>

namespace rotproof::validate {
namespace {

// One member value as scanned: a number, a string (its raw text), or something skipped.
struct json_value {
  enum kind_t { number, string, object, other } kind = other;
  double value = 0;
  std::string_view text;
  long column = 0;
};

class scanner {
 public:
  scanner(std::string_view line, long line_number, bool unterminated)
      : p_(line.data()), begin_(line.data()), end_(line.data() + line.size()), line_(line_number),
        unterminated_(unterminated) {}

  // Calls on_member(key, key_column, value) for each member of the line's one object.
  template <class F>
  void object(F&& on_member) {
    skip_space();
    if (p_ == end_) fail("empty line (expected a JSON object)");
    expect('{', "expected '{' (each line must be one JSON object)");
    skip_space();
    if (peek() == '}') {
      ++p_;
    } else {
      for (;;) {
        skip_space();
        const long key_column = column();
        if (peek() != '"') fail("expected a key in double quotes");
        const std::string_view key = string_body();
        skip_space();
        expect(':', "expected ':' after the key");
        skip_space();
        const json_value v = value();
        on_member(key, key_column, v);
        skip_space();
        if (peek() == ',') {
          ++p_;
          continue;
        }
        expect('}', "expected ',' or '}'");
        break;
      }
    }
    skip_space();
    if (p_ != end_) fail("text after the end of the object");
  }

  [[noreturn]] void fail(const std::string& why) const {
    if (p_ >= end_ && unterminated_) throw input_error(line_, column(), "truncated last line: " + why + " (the file ends without a newline)");
    throw input_error(line_, column(), why);
  }
  long column() const { return static_cast<long>(p_ - begin_) + 1; }

 private:
  char peek() const { return p_ < end_ ? *p_ : '\0'; }
  void skip_space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
  }
  void expect(char c, const char* why) {
    if (peek() != c) fail(why);
    ++p_;
  }
  // At an opening quote: returns the raw text between the quotes and moves past the closing one.
  std::string_view string_body() {
    const char* start = ++p_;
    while (p_ < end_ && *p_ != '"') {
      if (static_cast<unsigned char>(*p_) < 0x20) fail("control character in a string");
      if (*p_ == '\\') {
        if (p_ + 1 >= end_) break;
        ++p_;
      }
      ++p_;
    }
    if (p_ >= end_) fail("unterminated string");
    const std::string_view body(start, static_cast<std::size_t>(p_ - start));
    ++p_;
    return body;
  }
  json_value value() {
    json_value v;
    v.column = column();
    const char c = peek();
    if (c == '"') {
      v.kind = json_value::string;
      v.text = string_body();
    } else if (c == '{' || c == '[') {
      v.kind = json_value::object;
      skip_nested();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const auto result = fast_float::from_chars(p_, end_, v.value);
      if (result.ec != std::errc() || result.ptr == p_) fail("malformed number");
      v.text = std::string_view(p_, static_cast<std::size_t>(result.ptr - p_));
      p_ = result.ptr;
      v.kind = json_value::number;
    } else {
      const char* start = p_;
      while (p_ < end_ && ((*p_ >= 'a' && *p_ <= 'z') || (*p_ >= 'A' && *p_ <= 'Z'))) ++p_;
      v.text = std::string_view(start, static_cast<std::size_t>(p_ - start));
      if (v.text.empty()) fail("expected a value");
    }
    return v;
  }
  // Skips an object or array, strings included, keeping count of the nesting.
  void skip_nested() {
    int depth = 0;
    do {
      const char c = peek();
      if (c == '\0' && p_ >= end_) fail("unterminated object or array");
      if (c == '"') {
        string_body();
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if (c == '}' || c == ']') --depth;
      ++p_;
    } while (depth > 0);
  }

  const char* p_;
  const char* begin_;
  const char* end_;
  long line_;
  bool unterminated_;
};

}  // namespace

std::vector<std::string> jsonl_keys(std::string_view line, long line_number, bool unterminated) {
  std::vector<std::string> keys;
  scanner(line, line_number, unterminated).object([&](std::string_view key, long, const json_value&) {
    keys.emplace_back(key);
  });
  return keys;
}

jsonl_parser::jsonl_parser(const schema& s) : schema_(&s) {
  for (std::size_t i = 0; i < s.column_names.size(); ++i) column_of_key_.emplace(s.column_names[i], static_cast<int>(i));
}

void jsonl_parser::parse(std::string_view line, long line_number, row& r, bool unterminated) const {
  r.line = line_number;
  const std::size_t columns = schema_->column_names.size();
  std::vector<char> seen(columns, 0);
  std::size_t found = 0;
  std::size_t required = 0;
  for (int slot : schema_->slot_of_column) required += slot >= 0 ? 1 : 0;
  scanner scan(line, line_number, unterminated);
  scan.object([&](std::string_view key, long key_column, const json_value& v) {
    const auto it = column_of_key_.find(std::string(key));
    if (it == column_of_key_.end() && key == "exact") return;  // vectors' exact strings: optional
    if (it == column_of_key_.end())
      throw input_error(line_number, key_column, "unknown key '" + std::string(key) + "' (the first line has no such key)");
    const std::size_t column = static_cast<std::size_t>(it->second);
    if (seen[column]) throw input_error(line_number, key_column, "key '" + std::string(key) + "' appears twice");
    seen[column] = 1;
    const int slot = schema_->slot_of_column[column];
    if (slot == slot_family) {
      if (v.kind != json_value::string) throw input_error(line_number, v.column, "expected a string (family)");
      r.family = v.text;
      return;
    }
    if (slot < 0) return;  // an ignored member ("exact"), optional
    ++found;
    double value = 0;
    if (v.kind == json_value::number) {
      value = v.value;
      if (!std::isfinite(value)) throw input_error(line_number, v.column, "out of the double range (" + std::string(key) + ")");
    } else if (v.kind == json_value::string) {
      value = parse_number_text(v.text.data(), v.text.data() + v.text.size(), line_number, v.column, std::string(key));
    } else if (v.text == "NaN" || v.text == "nan" || v.text == "Infinity" || v.text == "inf") {
      throw input_error(line_number, v.column, "NaN or infinity is not a value (" + std::string(key) + ")");
    } else {
      throw input_error(line_number, v.column, "expected a number (" + std::string(key) + ")");
    }
    r.v[static_cast<std::size_t>(slot)] = value;
  });
  if (found != required) {
    for (std::size_t i = 0; i < columns; ++i)
      if (!seen[i] && schema_->slot_of_column[i] >= 0) throw input_error(line_number, 0, "missing key '" + schema_->column_names[i] + "'");
  }
}

}  // namespace rotproof::validate
