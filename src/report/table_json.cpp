/// @file
/// JSON emitter for the orientation table.
#include "report/table_json.hpp"

#include "report/json_text.hpp"
#include "rotproof/parallel.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace rotproof {
namespace {

using json = nlohmann::ordered_json;

// Strings, not numbers: a JSON number cannot hold sqrt(2)/2 exactly, and consumers (SymPy,
// Maxima) parse the canonical form directly.
void exact_value(json_text& out, const exact& value, std::string& scratch) {
  scratch.clear();
  value.append_to(scratch);
  out.value(scratch);
}

// One element of "orientations", two levels deep, in the layout document.dump(2) would give it.
void write_orientation(std::string& text, const orientation& o, const std::array<std::string, 3>& names, int step) {
  std::string scratch;
  json_text out(text, 2);
  out.begin_object();
  out.key("index");
  out.value(static_cast<long>(o.index));
  out.key("angles");
  out.begin_object();
  for (std::size_t i = 0; i < 3; ++i) {
    out.key(names[i]);
    out.value(static_cast<long>(o.angles[i]));
  }
  out.end_object();
  out.key("matrix");
  out.begin_array();
  for (const auto& row : o.matrix) {
    out.begin_array();
    for (const exact& v : row) exact_value(out, v, scratch);
    out.end_array();
  }
  out.end_array();
  out.key("quaternion");
  out.begin_object();
  const std::array<std::pair<const char*, const exact*>, 4> parts{{{"w", &o.q.w}, {"x", &o.q.x}, {"y", &o.q.y}, {"z", &o.q.z}}};
  for (const auto& [name, value] : parts) {
    out.key(name);
    exact_value(out, *value, scratch);
  }
  out.end_object();
  out.key("axis");
  out.begin_array();
  for (int i = 0; i < 3; ++i) {
    scratch.clear();
    append_axis_component(scratch, o.rotation, i);
    out.value(scratch);
  }
  out.end_array();
  // An angle off the 15-degree lattice has no exact number of degrees: null, and its exact
  // cosine beside it (on finer grids only, so the quarter-turn table keeps its documented keys).
  out.key("angle");
  if (o.rotation.angle_known) {
    out.value(static_cast<long>(o.rotation.angle_degrees));
  } else {
    out.null();
  }
  if (step != 90) {
    out.key("angle_cos");
    exact_value(out, o.rotation.cos_angle, scratch);
  }
  out.key("singular");
  out.value(o.singular);
  out.key("combinations");
  out.begin_array();
  for (const auto& triple : o.combinations) {
    out.begin_array();
    for (const int angle : triple) out.value(static_cast<long>(angle));
    out.end_array();
  }
  out.end_array();
  out.end_object();
}

}  // namespace

std::string table_to_json(const orientation_table& table) {
  json convention = json::object();
  convention["name"] = table.convention_name;
  convention["sequence"] = table.sequence;
  convention["frame"] = table.frame;
  convention["angles"] = json::array({table.angle_names[0], table.angle_names[1], table.angle_names[2]});

  // Thousands of orientations on the finer grids: each is written on its own, spread over the
  // cores, then spliced in where a marker stands.
  std::vector<std::string> printed(table.orientations.size());
  parallel_for(printed.size(), 64, [&](std::size_t i) {
    std::string& out = printed[i];
    out.reserve(1024);
    out = "    ";
    write_orientation(out, table.orientations[i], table.angle_names, table.step);
  });
  // A string no table can contain (NUL is escaped in JSON output, so "\u0000" never comes from
  // data printed raw): dump() writes it as "\"\\u0000rotproof-orientations\"".
  const std::string marker = std::string(1, '\0') + "rotproof-orientations";

  json document = json::object();
  document["convention"] = std::move(convention);
  document["step"] = table.step;
  document["combinations"] = table.combinations;
  document["distinct"] = table.orientations.size();
  document["orientations"] = marker;
  // The group structure exists only on the quarter-turn grid (finer grids are not closed).
  if (!table.classes.empty()) {
    json classes = json::array();
    for (const group_class& c : table.classes)
      classes.push_back(json{{"name", c.name}, {"axis_kind", c.axis_kind}, {"size", c.members.size()}, {"members", c.members}});
    document["classes"] = std::move(classes);
  }
  if (!table.composition.empty()) document["composition"] = table.composition;
  const std::string text = document.dump(2);
  const std::string quoted_marker = "\"\\u0000rotproof-orientations\"";
  const std::size_t at = text.find(quoted_marker);
  if (at == std::string::npos || text.find(quoted_marker, at + 1) != std::string::npos)
    throw std::logic_error("table_to_json(): the orientations marker is not where it belongs");
  // One string of the final size, written once (the table runs to megabytes at step 15).
  std::size_t size = text.size() + 16;
  for (const std::string& p : printed) size += p.size() + 2;
  std::string out;
  out.reserve(size);
  out.append(text, 0, at);
  if (printed.empty()) {
    out += "[]";
  } else {
    out += "[\n";
    for (std::size_t i = 0; i < printed.size(); ++i) {
      if (i > 0) out += ",\n";
      out += printed[i];
    }
    out += "\n  ]";
  }
  out.append(text, at + quoted_marker.size(), std::string::npos);
  out += '\n';
  return out;
}

}  // namespace rotproof
