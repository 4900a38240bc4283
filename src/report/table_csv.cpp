/// @file
/// CSV emitter for the orientation table.
#include "report/table_csv.hpp"

#include <vector>

namespace rotproof {
namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, inner quotes doubled.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string line(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += field(fields[i]);
  }
  return out + "\n";
}

std::string combinations_field(const std::vector<std::array<int, 3>>& triples) {
  std::string out;
  for (std::size_t i = 0; i < triples.size(); ++i) {
    if (i > 0) out += "; ";
    out += std::to_string(triples[i][0]) + " " + std::to_string(triples[i][1]) + " " + std::to_string(triples[i][2]);
  }
  return out;
}

}  // namespace

std::string table_to_csv(const orientation_table& table) {
  std::vector<std::string> header{"index", table.angle_names[0], table.angle_names[1], table.angle_names[2]};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) header.push_back("m" + std::to_string(r) + std::to_string(c));
  }
  for (const char* name : {"qw", "qx", "qy", "qz", "axis_x", "axis_y", "axis_z", "angle", "singular", "combinations", "class", "axis_kind"}) {
    header.emplace_back(name);
  }

  std::string out = line(header);
  for (const orientation& o : table.orientations) {
    std::vector<std::string> fields{std::to_string(o.index), std::to_string(o.angles[0]), std::to_string(o.angles[1]),
                                    std::to_string(o.angles[2])};
    for (const auto& matrix_row : o.matrix) {
      for (const exact& v : matrix_row) fields.push_back(v.to_string());
    }
    for (const exact* v : {&o.q.w, &o.q.x, &o.q.y, &o.q.z}) fields.push_back(v->to_string());
    for (int i = 0; i < 3; ++i) fields.push_back(axis_component(o.rotation, i));
    // Degrees when on the 15-degree lattice, else the exact arccosine.
    fields.push_back(o.rotation.angle_known ? std::to_string(o.rotation.angle_degrees)
                                            : "acos(" + o.rotation.cos_angle.to_string() + ")");
    fields.emplace_back(o.singular ? "true" : "false");
    fields.push_back(combinations_field(o.combinations));
    fields.push_back(o.class_name);  // empty off the quarter-turn grid, where there is no group
    fields.push_back(o.axis_kind);
    out += line(fields);
  }
  return out;
}

}  // namespace rotproof
