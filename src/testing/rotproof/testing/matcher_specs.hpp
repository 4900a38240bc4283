/// @file
/// What each matcher checks and how it describes itself, once for every test framework: the
/// GoogleMock and Catch2 headers wrap these specs in their own matcher types.
#pragma once

#include "rotproof/testing/conformance_checks.hpp"
#include "rotproof/testing/descriptions.hpp"
#include "rotproof/testing/rotation_checks.hpp"
#include "rotproof/testing/verdict.hpp"

#include <array>
#include <string>
#include <utility>

namespace rotproof::testing::detail {

/// A matcher before its framework: check(value) gives the verdict, description says what is expected.
template <class Check>
struct matcher_spec {
  Check check;
  std::string description;
};
template <class Check>
matcher_spec<Check> spec(Check check, std::string description) {
  return {std::move(check), std::move(description)};
}

inline auto is_rotation_spec(double tolerance) {
  return spec([tolerance](const auto& value) { return check_is_rotation(value, tolerance); },
              describe_is_rotation(tolerance));
}

template <class E>
auto same_rotation_spec(const E& expected, double tolerance) {
  return spec([expected, tolerance](const auto& value) { return check_same_rotation(value, expected, tolerance); },
              describe_same_rotation(expected, tolerance));
}

template <class Angles>
auto euler_angles_spec(const std::string& convention_name, const Angles& angles, angle_unit unit, double tolerance) {
  return spec(
      [convention_name, angles, unit, tolerance](const auto& value) {
        return check_euler_angles(value, convention_name, angles, unit, tolerance);
      },
      describe_euler_angles(convention_name, angles, unit, tolerance));
}

inline auto angles_to_matrix_spec(const conformance& c) {
  return spec([c](const auto& fn) { return check_conforms_as_angles_to_matrix(fn, c); },
              describe_conformance("angles -> matrix", c));
}

inline auto angles_to_quaternion_spec(const conformance& c) {
  return spec([c](const auto& fn) { return check_conforms_as_angles_to_quaternion(fn, c); },
              describe_conformance("angles -> quaternion", c));
}

inline auto matrix_to_angles_spec(const conformance& c) {
  return spec([c](const auto& fn) { return check_conforms_as_matrix_to_angles(fn, c); },
              describe_conformance("matrix -> angles", c));
}

}  // namespace rotproof::testing::detail
