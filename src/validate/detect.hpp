/// @file
/// Which of the 24 conventions, active or passive, in degrees or radians, fit every row of
/// three angles and a matrix (or a quaternion).
#pragma once

#include "rotproof/convention.hpp"

#include <string>
#include <vector>

namespace rotproof::validate {

struct detect_fit {
  convention conv;  ///< with passive set
  bool degrees = true;
};

struct detect_result {
  std::vector<detect_fit> fits;        ///< in the order of all_conventions(), active first, degrees first
  long rows = 0;
  std::array<std::string, 3> angle_names;  ///< the three angle columns as named in the file
};

/// Reads path ("-": standard input): the angles are the three columns that are neither matrix
/// nor quaternion columns, in file order. A candidate fits a row when every matrix entry (and
/// quaternion component, up to sign) is within tolerance of its own. Throws input_error for
/// bad input, including a file without a matrix or quaternion or without three angle columns.
detect_result detect_conventions(const std::string& path, double tolerance, unsigned threads);

}  // namespace rotproof::validate
