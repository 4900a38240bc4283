/// @file
/// The driver behind rotproof.testing: the vectors handed to the user's (vectorised) function and
/// its results checked against them. The C++ drivers of conformance.hpp call a function per row;
/// a Python function takes every row at once, so this driver hands out the arrays and takes the
/// function's arrays back, and reports with the same text (each row named by its vector).
#include "array_args.hpp"
#include "bindings.hpp"
#include "validation_result.hpp"
#include "vector_arrays.hpp"

#include "validate/conformance.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace py = pybind11;

namespace rotproof::python {
namespace {

constexpr double pi = 3.14159265358979323846;

class conformance_driver {
 public:
  conformance_driver(const std::string& spelling, bool passive, bool degrees, double tolerance, bool canonical, int step,
                     long random, unsigned long long seed, bool stress, unsigned threads)
      : threads_(threads) {
    if (!(tolerance > 0) || !std::isfinite(tolerance)) throw std::invalid_argument("tolerance: expected a positive finite number");
    options_.conv = find_convention(spelling, passive);
    options_.degrees = degrees;
    options_.tolerance = tolerance;
    options_.canonical = canonical;
    options_.words = python_option_words;
    vectors_ = validate::vector_set(vectors_request_of(options_.conv, step, random, seed, stress));
    // The angles the function gets are the angles checked: converted once, kept.
    for (const validate::test_vector& v : vectors_) {
      for (double a : v.angles) angles_.push_back(degrees ? a : a * (pi / 180));
      matrices_.insert(matrices_.end(), v.matrix.begin(), v.matrix.end());
      families_.push_back(v.family);
    }
  }

  long rows() const { return static_cast<long>(vectors_.size()); }
  py::dict vectors() const { return vectors_dict(vectors_); }
  // Fresh copies: whatever the function does to its input, the checks read the originals.
  py::array_t<double> angles() const { return copy_out(angles_, {rows(), 3L}); }
  py::array_t<double> matrices() const { return copy_out(matrices_, {rows(), 3L, 3L}); }

  /// The function's matrices (n x 3 x 3 or n x 4 x 4) against the angles it was given.
  std::unique_ptr<validation_result> check_matrices(const py::object& output, bool column_major) const {
    return check(py::none(), output, py::none(), "matrix", column_major, true);
  }
  /// The function's quaternions (n x 4) against the angles it was given.
  std::unique_ptr<validation_result> check_quaternions(const py::object& output, bool scalar_first) const {
    return check(py::none(), py::none(), output, "quaternion", false, scalar_first);
  }
  /// The function's angles (n x 3) against the matrices it was given.
  std::unique_ptr<validation_result> check_angles(const py::object& output) const {
    return check(output, py::none(), py::none(), "angles", false, true);
  }

 private:
  static py::array_t<double> copy_out(const std::vector<double>& values, const std::vector<long>& shape) {
    py::array_t<double> out(shape);
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
  }

  // One representation from the function, the other from the vectors.
  std::unique_ptr<validation_result> check(const py::object& angles, const py::object& matrix, const py::object& quaternion,
                                           const char* what, bool column_major, bool scalar_first) const {
    input_arrays in = read_arrays({angles, matrix, quaternion, py::none(), py::none(), scalar_first, column_major});
    if (in.view.rows != rows())
      throw std::invalid_argument(std::string("the function returned ") + std::to_string(in.view.rows) + " rows of " + what +
                                  " for " + std::to_string(rows()) + " rows of input");
    if (angles.is_none()) {
      in.view.angles = angles_.data();
    } else {
      in.view.matrices = matrices_.data();
      in.view.matrix_size = 3;
      in.view.layout = validate::matrix_layout::row_major;
    }
    in.view.families = families_.data();
    // Angles from the vectors are not the function's: no notes or canonical verdicts on them.
    validate::check_options options = options_;
    if (angles.is_none()) options.angle_notes = false;
    auto out = std::make_unique<validation_result>();
    out->report.vectors = vectors_;
    out->report.options = options;
    out->pointers = in.pointers;
    {
      py::gil_scoped_release unlocked;
      out->report.result = validate::validate_arrays(in.view, options, threads_);
    }
    return out;
  }

  validate::check_options options_;
  unsigned threads_;
  std::vector<validate::test_vector> vectors_;
  std::vector<double> angles_;    ///< n x 3, in the unit the function takes
  std::vector<double> matrices_;  ///< n x 9, row-major
  std::vector<std::string> families_;
};

}  // namespace

void bind_conformance(py::module_& m) {
  py::class_<conformance_driver>(m, "Conformance", "the driver behind rotproof.testing")
      .def(py::init<const std::string&, bool, bool, double, bool, int, long, unsigned long long, bool, unsigned>(),
           py::arg("convention"), py::arg("passive"), py::arg("degrees"), py::arg("tolerance"), py::arg("canonical"),
           py::arg("step"), py::arg("random"), py::arg("seed"), py::arg("stress"), py::arg("threads"))
      .def_property_readonly("rows", &conformance_driver::rows)
      .def("vectors", &conformance_driver::vectors)
      .def("angles", &conformance_driver::angles)
      .def("matrices", &conformance_driver::matrices)
      .def("check_matrices", &conformance_driver::check_matrices, py::arg("output"), py::arg("column_major"))
      .def("check_quaternions", &conformance_driver::check_quaternions, py::arg("output"), py::arg("scalar_first"))
      .def("check_angles", &conformance_driver::check_angles, py::arg("output"));
}

}  // namespace rotproof::python
