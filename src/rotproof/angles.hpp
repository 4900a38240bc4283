/// @file
/// Exact inverse trigonometry on the 15-degree lattice: which multiple of 15 degrees has this
/// exact cosine and sine. Used to read angles back from exact matrices without rounding.
#pragma once

#include "rotproof/exact.hpp"

#include <optional>

namespace rotproof {

/// The angle in (-180, 180] with direction (x, y), i.e. atan2(y, x), when it is a multiple
/// of 15 degrees; nullopt otherwise or for x = y = 0.
std::optional<int> atan2_degrees(const exact& y, const exact& x);

/// asin(s) in [-90, 90] when it is a multiple of 15 degrees.
std::optional<int> asin_degrees(const exact& s);

/// acos(c) in [0, 180] when it is a multiple of 15 degrees.
std::optional<int> acos_degrees(const exact& c);

/// The representative of an angle in (-180, 180].
int wrap_degrees(int degrees);

}  // namespace rotproof
