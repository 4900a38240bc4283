/// @file
/// The input error's message: "line L, column C: reason" (the position left out when unknown).
#include "validate/input_error.hpp"

namespace rotproof::validate {

input_error::input_error(long line_number, long column_number, const std::string& why)
    : std::runtime_error(line_number <= 0 ? why
                                          : "line " + std::to_string(line_number) +
                                                (column_number > 0 ? ", column " + std::to_string(column_number) : std::string()) +
                                                ": " + why),
      line(line_number),
      column(column_number),
      reason(why) {}

}  // namespace rotproof::validate
