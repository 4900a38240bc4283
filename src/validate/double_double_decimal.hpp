/// @file
/// Correctly rounded 17-significant-digit decimals of double-double values known within an
/// error bound: the fast twin of round_to_17_digits, with the same layout.
#pragma once

#include "validate/double_double.hpp"

#include <optional>
#include <string>

namespace rotproof::validate {

/// The 17-digit decimal of the real x, where |x - v| <= bound, when every real within the
/// bound rounds to it; nullopt otherwise (and for |v| <= bound, |v| < 1e-24 or |v| >= 1e16),
/// when the caller must compute x more precisely.
std::optional<std::string> certified_17_digits(const double_double& v, double bound);

}  // namespace rotproof::validate
