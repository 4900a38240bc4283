/// @file
/// Python arguments (numpy arrays, nested lists, None) into the rotation_arrays validate reads:
/// shapes checked with messages that name the argument, no copy of C-contiguous float64 arrays.
#pragma once

#include "validate/arrays.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rotproof::python {

/// forcecast converts lists and other dtypes; c_style copies only what is not already a
/// C-contiguous float64 array (a transposed view, float32, a list), so numpy's own arrays are
/// read in place.
using double_array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// The arrays of one call and the view validate reads: the arrays own (or borrow) the memory the
/// view points into, so they must outlive every use of `view`. Built with the GIL held.
struct input_arrays {
  std::optional<double_array> angles, matrices, quaternions, axis_angles;
  std::vector<std::string> families;
  validate::rotation_arrays view;
  /// The address each array's data was read from, by argument name: the tests compare them with
  /// numpy's own to show that nothing was copied.
  std::map<std::string, std::uintptr_t> pointers;
};

/// How the texts of causes name the options: as the Python keyword arguments.
inline constexpr validate::option_words python_option_words{
    "tolerance=", "if the angles are radians, pass degrees=False", "if the angles are degrees, pass degrees=True"};

struct array_arguments {
  pybind11::object angles, matrix, quaternion, axis_angle, family;
  bool scalar_first = true;
  bool column_major = false;
};

/// Checks the shapes (angles n x 3 or 3; matrix n x 3 x 3, n x 4 x 4, 3 x 3 or 4 x 4; quaternion
/// and axis_angle n x 4 or 4; family a sequence of n strings) and that every array given has the
/// same n. Throws std::invalid_argument (ValueError) naming the argument.
input_arrays read_arrays(const array_arguments& args);

/// One argument as a float64 C-contiguous array, or std::invalid_argument naming it.
double_array as_double_array(const pybind11::handle& value, const char* name);

/// "(5, 4)": a shape as numpy prints it.
std::string shape_text(const pybind11::array& a);

}  // namespace rotproof::python
