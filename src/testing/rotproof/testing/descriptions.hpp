/// @file
/// What each matcher says it expects, the same words in every test framework's output.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/testing/adapters.hpp"
#include "rotproof/testing/conformance_checks.hpp"
#include "rotproof/testing/verdict.hpp"

#include <string>

namespace rotproof::testing::detail {

inline std::string describe_is_rotation(double tolerance) {
  return "is a rotation (orthogonal with determinant 1, or a unit quaternion) within " + tolerance_string(tolerance);
}

template <class E>
std::string describe_same_rotation(const E& expected, double tolerance) {
  std::string value;
  if constexpr (is_matrix_v<E>) {
    const matrix_entries m = read_matrix(expected);
    value = "the matrix " + numbers_string(m.rows, m.size * m.size) + " (row-major)";
  } else {
    value = "the quaternion " + numbers_string(read_quaternion(expected), 4) + " (w, x, y, z; q and -q alike)";
  }
  return "is the same rotation as " + value + " within " + tolerance_string(tolerance);
}

template <class Angles>
std::string describe_euler_angles(const std::string& convention_name, const Angles& angles, angle_unit unit,
                                  double tolerance) {
  return "is the rotation of the " + find_convention(convention_name).id + " angles " + numbers_string(read_angles(angles), 3) +
         (unit == angle_unit::degrees ? " degrees" : " radians") + " within " + tolerance_string(tolerance);
}

inline std::string describe_conformance(const char* what, const conformance& c) {
  return std::string("conforms as ") + what + " to " + c.describe() + " on rotproof's test vectors";
}

}  // namespace rotproof::testing::detail
