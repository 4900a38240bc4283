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
  diagnosis_context(const row& row_, const schema& schema_, const check_options& options_, std::vector<cause>& causes_)
      : r(row_), s(schema_), options(options_), fc(make_fast_convention(options_.conv)), causes(causes_) {}
  const row& r;
  const schema& s;
  const check_options& options;
  fast_convention fc;
  std::vector<cause>& causes;
  /// Which representations failed their comparison with the angles: matrix, quaternion, axis-angle.
  std::array<bool, 3> off_angles{};
  /// The readings of the angles (any convention, either unit) whose matrix is near the row's,
  /// when the row has angles and a matrix: a cheap screen before the full checks.
  std::vector<std::size_t> near_readings;  ///< reading_index of each, in the screen's order
  bool screened = false;
  void screen_readings();
  bool may_fit(const fast_convention& f, bool degrees) const {
    if (!screened) return true;
    const std::size_t k = reading_index(f, degrees);
    for (std::size_t n : near_readings)
      if (n == k) return true;
    return false;
  }
  static std::size_t reading_index(const fast_convention& f, bool degrees) {
    const auto seq = static_cast<std::size_t>(9 * f.axes[0] + 3 * f.axes[1] + f.axes[2]);
    return ((seq * 2 + (f.intrinsic ? 1 : 0)) * 2 + (f.passive ? 1 : 0)) * 2 + (degrees ? 1 : 0);
  }

  std::array<double, 13> allowed{};  ///< allowed_error per check_kind at the tolerance

  /// Every numeric check of x passes at the tolerance when read with f and degrees.
  bool passes(const row& x, const fast_convention& f, bool degrees) const { return all_pass(x, s, f, degrees, allowed); }
  bool passes(const row& x) const { return passes(x, fc, options.degrees); }
  /// The whole row read with f and degrees, screened first.
  bool reads_as(const fast_convention& f, bool degrees) const { return may_fit(f, degrees) && passes(r, f, degrees); }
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

/// "passes with --tolerance X" (the tolerance as words spells it): X is `needed` rounded up to
/// two significant digits.
std::string passing_tolerance(double needed, const option_words& words);

/// Rounded or float32 output (diagnosis_rounding.cpp).
void rounding_causes(const diagnosis_context& c);
/// Pole snapped, third angle forced to 0 near the pole, precision lost at the pole
/// (diagnosis_pole.cpp). Precondition: the row has angles and a matrix.
void pole_causes(const diagnosis_context& c);

}  // namespace rotproof::validate::detail
