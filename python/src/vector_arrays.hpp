/// @file
/// rotproof's test vectors as numpy arrays and lists of exact strings (vectors() and the driver).
#pragma once

#include "validate/vectors.hpp"

#include <pybind11/pybind11.h>

#include <vector>

namespace rotproof::python {

/// {"angles": n x 3 (degrees), "matrix": n x 3 x 3, "quaternion": n x 4 (w x y z), "axis_angle":
/// n x 4 (axis, degrees), "family": [str], "exact": n bools, "matrix_exact": [3 x 3 lists of str
/// or None], "quaternion_exact": [4 str or None]}. Copies: the arrays own their memory.
pybind11::dict vectors_dict(const std::vector<validate::test_vector>& vectors);

/// The request behind vectors() and the driver, its step checked (a supported grid step).
validate::vectors_request vectors_request_of(const convention& conv, int step, long random, unsigned long long seed,
                                             bool stress);

}  // namespace rotproof::python
