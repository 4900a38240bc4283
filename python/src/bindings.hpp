/// @file
/// The parts of the module rotproof._rotproof, one per job; module.cpp calls each in turn.
#pragma once

#include <pybind11/pybind11.h>

namespace rotproof::python {

void bind_conventions(pybind11::module_& m);   ///< conventions(), the lookup of a spelling
void bind_vectors(pybind11::module_& m);       ///< vectors(): rotproof's test vectors as arrays
void bind_validate(pybind11::module_& m);      ///< validate() and detect() on arrays
void bind_table(pybind11::module_& m);         ///< table(): the orientation table with exact strings
void bind_conformance(pybind11::module_& m);   ///< the driver behind rotproof.testing
void bind_results(pybind11::module_& m);       ///< the result object validate and the driver return

}  // namespace rotproof::python
