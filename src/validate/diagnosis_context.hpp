/// @file
/// What the diagnosis hypotheses share: the row, how it is read, and the test that an altered
/// copy passes. Internal to diagnosis*.cpp.
#pragma once

#include "validate/causes.hpp"
#include "validate/checks_impl.hpp"
#include "validate/columns.hpp"
#include "validate/fast_rotation.hpp"

#include <string>
#include <vector>

namespace rotproof::validate::detail {

struct diagnosis_context {
  const row& r;
  const schema& s;
  const check_options& options;
  fast_convention fc;
  std::vector<cause>& causes;
  /// Which representations failed their comparison with the angles: matrix, quaternion, axis-angle.
  std::array<bool, 3> off_angles{};

  /// Every numeric check of x passes at the tolerance when read with f and degrees.
  bool passes(const row& x, const fast_convention& f, bool degrees) const {
    return required_tolerance(x, s, f, degrees) <= options.tolerance;
  }
  bool passes(const row& x) const { return passes(x, fc, options.degrees); }
  /// The representations that disagreed with the angles are those of the angles read with f
  /// and degrees (the others, which agreed, stay as they are and must still agree as read now).
  bool disagreeing_fit(const fast_convention& f, bool degrees) const;
  void add(cause_kind kind, std::string text, double measure = std::numeric_limits<double>::quiet_NaN()) const {
    causes.push_back(cause{kind, std::move(text), measure});
  }
};

inline mat3 matrix_of(const row& r) {
  mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(3 * i + j)] = r.v[static_cast<std::size_t>(matrix_slot(i, j))];
  return m;
}
inline void set_matrix(row& r, const mat3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.v[static_cast<std::size_t>(matrix_slot(i, j))] = m[static_cast<std::size_t>(3 * i + j)];
}
inline quat quaternion_of(const row& r) { return {r.v[slot_qw], r.v[slot_qw + 1], r.v[slot_qw + 2], r.v[slot_qw + 3]}; }
inline void set_quaternion(row& r, const quat& q) {
  for (std::size_t i = 0; i < 4; ++i) r.v[slot_qw + i] = q[i];
}
/// The row's angles in radians as the options read them.
inline std::array<double, 3> radians_of(const row& r, bool degrees) {
  const double f = degrees ? degrees_to_radians : 1.0;
  return {r.v[0] * f, r.v[1] * f, r.v[2] * f};
}

/// "passes with --tolerance X": X is `needed` rounded up to two significant digits.
std::string passing_tolerance(double needed);

/// Rounded or float32 output (diagnosis_rounding.cpp).
void rounding_causes(const diagnosis_context& c);
/// Pole snapped, third angle forced to 0 near the pole, precision lost at the pole
/// (diagnosis_pole.cpp). Precondition: the row has angles and a matrix.
void pole_causes(const diagnosis_context& c);

}  // namespace rotproof::validate::detail
