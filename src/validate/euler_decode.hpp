/// @file
/// Euler angles of a rotation matrix in double, for any of the 24 conventions, active or
/// passive: the regular decode, the "third angle forced to 0" decode, and the pole entry.
/// For diagnosis and for choosing stress vectors: no verdict depends on it.
#pragma once

#include "validate/fast_rotation.hpp"

#include <cstddef>

namespace rotproof::validate {

/// A convention as an active intrinsic sequence (i, j, k): extrinsic (i, j, k) with angles
/// (a, b, c) is intrinsic (k, j, i) with angles (c, b, a); passive is the transpose. The
/// decoders of every number type read the angles off this.
struct euler_sequence {
  int i, j, k;    ///< k == i for proper Euler
  int l;          ///< proper Euler: the axis that is neither i nor j
  double parity;  ///< +1 when (i, j, k) (or (i, j, l)) is a cyclic order of (x, y, z)
  bool proper;
  bool reversed;  ///< extrinsic: the decoded angles come out last first
};
euler_sequence euler_sequence_of(const fast_convention& conv);

/// The entry of a convention's matrix that depends on the middle angle alone: sign * entry =
/// sin(middle) for Tait-Bryan, cos(middle) for proper Euler. At a singularity |entry| = 1.
struct pole_entry {
  std::size_t index = 0;  ///< row-major index into the convention's matrix (m[3 r + c])
  double sign = 1;
};
pole_entry pole_entry_of(const fast_convention& conv);

/// The angles (radians) whose matrix is m, first and third in [-pi, pi] (atan2's range), the middle in
/// [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler), by atan2 throughout (so the middle
/// keeps its digits next to a pole). At an exact singularity the third is 0.
/// Precondition: m is a rotation (within rounding).
std::array<double, 3> angles_from_matrix(const fast_convention& conv, const mat3& m);

/// The decode a pole test gives once it declares m singular: the middle from the pole entry
/// (asin or acos, as such decoders do), the convention's third angle forced to 0, the first
/// from the entries that then hold first +- third.
std::array<double, 3> angles_from_matrix_third_zero(const fast_convention& conv, const mat3& m);

}  // namespace rotproof::validate
