/// @file
/// CSV with a header row: the header's names, and one data line into a row of numbers.
#pragma once

#include "validate/columns.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace rotproof::validate {

/// The header's column names: split at commas, spaces and double quotes around each removed.
/// Precondition: line has no line end (CR or LF) and no byte-order mark.
std::vector<std::string> split_csv_header(std::string_view line, long line_number);

/// Fills r.v from one data line (no line end) by the schema's columns. unterminated: the line
/// is the file's last and has no newline, so too few fields means a truncated line.
/// Throws input_error with the line and the 1-based column (field) for a wrong number of
/// fields, an empty field, a non-number, NaN or infinity.
void parse_csv_row(std::string_view line, long line_number, const schema& s, row& r, bool unterminated);

}  // namespace rotproof::validate
