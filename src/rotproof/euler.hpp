/// @file
/// Euler angles read back from exact matrices (the decoder), the canonical ranges, and the
/// singular set of a convention.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"

#include <array>

namespace rotproof {

/// True where the convention's angles lose a degree of freedom: for heading-attitude-bank,
/// cos(attitude) = 0 (the singularities theorem derives this from the Jacobian).
/// Precondition: angles are multiples of 15 degrees.
bool is_singular(const convention& conv, const std::array<int, 3>& degrees);

/// Canonical angles of an exact rotation matrix, decoded with Baker's formulas for
/// heading-attitude-bank: attitude = asin(m10) in [-90, 90]; heading = atan2(-m20, m00) and
/// bank = atan2(-m12, m11) in (-180, 180]; at m10 = +-1, bank = 0 and heading = atan2(m02, m22).
/// Throws std::invalid_argument when an angle is not a multiple of 15 degrees, or for a
/// convention it does not decode yet.
std::array<int, 3> to_canonical_angles(const exact_matrix& m, const convention& conv);

}  // namespace rotproof
