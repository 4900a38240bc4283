/// @file
/// Exact numbers read from text: integers, decimals, fractions, sqrt(...) and multiples of pi,
/// parsed by recursive descent into rotproof's exact field (no rounding anywhere).
#pragma once

#include "rotproof/exact.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace rotproof {

/// coefficient * pi^pi_power: angles in radians are rational multiples of pi (pi/6), so pi is
/// kept as a symbol instead of being rounded.
struct parsed_number {
  exact coefficient;
  int pi_power = 0;  ///< 0 or 1 in a finished value
};

/// A syntax or domain error: column is 1-based within the text that was parsed.
struct expression_error : std::invalid_argument {
  expression_error(const std::string& message, std::size_t column_)
      : std::invalid_argument(message), column(column_) {}
  std::size_t column;
};

/// Parses one expression. Grammar: sum := product (('+'|'-') product)*; product := unary
/// (('*'|'/') unary)*; unary := ('-'|'+') unary | power; power := primary ('^' integer)?;
/// primary := number | 'pi' | 'sqrt' '(' sum ')' | '(' sum ')'. Decimals are read exactly
/// (22.5 is 45/2, 1e-3 is 1/1000). sqrt takes a rational argument >= 0. allow_pi: whether pi may
/// appear (angles in radians); the result is then a rational-or-radical multiple of pi^0 or pi^1.
/// Throws expression_error naming the column of the first character that does not fit.
parsed_number parse_exact_number(const std::string& text, bool allow_pi);

}  // namespace rotproof
