/// @file
/// The checks written once for double (with a rounding-error bound per check) and for CLN
/// reals (the precise path): internal to checker.cpp and precise.cpp.
#pragma once

#include "validate/checks.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/rotation_math.hpp"

#include <array>
#include <cmath>
#include <type_traits>

namespace rotproof::validate::detail {

constexpr double unit_roundoff = 0x1p-53;

// No default member initialisers: the fast path's list of 56 is filled, not cleared, per row.
template <class T>
struct check_value {
  check_kind kind;
  int item;
  T expected;
  T found;
  T error;
  T allowed;     ///< allowed_error(kind, tolerance): the check passes when error <= allowed
  double bound;  ///< double path: |computed error - true error| <= bound
};

/// allowed_error (checks.hpp) in the checks' number type. Math: sqrt.
template <class T, class Math>
T allowed_error_in(check_kind kind, const T& t) {
  switch (kind) {
    case check_kind::matrix_orthogonal: return 2 * Math::sqrt(T(3)) * t + 3 * t * t;
    case check_kind::matrix_determinant: {
      const T r3 = Math::sqrt(T(3));
      return 3 * r3 * t + 18 * t * t + 18 * r3 * t * t * t;
    }
    case check_kind::quaternion_norm: return 2 * t;
    case check_kind::axis_norm: return Math::sqrt(T(3)) * t;
    case check_kind::quaternion_vs_matrix: return (1 + 4 * Math::sqrt(T(2))) * t + 4 * t * t;
    case check_kind::axis_angle_vs_angles: return 3 * t / 2 + t * t;
    case check_kind::axis_angle_vs_quaternion: return 5 * t / 2 + t * t;
    case check_kind::axis_angle_vs_matrix: return (1 + 6 * Math::sqrt(T(2))) * t + 12 * t * t;
    default: return t;
  }
}

/// The double arithmetic of the fast path.
struct double_math {
  static double from_double(double x) { return x; }
  static double radians(double x, bool degrees) { return degrees ? x * degrees_to_radians : x; }
  static double sin(double x) { return std::sin(x); }
  static double cos(double x) { return std::cos(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double abs(double x) { return std::fabs(x); }
};

template <class T>
struct check_list {
  std::array<check_value<T>, 56> items;
  int size = 0;
  std::array<T, 13> allowed{};  ///< per check_kind, at the run's tolerance (set_allowed)
  void add(check_kind kind, int item, const T& expected, const T& found, const T& error, double bound) {
    items[static_cast<std::size_t>(size++)] =
        check_value<T>{kind, item, expected, found, error, allowed[static_cast<std::size_t>(kind)], bound};
  }
};

template <class T, class Math>
void set_allowed(check_list<T>& list, const T& tolerance) {
  for (std::size_t k = 0; k < list.allowed.size(); ++k)
    list.allowed[k] = allowed_error_in<T, Math>(static_cast<check_kind>(k), tolerance);
}

/// The smallest tolerance at which every numeric check of r passes, in double with the
/// convention fc (no lattice references, no CLN): diagnosis asks it of altered copies of a row.
double required_tolerance(const row& r, const schema& s, const fast_convention& fc, bool degrees);
/// Whether every numeric check of r passes, each against allowed[its kind]; the same reading.
bool all_pass(const row& r, const schema& s, const fast_convention& fc, bool degrees, const std::array<double, 13>& allowed);

/// The reference a row's angles give (when it has angles).
template <class T>
struct angle_reference {
  std::array<T, 9> m;
  std::array<T, 4> q;
  double bound = 0;  ///< double path: error of each entry
};

/// Runs every check that applies to the row. Math: from_double, radians, sin, cos, sqrt, abs.
template <class T, class Math>
void compute_checks(const row& r, const schema& s, bool degrees, const angle_reference<T>* ref, check_list<T>& out) {
  constexpr bool fast = std::is_same_v<T, double>;
  constexpr double u = unit_roundoff;
  const auto value = [&](int slot) { return Math::from_double(r.v[static_cast<std::size_t>(slot)]); };
  const auto mag = [&](int slot) { return std::fabs(r.v[static_cast<std::size_t>(slot)]); };
  const T zero(0), one(1);
  out.size = 0;

  std::array<T, 9> m{};
  if (s.matrix_size != 0) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(3 * i + j)] = value(matrix_slot(i, j));
    // Orthogonal: (M^T M)[i][j] = sum_k m[k][i] m[k][j] = delta_ij (upper triangle: it is symmetric).
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) {
        T dot = zero;
        double size = 0;
        for (int k = 0; k < 3; ++k) {
          dot += m[static_cast<std::size_t>(3 * k + i)] * m[static_cast<std::size_t>(3 * k + j)];
          if constexpr (fast) size += mag(matrix_slot(k, i)) * mag(matrix_slot(k, j));
        }
        const T expected = i == j ? one : zero;
        const T error = Math::abs(dot - expected);
        double bound = 0;
        if constexpr (fast) bound = 4 * u * size + 2 * u * (error + 1);
        out.add(check_kind::matrix_orthogonal, 3 * i + j, expected, dot, error, bound);
      }
    }
    // det M by cofactors of the first row.
    const T det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                  m[2] * (m[3] * m[7] - m[4] * m[6]);
    const T det_error = Math::abs(det - one);
    double det_bound = 0;
    if constexpr (fast) {
      const auto a = [&](int i) { return std::fabs(m[static_cast<std::size_t>(i)]); };
      const double permanent = a(0) * (a(4) * a(8) + a(5) * a(7)) + a(1) * (a(3) * a(8) + a(5) * a(6)) +
                               a(2) * (a(3) * a(7) + a(4) * a(6));
      det_bound = 8 * u * permanent + 2 * u * (det_error + 1);
    }
    out.add(check_kind::matrix_determinant, 0, one, det, det_error, det_bound);
    if (s.matrix_size == 4) {
      for (int c = 0; c < 4; ++c) {
        const T expected = c == 3 ? one : zero;
        const T found = value(matrix_slot(3, c));
        const T error = Math::abs(found - expected);
        double bound = 0;
        if constexpr (fast) bound = 2 * u * (error + 1);
        out.add(check_kind::matrix_bottom_row, c, expected, found, error, bound);
      }
    }
  }

  std::array<T, 4> q{};
  double q_size = 0;  // sum of squares, for bounds
  if (s.has_quaternion) {
    T sum = zero;
    for (int i = 0; i < 4; ++i) {
      q[static_cast<std::size_t>(i)] = value(slot_qw + i);
      sum += q[static_cast<std::size_t>(i)] * q[static_cast<std::size_t>(i)];
      q_size += mag(slot_qw + i) * mag(slot_qw + i);
    }
    const T norm = Math::sqrt(sum);
    const T error = Math::abs(norm - one);
    double bound = 0;
    if constexpr (fast) bound = 8 * u * (1 + q_size) + 2 * u * error;
    out.add(check_kind::quaternion_norm, 0, one, norm, error, bound);
  }

  // The axis-angle as a quaternion (cos(t/2), sin(t/2) axis): q and -q are the same rotation,
  // and at t = 0 every axis gives the identity, as it should.
  std::array<T, 4> qa{};
  double qa_bound = 0;
  if (s.has_axis_angle) {
    T sum = zero;
    double axis_size = 0;
    for (int i = 0; i < 3; ++i) {
      const T a = value(slot_axis_x + i);
      sum += a * a;
      axis_size += mag(slot_axis_x + i);
    }
    const T norm = Math::sqrt(sum);
    const T error = Math::abs(norm - one);
    double bound = 0;
    if constexpr (fast) bound = 8 * u * (1 + axis_size * axis_size) + 2 * u * error;
    out.add(check_kind::axis_norm, 0, one, norm, error, bound);
    const T half = Math::radians(r.v[slot_axis_angle], degrees) / 2;
    const T c = Math::cos(half), sn = Math::sin(half);
    qa = {c, sn * value(slot_axis_x), sn * value(slot_axis_x + 1), sn * value(slot_axis_x + 2)};
    qa_bound = u * (16 + 4 * std::fabs(r.v[slot_axis_angle] * (degrees ? 0.0174533 : 1.0))) * (1 + axis_size);
  }

  // q against a reference quaternion up to sign: the sign that fits better.
  const auto compare_quaternions = [&](check_kind kind, const std::array<T, 4>& found, const std::array<T, 4>& expected,
                                       double bound) {
    T plus = zero, minus = zero;
    for (std::size_t i = 0; i < 4; ++i) {
      const T ep = Math::abs(found[i] - expected[i]);
      const T em = Math::abs(found[i] + expected[i]);
      if (plus < ep) plus = ep;
      if (minus < em) minus = em;
    }
    const bool flip = minus < plus;
    for (std::size_t i = 0; i < 4; ++i) {
      const T e = flip ? -expected[i] : expected[i];
      const T error = Math::abs(found[i] - e);
      double b = 0;
      if constexpr (fast) b = bound + 2 * u * error;
      out.add(kind, static_cast<int>(i), e, found[i], error, b);
    }
  };
  const auto compare_matrices = [&](check_kind kind, const std::array<T, 9>& found, const std::array<T, 9>& expected,
                                    double bound) {
    for (std::size_t i = 0; i < 9; ++i) {
      const T error = Math::abs(found[i] - expected[i]);
      double b = 0;
      if constexpr (fast) b = bound + 2 * u * error;
      out.add(kind, static_cast<int>(i), expected[i], found[i], error, b);
    }
  };

  if (s.has_angles && ref != nullptr) {
    if (s.matrix_size != 0) compare_matrices(check_kind::matrix_vs_angles, m, ref->m, ref->bound);
    if (s.has_quaternion) compare_quaternions(check_kind::quaternion_vs_angles, q, ref->q, ref->bound);
    if (s.has_axis_angle) compare_quaternions(check_kind::axis_angle_vs_angles, qa, ref->q, ref->bound + qa_bound);
  } else if (s.matrix_size != 0) {
    if (s.has_quaternion)
      compare_matrices(check_kind::quaternion_vs_matrix, generic_matrix_from_quaternion(q), m, 8 * u * (1 + 2 * q_size));
    if (s.has_axis_angle)
      compare_matrices(check_kind::axis_angle_vs_matrix, generic_matrix_from_quaternion(qa), m, 8 * qa_bound);
  } else if (s.has_quaternion && s.has_axis_angle) {
    compare_quaternions(check_kind::axis_angle_vs_quaternion, qa, q, qa_bound);
  }
}

}  // namespace rotproof::validate::detail
