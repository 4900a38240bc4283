/// @file
/// table(): the orientation table with every exact value as the string the CLI's table JSON
/// writes (SymPy and Maxima parse it), built by the core library.
#include "bindings.hpp"

#include "rotproof/table_builder.hpp"

#include <pybind11/stl.h>

#include <stdexcept>

namespace py = pybind11;

namespace rotproof::python {
namespace {

py::dict orientation_dict(const orientation& o, const orientation_table& table) {
  py::list matrix;
  for (std::size_t r = 0; r < 3; ++r)
    matrix.append(py::make_tuple(o.matrix[r][0].to_string(), o.matrix[r][1].to_string(), o.matrix[r][2].to_string()));
  py::dict d;
  d["index"] = o.index;
  d["angles"] = py::make_tuple(o.angles[0], o.angles[1], o.angles[2]);
  d["matrix"] = py::tuple(matrix);
  d["quaternion"] = py::make_tuple(o.q.w.to_string(), o.q.x.to_string(), o.q.y.to_string(), o.q.z.to_string());
  d["axis"] = py::make_tuple(axis_component(o.rotation, 0), axis_component(o.rotation, 1), axis_component(o.rotation, 2));
  // As in the JSON: an angle off the 15-degree lattice is None, known by its exact cosine.
  d["angle"] = o.rotation.angle_known ? py::object(py::int_(o.rotation.angle_degrees)) : py::none();
  d["angle_cos"] = o.rotation.cos_angle.to_string();
  d["singular"] = o.singular;
  py::list combinations;
  for (const auto& c : o.combinations) combinations.append(py::make_tuple(c[0], c[1], c[2]));
  d["combinations"] = combinations;
  if (table.step == 90) {
    d["class_name"] = o.class_name;
    d["axis_kind"] = o.axis_kind;
  }
  return d;
}

py::dict table_call(const std::string& spelling, bool passive, int step) {
  if (step < 15 || step > 360 || step % 15 != 0 || 360 % step != 0)
    throw std::invalid_argument("step: expected one of 15, 30, 45, 60, 90, 120, 180, 360, got " + std::to_string(step));
  // With the GIL held: GiNaC is not thread-safe, and the GIL keeps two Python threads from
  // building tables at once (the builder spreads its own work over the cores).
  const orientation_table table = build_orientation_table(find_convention(spelling, passive), step);
  py::list orientations;
  for (const orientation& o : table.orientations) orientations.append(orientation_dict(o, table));
  py::list classes;
  for (const group_class& c : table.classes) {
    py::dict d;
    d["name"] = c.name;
    d["axis_kind"] = c.axis_kind;
    d["members"] = c.members;
    classes.append(d);
  }
  py::dict d;
  d["convention"] = table.convention_id;
  d["name"] = table.convention_name;
  d["sequence"] = table.sequence;
  d["frame"] = table.frame;
  d["passive"] = table.passive;
  d["angle_names"] = table.angle_names;
  d["step"] = table.step;
  d["combinations"] = table.combinations;
  d["orientations"] = orientations;
  d["classes"] = classes;
  d["composition"] = table.composition;
  return d;
}

}  // namespace

void bind_table(py::module_& m) {
  m.def("table", &table_call, py::arg("convention"), py::arg("passive"), py::arg("step"),
        "build_orientation_table: see rotproof.table");
}

}  // namespace rotproof::python
