/// @file
/// Euler decoding by axis indices: every convention reduced to an active intrinsic sequence.
#include "validate/euler_decode.hpp"

#include <cmath>

namespace rotproof::validate {
namespace {

// The active matrix of the intrinsic sequence: the passive convention's matrix transposed.
double entry(const fast_convention& conv, const mat3& m, int r, int c) {
  return conv.passive ? m[static_cast<std::size_t>(3 * c + r)] : m[static_cast<std::size_t>(3 * r + c)];
}

std::array<double, 3> in_convention_order(const euler_sequence& s, double a, double b, double c) {
  return s.reversed ? std::array<double, 3>{c, b, a} : std::array<double, 3>{a, b, c};
}

}  // namespace

euler_sequence euler_sequence_of(const fast_convention& conv) {
  euler_sequence s{};
  s.reversed = !conv.intrinsic;
  s.i = s.reversed ? conv.axes[2] : conv.axes[0];
  s.j = conv.axes[1];
  s.k = s.reversed ? conv.axes[0] : conv.axes[2];
  s.proper = s.i == s.k;
  s.l = 3 - s.i - s.j;
  const int third = s.proper ? s.l : s.k;
  s.parity = (s.j - s.i + 3) % 3 == 1 && (third - s.j + 3) % 3 == 1 ? 1.0 : -1.0;
  return s;
}

pole_entry pole_entry_of(const fast_convention& conv) {
  const euler_sequence s = euler_sequence_of(conv);
  // Tait-Bryan: M[i][k] = parity sin(b); proper Euler: M[i][i] = cos(b).
  const int r = s.i, c = s.proper ? s.i : s.k;
  const std::size_t index = conv.passive ? static_cast<std::size_t>(3 * c + r) : static_cast<std::size_t>(3 * r + c);
  return {index, s.proper ? 1.0 : s.parity};
}

std::array<double, 3> angles_from_matrix(const fast_convention& conv, const mat3& m) {
  const euler_sequence s = euler_sequence_of(conv);
  const auto e = [&](int r, int c) { return entry(conv, m, r, c); };
  const double p = s.parity;
  double a = 0, b = 0, c = 0;
  if (!s.proper) {
    // Row i = (cos b cos c, -p cos b sin c, p sin b); column k = (p sin b, -p sin a cos b, cos a cos b).
    const double cos_b = std::hypot(e(s.i, s.i), e(s.i, s.j));
    b = std::atan2(p * e(s.i, s.k), cos_b);
    if (cos_b == 0) return angles_from_matrix_third_zero(conv, m);
    a = std::atan2(-p * e(s.j, s.k), e(s.k, s.k));
    c = std::atan2(-p * e(s.i, s.j), e(s.i, s.i));
  } else {
    // Row i = (cos b, sin b sin c, p sin b cos c) over (i, j, l); column i = (cos b, sin a sin b, -p cos a sin b).
    const double sin_b = std::hypot(e(s.i, s.j), e(s.i, s.l));
    b = std::atan2(sin_b, e(s.i, s.i));
    if (sin_b == 0) return angles_from_matrix_third_zero(conv, m);
    a = std::atan2(e(s.j, s.i), -p * e(s.l, s.i));
    c = std::atan2(e(s.i, s.j), p * e(s.i, s.l));
  }
  return in_convention_order(s, a, b, c);
}

std::array<double, 3> angles_from_matrix_third_zero(const fast_convention& conv, const mat3& m) {
  const auto e = [&](int r, int c) { return entry(conv, m, r, c); };
  const pole_entry pe = pole_entry_of(conv);
  const double v = std::fmax(-1.0, std::fmin(1.0, pe.sign * m[pe.index]));
  const double b = euler_sequence_of(conv).proper ? std::acos(v) : std::asin(v);
  // With the convention's third angle 0, M = R1(a) R2(b) (intrinsic) or R2(b) R1(a)
  // (extrinsic), R1 about axis i and R2 about j; e_i x e_j = p e_across.
  const int i = conv.axes[0], j = conv.axes[1], across = 3 - i - j;
  const double p = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
  double a = 0;
  if (conv.intrinsic) {
    // Column j is R1(a) e_j = cos a e_j + p sin a e_across.
    a = std::atan2(p * e(across, j), e(j, j));
  } else {
    // Row j is e_j^T R1(a) = cos a e_j^T - p sin a e_across^T.
    a = std::atan2(-p * e(j, across), e(j, j));
  }
  return {a, b, 0.0};
}

}  // namespace rotproof::validate
