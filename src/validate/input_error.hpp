/// @file
/// The error for bad input files (validate, detect): where (line, column) and why; exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace rotproof::validate {

/// Thrown by the readers for input that cannot be read as rows of numbers. line is 1-based
/// (the header is line 1); column is 1-based, 0 when the error concerns the whole line.
struct input_error : std::runtime_error {
  input_error(long line_number, long column_number, const std::string& why);
  long line;
  long column;
  std::string reason;  ///< the message without the position
};

}  // namespace rotproof::validate
