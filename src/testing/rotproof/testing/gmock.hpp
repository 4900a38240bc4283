/// @file
/// GoogleMock matchers for rotations: EXPECT_THAT(m, IsRotation()), IsSameRotationAs(q),
/// MatchesEulerAngles("YZX", angles), and a function under test against rotproof's test vectors,
/// EXPECT_THAT(fn, ConformsAsAnglesToMatrix("ZYX")). A mismatch explains itself with validate's text.
#pragma once

#include "rotproof/testing/matcher_specs.hpp"

#include <gmock/gmock.h>

#include <array>
#include <ostream>
#include <string>
#include <utility>

namespace rotproof::testing::gmock {

namespace detail {

/// One polymorphic matcher for every check: `check(value)` gives the verdict, whose text is the
/// explanation gmock prints after the value (on its own lines: validate's rows are long).
template <class Check>
class verdict_matcher {
 public:
  verdict_matcher(Check check, std::string description) : check_(std::move(check)), description_(std::move(description)) {}

  template <class T>
  bool MatchAndExplain(const T& value, ::testing::MatchResultListener* listener) const {
    const verdict v = check_(value);
    if (listener->IsInterested()) *listener << "\n" << v.text;
    return v.ok;
  }
  void DescribeTo(std::ostream* os) const { *os << description_; }
  void DescribeNegationTo(std::ostream* os) const { *os << "is not: " << description_; }

 private:
  Check check_;
  std::string description_;
};

template <class Check>
::testing::PolymorphicMatcher<verdict_matcher<Check>> make_matcher(testing::detail::matcher_spec<Check> spec) {
  return ::testing::MakePolymorphicMatcher(verdict_matcher<Check>(std::move(spec.check), std::move(spec.description)));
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

}  // namespace rotproof::testing::gmock
