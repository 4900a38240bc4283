/// @file
/// JSON emitter for the orientation table.
#include "report/table_json.hpp"

#include "report/indented_text.hpp"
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
json exact_row(const std::array<exact, 3>& values) {
  json row = json::array();
  for (const exact& v : values) row.push_back(v.to_string());
  return row;
}

json orientation_json(const orientation& o, const std::array<std::string, 3>& names, int step) {
  json angles = json::object();
  for (std::size_t i = 0; i < 3; ++i) angles[names[i]] = o.angles[i];

  json matrix = json::array();
  for (const auto& row : o.matrix) matrix.push_back(exact_row(row));

  json combinations = json::array();
  for (const auto& triple : o.combinations) combinations.push_back(json::array({triple[0], triple[1], triple[2]}));

  json result = json::object();
  result["index"] = o.index;
  result["angles"] = std::move(angles);
  result["matrix"] = std::move(matrix);
  result["quaternion"] = json{{"w", o.q.w.to_string()},
                              {"x", o.q.x.to_string()},
                              {"y", o.q.y.to_string()},
                              {"z", o.q.z.to_string()}};
  json axis = json::array();
  for (int i = 0; i < 3; ++i) axis.push_back(axis_component(o.rotation, i));
  result["axis"] = std::move(axis);
  // An angle off the 15-degree lattice has no exact number of degrees: null, and its exact
  // cosine beside it (on finer grids only, so the quarter-turn table keeps its documented keys).
  result["angle"] = o.rotation.angle_known ? json(o.rotation.angle_degrees) : json(nullptr);
  if (step != 90) result["angle_cos"] = o.rotation.cos_angle.to_string();
  result["singular"] = o.singular;
  result["combinations"] = std::move(combinations);
  return result;
}

}  // namespace

std::string table_to_json(const orientation_table& table) {
  json convention = json::object();
  convention["name"] = table.convention_name;
  convention["sequence"] = table.sequence;
  convention["frame"] = table.frame;
  convention["angles"] = json::array({table.angle_names[0], table.angle_names[1], table.angle_names[2]});

  // Thousands of orientations on the finer grids: each is built and pretty-printed on its own,
  // spread over the cores, then spliced in where a marker stands. nlohmann prints an element
  // of "orientations" (depth 2) exactly as its own dump(2) with four more spaces on every line.
  std::vector<std::string> printed(table.orientations.size());
  parallel_for(printed.size(), 64, [&](std::size_t i) {
    const std::string text = orientation_json(table.orientations[i], table.angle_names, table.step).dump(2);
    std::string& out = printed[i];
    out.reserve(text.size() + text.size() / 8);
    out = "    ";
    append_indented(out, text, "    ");
  });
  std::string orientations = printed.empty() ? "[]" : "[\n";
  for (std::size_t i = 0; i < printed.size(); ++i) orientations += (i > 0 ? ",\n" : "") + printed[i];
  if (!printed.empty()) orientations += "\n  ]";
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
  std::string text = document.dump(2);
  const std::string quoted_marker = "\"\\u0000rotproof-orientations\"";
  const std::size_t at = text.find(quoted_marker);
  if (at == std::string::npos || text.find(quoted_marker, at + 1) != std::string::npos)
    throw std::logic_error("table_to_json(): the orientations marker is not where it belongs");
  text.replace(at, quoted_marker.size(), orientations);
  return text + "\n";
}

}  // namespace rotproof
