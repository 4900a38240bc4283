/// @file
/// The checks of one value, independent of any test framework: a rotation within T, the same
/// rotation as an expected one, the rotation of given Euler angles. Each is one row handed to
/// validate_arrays, so tolerance, verdicts and causes are validate's.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/testing/adapters.hpp"
#include "rotproof/testing/verdict.hpp"
#include "validate/arrays.hpp"

#include <array>
#include <cmath>
#include <string>

namespace rotproof::testing {

namespace detail {

/// Any convention serves a check that has no angles: only validity and consistency are judged.
inline validate::check_options options_without_angles(double tolerance) {
  validate::check_options o;
  o.conv = heading_attitude_bank();
  o.tolerance = tolerance;
  o.words = matcher_option_words;
  return o;
}

/// The quaternion of a rotation matrix (Shepperd's method: the largest of 1 + trace and the
/// 1 + 2 m_ii - trace decides which component is divided by, so nothing is lost near any of
/// them), in long double so that its rounding stays far below any tolerance a test asks for.
inline std::array<double, 4> quaternion_of(const matrix_entries& e) {
  const auto m = [&](int r, int c) { return static_cast<long double>(e.rows[std::size_t(e.size * r + c)]); };
  const long double t = m(0, 0) + m(1, 1) + m(2, 2);
  long double w, x, y, z;
  if (t >= m(0, 0) && t >= m(1, 1) && t >= m(2, 2)) {
    const long double s = 2 * std::sqrt(1 + t);
    w = s / 4, x = (m(2, 1) - m(1, 2)) / s, y = (m(0, 2) - m(2, 0)) / s, z = (m(1, 0) - m(0, 1)) / s;
  } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    const long double s = 2 * std::sqrt(1 + 2 * m(0, 0) - t);
    w = (m(2, 1) - m(1, 2)) / s, x = s / 4, y = (m(0, 1) + m(1, 0)) / s, z = (m(0, 2) + m(2, 0)) / s;
  } else if (m(1, 1) >= m(2, 2)) {
    const long double s = 2 * std::sqrt(1 + 2 * m(1, 1) - t);
    w = (m(0, 2) - m(2, 0)) / s, x = (m(0, 1) + m(1, 0)) / s, y = s / 4, z = (m(1, 2) + m(2, 1)) / s;
  } else {
    const long double s = 2 * std::sqrt(1 + 2 * m(2, 2) - t);
    w = (m(1, 0) - m(0, 1)) / s, x = (m(0, 2) + m(2, 0)) / s, y = (m(1, 2) + m(2, 1)) / s, z = s / 4;
  }
  return {double(w), double(x), double(y), double(z)};
}

/// R(q) row-major, in long double; q as given (not normalised, so that a bad q shows).
inline std::array<double, 9> matrix_of(const std::array<double, 4>& q) {
  const auto ld = [](double v) { return static_cast<long double>(v); };
  const long double w = ld(q[0]), x = ld(q[1]), y = ld(q[2]), z = ld(q[3]);
  return {double(1 - 2 * (y * y + z * z)), double(2 * (x * y - w * z)),     double(2 * (x * z + w * y)),
          double(2 * (x * y + w * z)),     double(1 - 2 * (x * x + z * z)), double(2 * (y * z - w * x)),
          double(2 * (x * z - w * y)),     double(2 * (y * z + w * x)),     double(1 - 2 * (x * x + y * y))};
}

/// The axis-angle of a quaternion (axis x y z, angle in degrees in [0, 360)), in long double. The
/// quaternion counts as the rotation it normalises to; at the identity the axis is (1, 0, 0).
inline std::array<double, 4> axis_angle_of(const std::array<double, 4>& q) {
  const auto ld = [](double v) { return static_cast<long double>(v); };
  const long double w = ld(q[0]), x = ld(q[1]), y = ld(q[2]), z = ld(q[3]);
  const long double v = std::sqrt(x * x + y * y + z * z);
  constexpr long double degrees_per_radian = 57.295779513082320876798154814105170332L;
  const long double angle = 2 * std::atan2(v, w) * degrees_per_radian;
  if (v == 0) return {1, 0, 0, double(angle)};
  return {double(x / v), double(y / v), double(z / v), double(angle)};
}

inline validate::rotation_arrays one_row() {
  validate::rotation_arrays a;
  a.rows = 1;
  return a;
}

/// The value tested, a matrix or a quaternion, into the row's arrays; m and q keep its numbers
/// (the arrays point into them).
template <class R>
void put_value(const R& value, validate::rotation_arrays& a, matrix_entries& m, std::array<double, 4>& q) {
  if constexpr (is_matrix_v<R>) {
    m = read_matrix(value);
    a.matrices = m.rows.data();
    a.matrix_size = m.size;
  } else {
    q = read_quaternion(value);
    a.quaternions = q.data();
  }
}

}  // namespace detail

/// Is the matrix (orthogonal, determinant 1) or quaternion (unit) within T of a true rotation,
/// in validate's meaning of T (every entry within T of a rotation's)?
template <class R>
verdict check_is_rotation(const R& value, double tolerance = 1e-9) {
  validate::rotation_arrays a = detail::one_row();
  matrix_entries m;
  std::array<double, 4> q{};
  detail::put_value(value, a, m, q);
  return detail::run_validate(a, detail::options_without_angles(tolerance), "");
}

/// Do the two describe the same rotation, each within T of it (quaternions: q and -q alike)? First
/// the value found must be a rotation by itself (as check_is_rotation). Then both land in one
/// validate row, compared by validate's own check and diagnosed by its causes, the expected one
/// where that check keeps its reference (so "expected" and "found" in the text mean what they
/// say): against a matrix, the matrix found goes in as its quaternion; against a quaternion, a
/// quaternion found goes in as its axis-angle (a matrix found as its quaternion, the expected
/// quaternion as R(q)). Conversions are in long double; the text's first line says what the row
/// holds. Causes follow: a matrix found transposed, a quaternion found conjugate (against a
/// matrix validate names that "the transposed matrix", the same mistake) or, against a matrix, in
/// (x, y, z, w) order. Two quaternions in (x, y, z, w) order against each other are not named.
template <class A, class E>
verdict check_same_rotation(const A& actual, const E& expected, double tolerance = 1e-9) {
  verdict valid = check_is_rotation(actual, tolerance);
  if (!valid.ok) {
    valid.text = "the value found is not a rotation within " + detail::tolerance_string(tolerance) + ":\n" + valid.text;
    return valid;
  }
  validate::rotation_arrays a = detail::one_row();
  matrix_entries m;
  std::array<double, 4> q{};
  std::array<double, 4> axis_angle{};
  std::string note;
  if constexpr (is_matrix_v<A>) {
    if constexpr (is_matrix_v<E>) {
      m = read_matrix(expected);
      note = "the row holds the expected matrix and, as its quaternion, the matrix found";
    } else {
      const std::array<double, 9> r = detail::matrix_of(read_quaternion(expected));
      for (std::size_t k = 0; k < 9; ++k) m.rows[k] = r[k];
      note = "the row holds, as its matrix, R(q) of the expected quaternion and, as its quaternion, the matrix found";
    }
    q = detail::quaternion_of(read_matrix(actual));
  } else if constexpr (is_matrix_v<E>) {
    m = read_matrix(expected);
    q = read_quaternion(actual);
    note = "the row holds the expected matrix and the quaternion found";
  } else {
    q = read_quaternion(expected);
    axis_angle = detail::axis_angle_of(read_quaternion(actual));
    note = "the row holds the expected quaternion and, as its axis-angle (degrees), the quaternion found";
  }
  if constexpr (is_matrix_v<A> || is_matrix_v<E>) {
    a.matrices = m.rows.data();
    a.matrix_size = m.size;
  } else {
    a.axis_angles = axis_angle.data();
  }
  a.quaternions = q.data();
  return detail::run_validate(a, detail::options_without_angles(tolerance), note);
}

/// Is the matrix or quaternion the rotation of these Euler angles in the named convention
/// (any spelling `rotproof conventions` lists: "YZX", "intrinsic-zyx", "3-2-1", ...), within T?
/// Angles in degrees by default. Throws std::invalid_argument for a spelling that names none.
template <class R, class Angles>
verdict check_euler_angles(const R& value, const std::string& convention_name, const Angles& angles,
                           angle_unit unit = angle_unit::degrees, double tolerance = 1e-9) {
  validate::check_options o;
  o.conv = find_convention(convention_name);
  o.degrees = unit == angle_unit::degrees;
  o.tolerance = tolerance;
  o.words = matcher_option_words;
  o.angle_notes = false;  // the angles are the expected ones: their ranges say nothing of the value tested
  validate::rotation_arrays a = detail::one_row();
  const std::array<double, 3> t = read_angles(angles);
  a.angles = t.data();
  matrix_entries m;
  std::array<double, 4> q{};
  detail::put_value(value, a, m, q);
  return detail::run_validate(a, o, "");
}

}  // namespace rotproof::testing
