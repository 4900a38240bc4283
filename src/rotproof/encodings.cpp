/// @file
/// Quaternion and axis-angle construction, canonical signs, and conversion to matrices.
#include "rotproof/encodings.hpp"

#include "rotproof/angles.hpp"

#include <stdexcept>

namespace rotproof {

quaternion canonical_sign(const quaternion& q) {
  for (const exact* c : {&q.w, &q.x, &q.y, &q.z}) {
    if (c->is_zero()) continue;
    if (c->sign() > 0) return q;
    return quaternion{-q.w, -q.x, -q.y, -q.z};
  }
  return q;
}

quaternion operator*(const quaternion& a, const quaternion& b) {
  // (w1, v1)(w2, v2) = (w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2)
  return quaternion{a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

namespace {
quaternion elementary_quaternion(axis about, int degrees) {
  if (degrees % 2 != 0) throw std::invalid_argument("from_euler(): odd angle " + std::to_string(degrees));
  const exact c = cos_degrees(degrees / 2);
  const exact s = sin_degrees(degrees / 2);
  quaternion q{c, 0, 0, 0};
  if (about == axis::x) q.x = s;
  if (about == axis::y) q.y = s;
  if (about == axis::z) q.z = s;
  return q;
}
}  // namespace

quaternion from_euler(const convention& conv, const std::array<int, 3>& degrees) {
  const quaternion q1 = elementary_quaternion(conv.sequence[0], degrees[0]);
  const quaternion q2 = elementary_quaternion(conv.sequence[1], degrees[1]);
  const quaternion q3 = elementary_quaternion(conv.sequence[2], degrees[2]);
  // Same composition order as the matrices (see rotation_matrix).
  const quaternion active = conv.kind == frame::intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
  // Passive: the inverse rotation, i.e. the conjugate.
  return conv.passive ? quaternion{active.w, -active.x, -active.y, -active.z} : active;
}

exact_matrix to_matrix(const quaternion& q) {
  const exact two = 2;
  exact_matrix m;
  m[0][0] = exact(1) - two * (q.y * q.y + q.z * q.z);
  m[0][1] = two * (q.x * q.y - q.z * q.w);
  m[0][2] = two * (q.x * q.z + q.y * q.w);
  m[1][0] = two * (q.x * q.y + q.z * q.w);
  m[1][1] = exact(1) - two * (q.x * q.x + q.z * q.z);
  m[1][2] = two * (q.y * q.z - q.x * q.w);
  m[2][0] = two * (q.x * q.z - q.y * q.w);
  m[2][1] = two * (q.y * q.z + q.x * q.w);
  m[2][2] = exact(1) - two * (q.x * q.x + q.y * q.y);
  return m;
}

exact_matrix to_matrix(const axis_angle& aa) {
  const exact& x = aa.axis[0];
  const exact& y = aa.axis[1];
  const exact& z = aa.axis[2];
  const exact_matrix k{{{0, -z, y}, {z, 0, -x}, {-y, x, 0}}};
  const exact s = sin_degrees(aa.angle_degrees);
  const exact one_minus_c = exact(1) - cos_degrees(aa.angle_degrees);
  const exact_matrix k2 = k * k;
  exact_matrix r = identity_matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] += s * k[i][j] + one_minus_c * k2[i][j];
  return r;
}

axis_angle to_axis_angle(const exact_matrix& m) {
  const exact trace = m[0][0] + m[1][1] + m[2][2];
  // trace = 1 + 2 cos(angle)
  const std::optional<int> angle = acos_degrees((trace - exact(1)) * rational(1, 2));
  if (!angle) {
    throw std::invalid_argument("to_axis_angle(): angle of " + to_string(m) +
                                " is not a multiple of 15 degrees");
  }
  axis_angle aa;
  aa.angle_degrees = *angle;
  if (*angle == 0) {
    aa.axis = {1, 0, 0};  // any axis; (1, 0, 0) by convention
    return aa;
  }
  if (*angle == 180) {
    // R = 2 n n^T - I: n_i^2 = (R_ii + 1) / 2 and n_i n_j = R_ij / 2; start from the largest
    // diagonal entry so that n_i is not zero.
    int i = 0;
    for (int k = 1; k < 3; ++k)
      if ((m[k][k] - m[i][i]).sign() > 0) i = k;
    const exact diagonal = (m[i][i] + exact(1)) * rational(1, 2);
    if (!diagonal.is_rational()) throw std::invalid_argument("to_axis_angle(): irrational half-turn axis");
    const exact ni = exact::sqrt_of(diagonal.rational_value());
    for (int j = 0; j < 3; ++j) aa.axis[j] = j == i ? ni : m[i][j] * (exact(2) * ni).inverse();
    for (const exact& c : aa.axis) {
      if (c.is_zero()) continue;
      if (c.sign() < 0)
        for (exact& d : aa.axis) d = -d;
      break;
    }
    return aa;
  }
  // The antisymmetric part of R is sin(angle) K.
  const exact scale = (exact(2) * sin_degrees(*angle)).inverse();
  aa.axis = {(m[2][1] - m[1][2]) * scale, (m[0][2] - m[2][0]) * scale, (m[1][0] - m[0][1]) * scale};
  return aa;
}

}  // namespace rotproof
