/// @file
/// Catch2 (2.x) matchers for rotations: CHECK_THAT(m, IsRotation()), IsSameRotationAs(q),
/// MatchesEulerAngles("YZX", angles), and a function under test against rotproof's test vectors,
/// CHECK_THAT(fn, ConformsAsAnglesToMatrix("ZYX")). A mismatch shows validate's text.
#pragma once

#include "rotproof/testing/matcher_specs.hpp"

#include <array>
#include <string>
#include <utility>

namespace rotproof::testing::catch2 {

namespace detail {

/// What CHECK_THAT / REQUIRE_THAT need of a matcher: match(value) and toString(). Catch2 2.x's
/// MatcherBase<T> is typed on one argument type; this one takes every type its check takes (a
/// matrix of any library, any callable), and so does without composition (&&, ||, !).
/// toString() is asked for after match(): it gives the description and, after a match, validate's text.
template <class Check>
class verdict_matcher {
 public:
  verdict_matcher(Check check, std::string description) : check_(std::move(check)), description_(std::move(description)) {}

  template <class T>
  bool match(const T& value) const {
    const verdict v = check_(value);
    text_ = v.text;
    return v.ok;
  }
  std::string toString() const { return text_.empty() ? description_ : description_ + "\n" + text_; }

 private:
  Check check_;
  std::string description_;
  mutable std::string text_;  ///< of the last match: Catch2 copies the matcher after matching, then prints the copy
};

template <class Check>
verdict_matcher<Check> make_matcher(testing::detail::matcher_spec<Check> spec) {
  return verdict_matcher<Check>(std::move(spec.check), std::move(spec.description));
}

}  // namespace detail

/// A matrix orthogonal with determinant 1, or a unit quaternion, within T (validate's meaning).
inline auto IsRotation(double tolerance = 1e-9) { return detail::make_matcher(testing::detail::is_rotation_spec(tolerance)); }

/// The same rotation as `expected` (a matrix or a quaternion; q and -q alike), each within T of it.
template <class E>
auto IsSameRotationAs(const E& expected, double tolerance = 1e-9) {
  return detail::make_matcher(testing::detail::same_rotation_spec(expected, tolerance));
}

/// The rotation of these angles in the named convention ("YZX", "intrinsic-zyx", ...), within T.
template <class Angles>
auto MatchesEulerAngles(const std::string& convention_name, const Angles& angles, angle_unit unit = angle_unit::degrees,
                        double tolerance = 1e-9) {
  return detail::make_matcher(testing::detail::euler_angles_spec(convention_name, angles, unit, tolerance));
}

/// The same with the angles written in place: MatchesEulerAngles("YZX", {90, 0, 45}).
inline auto MatchesEulerAngles(const std::string& convention_name, const std::array<double, 3>& angles,
                               angle_unit unit = angle_unit::degrees, double tolerance = 1e-9) {
  return MatchesEulerAngles<std::array<double, 3>>(convention_name, angles, unit, tolerance);
}

/// An angles -> matrix function: its matrices on every test vector are the convention's.
inline auto ConformsAsAnglesToMatrix(const conformance& c) { return detail::make_matcher(testing::detail::angles_to_matrix_spec(c)); }

/// An angles -> quaternion function: its quaternions on every test vector are the convention's.
inline auto ConformsAsAnglesToQuaternion(const conformance& c) {
  return detail::make_matcher(testing::detail::angles_to_quaternion_spec(c));
}

/// A matrix -> angles function: the angles it decodes give back every test vector's matrix.
inline auto ConformsAsMatrixToAngles(const conformance& c) { return detail::make_matcher(testing::detail::matrix_to_angles_spec(c)); }

}  // namespace rotproof::testing::catch2
