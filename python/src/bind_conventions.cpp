/// @file
/// conventions() and the lookup of a spelling, as `rotproof conventions` lists them.
#include "bindings.hpp"

#include "rotproof/convention.hpp"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace rotproof::python {
namespace {

py::dict convention_dict(const convention& c) {
  py::dict d;
  d["id"] = c.id;
  d["name"] = c.name;
  d["sequence"] = c.sequence_string();
  d["frame"] = c.frame_string();
  d["passive"] = c.passive;
  d["angles"] = c.angle_names;
  d["matrix"] = c.product_string();
  d["aliases"] = c.aliases;
  d["proper_euler"] = c.is_proper_euler();
  return d;
}

}  // namespace

void bind_conventions(py::module_& m) {
  m.def(
      "conventions",
      [] {
        py::list out;
        for (const convention& c : all_conventions()) out.append(convention_dict(c));
        return out;
      },
      "the 24 conventions in the order `rotproof conventions` lists them");
  // The C++ lookup itself, so that every spelling the CLI takes works here too (and nothing else).
  m.def(
      "find_convention", [](const std::string& spelling, bool passive) { return convention_dict(find_convention(spelling, passive)); },
      py::arg("spelling"), py::arg("passive") = false);
}

}  // namespace rotproof::python
