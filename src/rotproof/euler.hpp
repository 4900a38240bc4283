/// @file
/// Euler angles read back from exact matrices (the decoder) for all 24 conventions, active or
/// passive, and their canonical ranges.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"

#include <array>
#include <optional>
#include <vector>

namespace rotproof {

/// True when the angles lie in the convention's canonical ranges: first and third in
/// (-180, 180]; middle in [-90, 90] (Tait-Bryan) or [0, 180] (proper Euler); and, at a
/// singular middle angle (+-90, resp. 0 or 180), the third angle 0.
bool in_canonical_ranges(const convention& conv, const std::array<int, 3>& degrees);

/// Canonical angles of an exact rotation matrix. For intrinsic Tait-Bryan (i, j, k) with
/// parity e (+1 for cyclic XYZ order): sin(b) = e m[i][k], a = atan2(-e m[j][k], m[k][k]),
/// c = atan2(-e m[i][j], m[i][i]); for proper Euler (i, j, i) with k the remaining axis:
/// cos(b) = m[i][i], a = atan2(m[j][i], -e m[k][i]), c = atan2(m[i][j], e m[i][k]). At a
/// singularity c = 0 and a = atan2(e m[k][j], m[j][j]). Extrinsic conventions decode as the
/// reversed intrinsic sequence (and, when singular, via the transpose so that their own third
/// angle is the zero one); passive ones decode the transpose.
/// Throws std::invalid_argument when an angle is not a multiple of 15 degrees.
std::array<int, 3> to_canonical_angles(const exact_matrix& m, const convention& conv);

/// The canonical angles among the triples that reach one matrix (degrees, any turn): the one
/// triple that lies in the canonical ranges once each angle is taken in (-180, 180]; nullopt
/// when none or several do. On a grid whose step divides 180 the canonical triple of every
/// grid matrix is itself on the grid (the mirror triple of a regular one, and (a +- c, b, 0)
/// of a singular one, are), so the table picks it by integer work instead of decoding.
std::optional<std::array<int, 3>> canonical_among(const std::vector<std::array<int, 3>>& triples, const convention& conv);

}  // namespace rotproof
