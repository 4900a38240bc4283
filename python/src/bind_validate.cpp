/// @file
/// validate() and detect() on arrays: arguments read with the GIL held, the checks run without it
/// (they spread over the cores on threads of their own and never call back into Python).
#include "array_args.hpp"
#include "bindings.hpp"
#include "validation_result.hpp"

#include "validate/arrays.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

namespace py = pybind11;

namespace rotproof::python {
namespace {

double checked_tolerance(double tolerance) {
  // Written as !(t > 0) so that NaN fails too.
  if (!(tolerance > 0) || !std::isfinite(tolerance)) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%g", tolerance);
    throw std::invalid_argument(std::string("tolerance: expected a positive finite number, got ") + shown);
  }
  return tolerance;
}

std::unique_ptr<validation_result> validate_call(const py::object& angles, const py::object& matrix,
                                                 const py::object& quaternion, const py::object& axis_angle,
                                                 const py::object& family, const std::string& convention, bool passive,
                                                 bool degrees, double tolerance, bool canonical, bool scalar_first,
                                                 bool column_major, unsigned threads, long keep) {
  validate::check_options options;
  options.conv = find_convention(convention, passive);
  options.degrees = degrees;
  options.tolerance = checked_tolerance(tolerance);
  options.words = python_option_words;
  options.canonical = canonical;
  const input_arrays in = read_arrays({angles, matrix, quaternion, axis_angle, family, scalar_first, column_major});
  auto out = std::make_unique<validation_result>();
  out->report.options = options;
  out->pointers = in.pointers;
  const long kept = keep < 0 ? std::numeric_limits<long>::max() : keep;
  {
    py::gil_scoped_release unlocked;
    out->report.result = validate::validate_arrays(in.view, options, threads, kept);
  }
  return out;
}

py::dict detect_call(const py::object& angles, const py::object& matrix, const py::object& quaternion, double tolerance,
                     bool scalar_first, unsigned threads) {
  if (angles.is_none()) throw std::invalid_argument("detect: angles are required (an n x 3 array)");
  if (matrix.is_none() && quaternion.is_none())
    throw std::invalid_argument("detect: give a matrix or a quaternion beside the angles");
  const input_arrays in = read_arrays({angles, matrix, quaternion, py::none(), py::none(), scalar_first, false});
  const double tol = checked_tolerance(tolerance);
  validate::detect_result result;
  {
    py::gil_scoped_release unlocked;
    result = validate::detect_arrays(in.view, tol, threads);
  }
  py::list fits;
  for (const validate::detect_fit& f : result.fits) {
    py::dict d;
    d["id"] = f.conv.id;
    d["name"] = f.conv.name;
    d["passive"] = f.conv.passive;
    d["degrees"] = f.degrees;
    d["sequence"] = f.conv.sequence_string();
    d["frame"] = f.conv.frame_string();
    d["matrix"] = f.conv.product_string();
    d["aliases"] = f.conv.aliases;
    fits.append(d);
  }
  py::dict out;
  out["rows"] = result.rows;
  out["fits"] = fits;
  return out;
}

}  // namespace

void bind_validate(py::module_& m) {
  m.def("validate", &validate_call, py::arg("angles"), py::arg("matrix"), py::arg("quaternion"), py::arg("axis_angle"),
        py::arg("family"), py::arg("convention"), py::arg("passive"), py::arg("degrees"), py::arg("tolerance"),
        py::arg("canonical"), py::arg("scalar_first"), py::arg("column_major"), py::arg("threads"), py::arg("keep"),
        "validate_arrays: see rotproof.validate");
  m.def("detect", &detect_call, py::arg("angles"), py::arg("matrix"), py::arg("quaternion"), py::arg("tolerance"),
        py::arg("scalar_first"), py::arg("threads"), "detect_arrays: see rotproof.detect");
}

}  // namespace rotproof::python
