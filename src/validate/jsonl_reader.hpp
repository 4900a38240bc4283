/// @file
/// JSON Lines: one flat object per line, keys named like CSV columns, numbers as values
/// (a nested "exact" object, as `rotproof vectors` writes, is skipped).
#pragma once

#include "validate/columns.hpp"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace rotproof::validate {

/// The keys of one object line, in order (the first line of a file fixes the schema).
/// Throws input_error with the line and the 1-based byte column for malformed JSON.
std::vector<std::string> jsonl_keys(std::string_view line, long line_number, bool unterminated);

/// Reads object lines into rows of the schema's slots.
class jsonl_parser {
 public:
  explicit jsonl_parser(const schema& s);
  /// Fills r.v; throws input_error for malformed JSON (with the byte column), a key the schema
  /// lacks, a missing or repeated key, or a value that is not a finite number.
  void parse(std::string_view line, long line_number, row& r, bool unterminated) const;

 private:
  const schema* schema_;
  std::unordered_map<std::string, int> column_of_key_;
};

}  // namespace rotproof::validate
