/// @file
/// The compiled part of the Python package rotproof: rotproof._rotproof.
#include "bindings.hpp"

#include "rotproof/version.hpp"
#include "validate/arrays.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_rotproof, m) {
  m.doc() = "rotproof's checks on numpy arrays; use the package rotproof, not this module";
  m.attr("__version__") = rotproof::version_string;
  // A subclass of ValueError, so that `except ValueError` catches bad arrays; pybind11 turns
  // every other C++ exception into a Python one too (std::invalid_argument: ValueError, the
  // rest: RuntimeError), so none reaches the interpreter as a crash.
  py::register_exception<rotproof::validate::array_error>(m, "ArrayError", PyExc_ValueError);
  rotproof::python::bind_conventions(m);
  rotproof::python::bind_results(m);
  rotproof::python::bind_vectors(m);
  rotproof::python::bind_validate(m);
  rotproof::python::bind_table(m);
  rotproof::python::bind_conformance(m);
}
