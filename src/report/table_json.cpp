/// @file
/// JSON emitter for the orientation table.
#include "report/table_json.hpp"

#include "report/text_pieces.hpp"
#include "rotproof/exact_size_text.hpp"
#include "rotproof/parallel.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotproof {
namespace {

using json = nlohmann::ordered_json;

// Appends a number of at most a few digits.
void append_number(std::string& out, long number) {
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, number).ptr;
  out.append(digits, end);
}

// Strings, not numbers: a JSON number cannot hold sqrt(2)/2 exactly, and consumers (SymPy,
// Maxima) parse the canonical form directly. Exact values print as digits, letters, spaces,
// parentheses and + - * /, none of which JSON escapes, so they are quoted as they are.
void append_quoted(std::string& out, const exact& value) {
  out += '"';
  value.append_to(out);
  out += '"';
}

// One element of "orientations", written straight in the layout of nlohmann's dump(2) of the
// whole document (the object two levels deep, its members six spaces in): the layout is fixed,
// only the values change, and a generic writer spent ten times as long deciding separators and
// indents as copying values (the step-15 table has 6,384 of these). The test of table_to_json
// compares every byte with nlohmann's dump of the parsed document. `keys` holds the quoted
// angle names, each followed by ": ".
void write_orientation(std::string& out, const orientation& o, const std::array<std::string, 3>& keys, int step) {
  out += "    {\n      \"index\": ";
  append_number(out, o.index);
  out += ",\n      \"angles\": {";
  for (std::size_t i = 0; i < 3; ++i) {
    out += i == 0 ? "\n        " : ",\n        ";
    out += keys[i];
    append_number(out, o.angles[i]);
  }
  out += "\n      },\n      \"matrix\": [";
  for (std::size_t i = 0; i < 3; ++i) {
    out += i == 0 ? "\n        [" : ",\n        [";
    for (std::size_t j = 0; j < 3; ++j) {
      out += j == 0 ? "\n          " : ",\n          ";
      append_quoted(out, o.matrix[i][j]);
    }
    out += "\n        ]";
  }
  out += "\n      ],\n      \"quaternion\": {\n        \"w\": ";
  append_quoted(out, o.q.w);
  out += ",\n        \"x\": ";
  append_quoted(out, o.q.x);
  out += ",\n        \"y\": ";
  append_quoted(out, o.q.y);
  out += ",\n        \"z\": ";
  append_quoted(out, o.q.z);
  out += "\n      },\n      \"axis\": [";
  for (int i = 0; i < 3; ++i) {
    out += i == 0 ? "\n        \"" : ",\n        \"";
    append_axis_component(out, o.rotation, i);
    out += '"';
  }
  // An angle off the 15-degree lattice has no exact number of degrees: null, and its exact
  // cosine beside it (on finer grids only, so the quarter-turn table keeps its documented keys).
  out += "\n      ],\n      \"angle\": ";
  if (o.rotation.angle_known) {
    append_number(out, o.rotation.angle_degrees);
  } else {
    out += "null";
  }
  if (step != 90) {
    out += ",\n      \"angle_cos\": ";
    append_quoted(out, o.rotation.cos_angle);
  }
  out += o.singular ? ",\n      \"singular\": true,\n      \"combinations\": ["
                    : ",\n      \"singular\": false,\n      \"combinations\": [";
  if (o.combinations.empty()) {
    out += ']';
  } else {
    for (std::size_t k = 0; k < o.combinations.size(); ++k) {
      out += k == 0 ? "\n        [\n          " : ",\n        [\n          ";
      append_number(out, o.combinations[k][0]);
      out += ",\n          ";
      append_number(out, o.combinations[k][1]);
      out += ",\n          ";
      append_number(out, o.combinations[k][2]);
      out += "\n        ]";
    }
    out += "\n      ]";
  }
  out += "\n    }";
}

// The document's text in pieces; final_newline: as a document of its own, else as an array
// element.
std::vector<std::string> table_pieces(const orientation_table& table, bool final_newline) {
  json convention = json::object();
  convention["name"] = table.convention_name;
  convention["sequence"] = table.sequence;
  convention["frame"] = table.frame;
  convention["angles"] = json::array({table.angle_names[0], table.angle_names[1], table.angle_names[2]});

  // Thousands of orientations on the finer grids: each is written on its own, spread over the
  // cores, then spliced in where a marker stands.
  // Angle names are keys: quoted by nlohmann (which escapes whatever needs it), once.
  std::array<std::string, 3> keys;
  for (std::size_t i = 0; i < 3; ++i) keys[i] = json(table.angle_names[i]).dump() + ": ";
  std::vector<std::string> printed(table.orientations.size());
  parallel_for(printed.size(), 64, [&](std::size_t i) {
    printed[i] = exact_size_text([&](std::string& out) {
      write_orientation(out, table.orientations[i], keys, table.step);
      if (i + 1 < table.orientations.size()) out += ",\n";
    });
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
  std::vector<std::string> pieces;
  pieces.reserve(printed.size() + 2);
  if (printed.empty()) {
    pieces.push_back(text.substr(0, at) + "[]");
  } else {
    pieces.push_back(text.substr(0, at) + "[\n");
    for (std::string& p : printed) pieces.push_back(std::move(p));
    pieces.push_back("\n  ]");
  }
  pieces.back() += text.substr(at + quoted_marker.size());
  if (final_newline) pieces.back() += '\n';
  return pieces;
}

}  // namespace

std::vector<std::string> table_to_json_pieces(const orientation_table& table) { return table_pieces(table, true); }

std::vector<std::string> table_to_json_element_pieces(const orientation_table& table) {
  return table_pieces(table, false);
}

std::string table_to_json(const orientation_table& table) {
  return joined(table_to_json_pieces(table));
}

}  // namespace rotproof
