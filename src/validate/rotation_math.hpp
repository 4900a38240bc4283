/// @file
/// Matrices and quaternions from Euler angles, written once for any number type (double for
/// the fast path, CLN reals for the precise one). Math supplies sin, cos for that type.
#pragma once

#include "rotproof/convention.hpp"

#include <array>

namespace rotproof::validate {

/// Elementary rotation about axis 0 (x), 1 (y) or 2 (z), row-major.
template <class T>
std::array<T, 9> elementary_matrix(int about, const T& c, const T& s) {
  const T zero(0), one(1);
  switch (about) {
    case 0: return {one, zero, zero, zero, c, -s, zero, s, c};
    case 1: return {c, zero, s, zero, one, zero, -s, zero, c};
    default: return {c, -s, zero, s, c, zero, zero, zero, one};
  }
}

template <class T>
std::array<T, 9> matrix_product(const std::array<T, 9>& a, const std::array<T, 9>& b) {
  std::array<T, 9> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
  return out;
}

template <class T>
std::array<T, 9> matrix_transpose(const std::array<T, 9>& m) {
  return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
}

template <class T>
std::array<T, 4> quaternion_product(const std::array<T, 4>& a, const std::array<T, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

/// R1 R2 R3 (intrinsic) or R3 R2 R1 (extrinsic), transposed if passive. Angles in radians.
template <class T, class Math>
std::array<T, 9> generic_matrix_from_angles(const std::array<int, 3>& axes, bool intrinsic, bool passive,
                                            const std::array<T, 3>& radians) {
  std::array<std::array<T, 9>, 3> e;
  for (std::size_t i = 0; i < 3; ++i) e[i] = elementary_matrix<T>(axes[i], Math::cos(radians[i]), Math::sin(radians[i]));
  const std::array<T, 9> m = compose(intrinsic ? frame::intrinsic : frame::extrinsic, e[0], e[1], e[2],
                                     [](const std::array<T, 9>& a, const std::array<T, 9>& b) { return matrix_product(a, b); });
  return passive ? matrix_transpose(m) : m;
}

/// The elementary half-angle quaternions multiplied in the matrices' order; conjugate if passive.
template <class T, class Math>
std::array<T, 4> generic_quaternion_from_angles(const std::array<int, 3>& axes, bool intrinsic, bool passive,
                                                const std::array<T, 3>& radians) {
  std::array<std::array<T, 4>, 3> e;
  for (std::size_t i = 0; i < 3; ++i) {
    const T half = radians[i] / 2;
    e[i] = {Math::cos(half), T(0), T(0), T(0)};
    e[i][static_cast<std::size_t>(axes[i]) + 1] = Math::sin(half);
  }
  std::array<T, 4> q = compose(intrinsic ? frame::intrinsic : frame::extrinsic, e[0], e[1], e[2],
                               [](const std::array<T, 4>& a, const std::array<T, 4>& b) { return quaternion_product(a, b); });
  if (passive) q = {q[0], -q[1], -q[2], -q[3]};
  return q;
}

/// The active matrix of a quaternion, not normalised.
template <class T>
std::array<T, 9> generic_matrix_from_quaternion(const std::array<T, 4>& q) {
  const T& w = q[0];
  const T& x = q[1];
  const T& y = q[2];
  const T& z = q[3];
  const T one(1), two(2);
  return {one - two * (y * y + z * z), two * (x * y - z * w),       two * (x * z + y * w),
          two * (x * y + z * w),       one - two * (x * x + z * z), two * (y * z - x * w),
          two * (x * z - y * w),       two * (y * z + x * w),       one - two * (x * x + y * y)};
}

}  // namespace rotproof::validate
