/// @file
/// Correctly rounded 17-significant-digit decimals of reals known to CLN precision: the
/// rounding is decided only when the error bound of the approximation cannot change it.
#pragma once

#include "rotproof/exact.hpp"

#include <cln/real.h>

#include <optional>
#include <string>

namespace rotproof::validate {

/// The 17-significant-digit decimal (printed as %.17g prints, trailing zeros dropped) of the
/// real x, given with an absolute error at most `bound` (0: x is exact, a rational). nullopt
/// when x - bound and x + bound round differently (or |x| <= bound): recompute x more precisely.
std::optional<std::string> round_to_17_digits(const cln::cl_R& x, const cln::cl_R& bound);

/// The 17 significant digits d1...d17 of d1.d2...d17 x 10^e laid out nearly as %.17g lays them
/// out: trailing zeros dropped, fixed notation for -5 <= e < 17 (%.17g starts its exponent form
/// at e = -5: 1e-05; here that is 0.00001), exponent form otherwise (1.5e-07, 2e+20). Shared by every correctly rounded
/// decimal rotproof prints, so that the CLN and the double-double paths agree byte for byte.
std::string decimal_layout(bool negative, const std::string& digits, long e);

/// x as a CLN float of the given decimal digits (sqrt(n) and sqrt(2 + sqrt(2)) evaluated at that
/// precision; a rational x stays exact).
cln::cl_R to_real(const exact& x, long digits);

}  // namespace rotproof::validate
