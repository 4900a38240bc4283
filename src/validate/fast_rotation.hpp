/// @file
/// Rotation matrices and quaternions of any of the 24 conventions (active or passive) in
/// double: the fast path of validate and detect, checked against the exact core in the tests.
#pragma once

#include "rotproof/convention.hpp"

#include <array>

namespace rotproof::validate {

using mat3 = std::array<double, 9>;  ///< row-major: m[3 r + c]
using quat = std::array<double, 4>;  ///< (w, x, y, z), Hamilton

/// A convention reduced to what the arithmetic needs.
struct fast_convention {
  std::array<int, 3> axes{};  ///< 0 = x, 1 = y, 2 = z, in application order
  bool intrinsic = true;
  bool passive = false;
};
fast_convention make_fast_convention(const convention& conv);

/// R = R1 R2 R3 (intrinsic) or R3 R2 R1 (extrinsic), transposed if passive; angles in radians.
/// Rx = [[1,0,0],[0,c,-s],[0,s,c]], Ry = [[c,0,s],[0,1,0],[-s,0,c]], Rz = [[c,-s,0],[s,c,0],[0,0,1]].
mat3 matrix_from_angles(const fast_convention& conv, const std::array<double, 3>& radians);

/// The product of the elementary half-angle quaternions in the same order (conjugate if passive).
quat quaternion_from_angles(const fast_convention& conv, const std::array<double, 3>& radians);

/// The active rotation matrix of a quaternion (not normalised: 1 - 2 (y^2 + z^2), ...).
mat3 matrix_from_quaternion(const quat& q);

/// Hamilton product.
quat multiply(const quat& a, const quat& b);

/// A unit quaternion of a rotation matrix (Shepperd's method, largest diagonal first), sign
/// canonical (first non-zero of w, x, y, z positive). For diagnosis only: no verdict uses it.
quat quaternion_from_matrix(const mat3& m);

mat3 transpose(const mat3& m);
double determinant(const mat3& m);

constexpr double degrees_to_radians = 0.017453292519943295;  // pi / 180, correctly rounded

}  // namespace rotproof::validate
