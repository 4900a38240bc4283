/// @file
/// The conformance drivers as one check of a function under test, independent of any test
/// framework: which convention and vectors (the `conformance` settings), and the adaptation of a
/// user's function (its own matrix, quaternion and vector types) to the drivers' arrays.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/testing/adapters.hpp"
#include "rotproof/testing/verdict.hpp"
#include "validate/conformance.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

namespace rotproof::testing {

/// What a function under test is checked against: the convention it claims (any spelling
/// `rotproof conventions` lists), its angle unit, the tolerance, and the vectors. Chained:
/// conformance("intrinsic-zyx").radians().tolerance(1e-12).random(200).
/// How the causes of a conformance check name its settings.
inline constexpr validate::option_words conformance_option_words{
    "a tolerance of ", "if the function's angles are radians, add .radians() to conformance(...)",
    "if the function's angles are degrees, leave out .radians()"};

class conformance {
 public:
  /// Throws std::invalid_argument for a spelling that names no convention, at once.
  conformance(const std::string& convention_name) {
    options_.check.conv = find_convention(convention_name);
    options_.check.words = conformance_option_words;
  }
  conformance(const char* convention_name) : conformance(std::string(convention_name)) {}

  conformance& radians() {
    options_.check.degrees = false;
    return *this;
  }
  conformance& degrees() {
    options_.check.degrees = true;
    return *this;
  }
  /// Frame rotations: the convention's matrices transposed.
  conformance& passive() {
    options_.check.conv = find_convention(options_.check.conv.id, true);
    return *this;
  }
  /// validate's meaning: every entry within T of a true rotation (default 1e-9; float32 needs 1e-6).
  conformance& tolerance(double t) {
    options_.check.tolerance = t;
    return *this;
  }
  /// Decoded angles outside the canonical ranges, or another free angle at a pole, fail too.
  conformance& canonical(bool on = true) {
    options_.check.canonical = on;
    return *this;
  }
  /// The grid of multiples of S degrees (15 30 45 60 90 120 180 360; default 15).
  conformance& step(int s) {
    options_.step = s;
    return *this;
  }
  /// N random triples in the canonical ranges (default 1000), from the seed.
  conformance& random(long n) {
    options_.random = n;
    return *this;
  }
  conformance& seed(std::uint64_t k) {
    options_.seed = k;
    return *this;
  }
  /// The stress families: poles, near poles, half turns, signed permutations (default on).
  conformance& stress(bool on = true) {
    options_.stress = on;
    return *this;
  }
  conformance& threads(unsigned n) {
    options_.threads = n;
    return *this;
  }
  /// std::array<double, 9> matrices the function takes or returns are column-major (other types
  /// say their own layout).
  conformance& column_major() {
    layout_ = validate::matrix_layout::column_major;
    return *this;
  }
  /// Failing rows shown in full in the text (default 5; the causes and summary count them all).
  conformance& show(long rows) {
    show_ = rows;
    return *this;
  }

  const validate::conformance_options& options() const { return options_; }
  validate::matrix_layout layout() const { return layout_; }
  long shown_rows() const { return show_; }
  /// "intrinsic-ZYX, radians, tolerance 1e-09": what a matcher's description names.
  std::string describe() const {
    const validate::check_options& c = options_.check;
    return c.conv.full_id() + (c.degrees ? ", degrees" : ", radians") + ", tolerance " + detail::tolerance_string(c.tolerance);
  }

 private:
  validate::conformance_options options_;
  validate::matrix_layout layout_ = validate::matrix_layout::row_major;
  long show_ = 5;
};

namespace detail {

/// The parameter type of a one-argument callable (a lambda, a function, std::function): how a
/// matrix -> angles function says which matrix type it wants rotproof's matrices in.
template <class F>
struct parameter_of : parameter_of<decltype(&F::operator())> {};
template <class R, class A>
struct parameter_of<R (*)(A)> {
  using type = std::decay_t<A>;
};
template <class R, class A>
struct parameter_of<R(A)> : parameter_of<R (*)(A)> {};
template <class R, class C, class A>
struct parameter_of<R (C::*)(A) const> : parameter_of<R (*)(A)> {};
template <class R, class C, class A>
struct parameter_of<R (C::*)(A)> : parameter_of<R (*)(A)> {};
template <class R, class C, class A>
struct parameter_of<R (C::*)(A) const noexcept> : parameter_of<R (*)(A)> {};
template <class R, class A>
struct parameter_of<R (*)(A) noexcept> : parameter_of<R (*)(A)> {};

/// fn called with the angles as three doubles or as one std::array<double, 3>, whichever it takes.
template <class F>
decltype(auto) call_with_angles(const F& fn, const std::array<double, 3>& t) {
  if constexpr (std::is_invocable_v<const F&, double, double, double>) {
    return fn(t[0], t[1], t[2]);
  } else {
    static_assert(std::is_invocable_v<const F&, const std::array<double, 3>&>,
                  "rotproof::testing: an angles -> rotation function takes (double, double, double) or std::array<double, 3>");
    return fn(t);
  }
}

/// The first input for which the function returned a NaN or an infinity, as the text names it.
class first_non_finite {
 public:
  template <class Input, class Output>
  void check(const Input& input, int input_count, const Output& output) {
    if (!where_.empty()) return;
    for (const double x : output)
      if (!std::isfinite(x)) {
        where_ = numbers_string(input, input_count);
        return;
      }
  }
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

/// A driver's report as a verdict. A NaN or infinity from the function is a failing verdict
/// naming the row and entry (validate's array_error) and the function's input, not an exception.
template <class Drive>
verdict run_driver(const Drive& drive, const first_non_finite& bad, const char* input_name, const conformance& c) {
  try {
    const validate::conformance_report report = drive();
    return verdict{report.ok(), report.text(c.shown_rows())};
  } catch (const validate::array_error& e) {
    std::string text = std::string("not checked: ") + e.what();
    if (!bad.where().empty()) text += "; the function returned it for the " + std::string(input_name) + " " + bad.where();
    return verdict{false, text};
  }
}

}  // namespace detail

/// fn(angles) -> a matrix (std::array<double, 9>, Eigen, glm; a 4x4's rotation block is taken)
/// on every vector: orthogonal, determinant 1, the convention's matrix of the angles.
template <class F>
verdict check_conforms_as_angles_to_matrix(const F& fn, const conformance& c) {
  detail::first_non_finite bad;
  const validate::angles_to_matrix_fn adapted = [&fn, &bad](const std::array<double, 3>& t) {
    const std::array<double, 9> m = rotation_block(detail::call_with_angles(fn, t));
    bad.check(t, 3, m);
    return m;
  };
  // A raw std::array keeps the layout the settings say; every other type was read row-major.
  using result = std::decay_t<decltype(detail::call_with_angles(fn, std::array<double, 3>{}))>;
  const validate::matrix_layout layout =
      std::is_same_v<result, std::array<double, 9>> ? c.layout() : validate::matrix_layout::row_major;
  return detail::run_driver([&] { return validate::check_angles_to_matrix(adapted, c.options(), layout); }, bad, "angles", c);
}

/// fn(angles) -> a quaternion (std::array<double, 4> w first, Eigen, glm) on every vector: unit,
/// the convention's quaternion of the angles (q and -q alike).
template <class F>
verdict check_conforms_as_angles_to_quaternion(const F& fn, const conformance& c) {
  detail::first_non_finite bad;
  const validate::angles_to_quaternion_fn adapted = [&fn, &bad](const std::array<double, 3>& t) {
    const std::array<double, 4> q = read_quaternion(detail::call_with_angles(fn, t));
    bad.check(t, 3, q);
    return q;
  };
  return detail::run_driver([&] { return validate::check_angles_to_quaternion(adapted, c.options()); }, bad, "angles", c);
}

/// fn(matrix) -> three angles (std::array<double, 3>, an Eigen or glm vector) on every vector's
/// matrix, given in the type fn takes (std::array<double, 9>, Eigen, glm; a 4x4 with the identity
/// around the rotation): the convention's matrix of the angles is the one given. Any angles that
/// give it pass; canonical() makes angles outside the canonical ranges fail too.
template <class F>
verdict check_conforms_as_matrix_to_angles(const F& fn, const conformance& c) {
  using matrix = typename detail::parameter_of<F>::type;
  detail::first_non_finite bad;
  const validate::matrix_to_angles_fn adapted = [&fn, &bad](const std::array<double, 9>& m) {
    const std::array<double, 3> t = read_angles(fn(make_matrix<matrix>(m)));
    bad.check(m, 9, t);
    return t;
  };
  const validate::matrix_layout layout =
      std::is_same_v<matrix, std::array<double, 9>> ? c.layout() : validate::matrix_layout::row_major;
  return detail::run_driver([&] { return validate::check_matrix_to_angles(adapted, c.options(), layout); }, bad,
                            layout == validate::matrix_layout::row_major ? "matrix (row-major)" : "matrix (column-major)", c);
}

}  // namespace rotproof::testing
