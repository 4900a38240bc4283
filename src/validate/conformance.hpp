/// @file
/// Conformance drivers: another implementation's angles -> matrix, angles -> quaternion or
/// matrix -> angles function driven with rotproof's test vectors (grid, random, stress) and its
/// results validated. The one call a user's test makes.
#pragma once

#include "validate/arrays.hpp"
#include "validate/vectors.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rotproof::validate {

struct conformance_options {
  conformance_options() { check.words = api_option_words; }
  check_options check;   ///< the convention the function claims, degrees or radians (what it takes and returns), tolerance; words: the C++ API's by default
  int step = 15;         ///< the grid of multiples of step degrees (a supported step: 15 30 45 60 90 120 180 360)
  long random = 1000;    ///< random triples in the canonical ranges
  std::uint64_t seed = 1;
  bool stress = true;    ///< the stress families (poles, near poles, half turns, ...)
  unsigned threads = 0;  ///< for the checks; 0: thread_budget(). The function is called on the calling thread.
};

/// What a driver gives: the vectors it used and the verdicts on the function's results.
struct conformance_report {
  std::vector<test_vector> vectors;  ///< row i of the result is vectors[i]
  array_validation result;
  check_options options;
  bool ok() const { return result.ok(); }
  /// validate's text, each row named with its vector: "row 17 (pole: 90, 90, 0)".
  std::string text(long show_rows = 5) const;
};

using angles_to_matrix_fn = std::function<std::array<double, 9>(const std::array<double, 3>&)>;
using angles_to_quaternion_fn = std::function<std::array<double, 4>(const std::array<double, 3>&)>;
using matrix_to_angles_fn = std::function<std::array<double, 3>(const std::array<double, 9>&)>;

/// fn(angles) for every vector (angles in degrees or radians as options say), its matrix (in
/// `layout`) checked: orthogonal, determinant 1, equal to the convention's matrix of the angles.
conformance_report check_angles_to_matrix(const angles_to_matrix_fn& fn, const conformance_options& options,
                                          matrix_layout layout = matrix_layout::row_major);
/// fn(angles) for every vector, its quaternion (in `order`; q and -q alike) checked: unit, equal
/// to the convention's quaternion of the angles.
conformance_report check_angles_to_quaternion(const angles_to_quaternion_fn& fn, const conformance_options& options,
                                              quaternion_layout order = quaternion_layout::scalar_first);
/// fn(matrix) for every vector's matrix (given in `layout`), the angles it decodes checked: the
/// convention's matrix of them equals the given one (any angles that give it pass; with
/// options.check.canonical, angles outside the canonical ranges fail too).
conformance_report check_matrix_to_angles(const matrix_to_angles_fn& fn, const conformance_options& options,
                                          matrix_layout layout = matrix_layout::row_major);

}  // namespace rotproof::validate
