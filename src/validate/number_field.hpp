/// @file
/// One numeric field: surrounding spaces and quotes allowed, NaN and infinity refused, parsed
/// with fast_float (correctly rounded, no locale).
#pragma once

#include <string>

namespace rotproof::validate {

/// Parses the field starting at p (which may hold spaces, a number, optional quotes around
/// it, spaces) and stops at the delimiter or end: on return p points at the delimiter (',')
/// or end. Throws input_error(line, column, ...) naming the field (name) for an empty field,
/// text that is not a number, NaN or infinity, or a value outside the double range.
double parse_number_field(const char*& p, const char* end, char delimiter, long line, long column,
                          const std::string& name);

/// Parses exactly the text [begin, end) as a number (spaces around it allowed); same errors.
double parse_number_text(const char* begin, const char* end, long line, long column, const std::string& name);

}  // namespace rotproof::validate
