/// @file
/// Double-precision matrices and quaternions from Euler angles for every convention.
#include "validate/fast_rotation.hpp"

#include "validate/rotation_math.hpp"

#include <cmath>

namespace rotproof::validate {

fast_convention make_fast_convention(const convention& conv) {
  fast_convention f;
  for (std::size_t i = 0; i < 3; ++i) f.axes[i] = static_cast<int>(conv.sequence[i]);
  f.intrinsic = conv.kind == frame::intrinsic;
  f.passive = conv.passive;
  return f;
}

namespace {
struct double_math {
  static double sin(double x) { return std::sin(x); }
  static double cos(double x) { return std::cos(x); }
};
}  // namespace

mat3 transpose(const mat3& m) { return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}; }

double determinant(const mat3& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

mat3 matrix_from_angles(const fast_convention& conv, const std::array<double, 3>& radians) {
  return generic_matrix_from_angles<double, double_math>(conv.axes, conv.intrinsic, conv.passive, radians);
}

quat multiply(const quat& a, const quat& b) { return quaternion_product(a, b); }

quat quaternion_from_angles(const fast_convention& conv, const std::array<double, 3>& radians) {
  return generic_quaternion_from_angles<double, double_math>(conv.axes, conv.intrinsic, conv.passive, radians);
}

mat3 matrix_from_quaternion(const quat& q) { return generic_matrix_from_quaternion(q); }

quat quaternion_from_matrix(const mat3& m) {
  const double trace = m[0] + m[4] + m[8];
  quat q{};
  // Shepperd: divide by the largest of 4w^2, 4x^2, 4y^2, 4z^2 so that nothing cancels.
  if (trace >= m[0] && trace >= m[4] && trace >= m[8]) {
    const double s = 2 * std::sqrt(std::fmax(0.0, 1 + trace));
    q = {s / 4, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s};
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const double s = 2 * std::sqrt(std::fmax(0.0, 1 + m[0] - m[4] - m[8]));
    q = {(m[7] - m[5]) / s, s / 4, (m[1] + m[3]) / s, (m[2] + m[6]) / s};
  } else if (m[4] >= m[8]) {
    const double s = 2 * std::sqrt(std::fmax(0.0, 1 + m[4] - m[0] - m[8]));
    q = {(m[2] - m[6]) / s, (m[1] + m[3]) / s, s / 4, (m[5] + m[7]) / s};
  } else {
    const double s = 2 * std::sqrt(std::fmax(0.0, 1 + m[8] - m[0] - m[4]));
    q = {(m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, s / 4};
  }
  for (double c : q) {
    if (c == 0) continue;
    if (c < 0)
      for (double& d : q) d = -d;
    break;
  }
  return q;
}

}  // namespace rotproof::validate
