/// @file
/// Exact quaternions and axis-angle pairs: building them, their canonical signs, and the
/// matrices they stand for.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"

#include <array>

namespace rotproof {

struct quaternion {
  exact w, x, y, z;
  friend bool operator==(const quaternion& a, const quaternion& b) {
    return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
  }
};

/// Rotation by angle_degrees in [0, 180] about a unit axis.
struct axis_angle {
  exact_vector axis;
  int angle_degrees = 0;
};

/// q or -q, whichever has its first non-zero component of (w, x, y, z) positive.
quaternion canonical_sign(const quaternion& q);

/// Hamilton product a * b.
quaternion operator*(const quaternion& a, const quaternion& b);

/// The half-angle quaternion of an Euler triple: the product of the elementary quaternions
/// (cos(t/2), sin(t/2) * axis) in the order the convention composes matrices. For
/// heading-attitude-bank this expands to w = c1c2c3 - s1s2s3, x = s1s2c3 + c1c2s3,
/// y = s1c2c3 + c1s2s3, z = c1s2c3 - s1c2s3. Precondition: angles are multiples of 30 degrees.
quaternion from_euler(const convention& conv, const std::array<int, 3>& degrees);

/// The active rotation matrix of a unit quaternion.
exact_matrix to_matrix(const quaternion& q);

/// Rodrigues: R = I + sin(t) K + (1 - cos(t)) K^2, K the cross-product matrix of the axis.
exact_matrix to_matrix(const axis_angle& aa);

/// The axis-angle pair of a rotation matrix, canonical: angle in [0, 180]; axis (1, 0, 0) at 0;
/// at 180 the first non-zero axis component positive. Precondition: the angle is a multiple of
/// 15 degrees (true for every 90-degree grid orientation); throws std::invalid_argument if not.
axis_angle to_axis_angle(const exact_matrix& m);

}  // namespace rotproof
