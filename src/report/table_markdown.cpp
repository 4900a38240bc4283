/// @file
/// Markdown emitter for the orientation table.
#include "report/table_markdown.hpp"

#include <algorithm>

namespace rotproof {
namespace {

// GitHub splits table rows on every unescaped pipe, even inside code spans, so every cell's
// pipes are escaped; the backslash is dropped again when the cell is rendered.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    if (c == '\n') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out;
}

std::string code(const std::string& text) { return "`" + text + "`"; }

std::string join(const std::array<exact, 3>& values, const char* separator) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += separator;
    out += values[i].to_string();
  }
  return out;
}

std::string matrix_text(const exact_matrix& m) {
  return "[" + join(m[0], ", ") + "; " + join(m[1], ", ") + "; " + join(m[2], ", ") + "]";
}

std::string quaternion_text(const quaternion& q) {
  return "(" + q.w.to_string() + ", " + q.x.to_string() + ", " + q.y.to_string() + ", " + q.z.to_string() + ")";
}

std::string combinations_text(const std::vector<std::array<int, 3>>& triples) {
  std::string out;
  for (std::size_t i = 0; i < triples.size(); ++i) {
    if (i > 0) out += ", ";
    out += "(" + std::to_string(triples[i][0]) + ", " + std::to_string(triples[i][1]) + ", " +
           std::to_string(triples[i][2]) + ")";
  }
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

template <typename Count>
std::string counted(Count n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string axis_description(const std::string& kind) {
  if (kind == "face") return "axis through the centres of opposite faces";
  if (kind == "edge") return "axis through the midpoints of opposite edges";
  if (kind == "vertex") return "axis through opposite vertices";
  return "no axis";
}

}  // namespace

std::string table_to_markdown(const orientation_table& table) {
  const auto singular = std::count_if(table.orientations.begin(), table.orientations.end(),
                                      [](const orientation& o) { return o.singular; });
  const auto& names = table.angle_names;

  std::string out = "# Orientations: " + table.convention_name + "\n\n";
  out += "Convention " + table.convention_name + ": sequence " + table.sequence + ", " + table.frame +
         " frame, angles " + names[0] + ", " + names[1] + ", " + names[2] + " in degrees, grid step " +
         std::to_string(table.step) + " degrees. " + counted(table.combinations, "combination") + ", " +
         counted(table.orientations.size(), "distinct orientation") + ", " + std::to_string(singular) +
         " singular.\n\n";
  out += "Matrices are rotation matrices acting on column vectors, rows separated by `;`. "
         "Quaternions are (w, x, y, z) with the first non-zero component positive; the axis-angle "
         "angle is in degrees. *Combinations* lists every grid triple (" +
         names[0] + ", " + names[1] + ", " + names[2] + ") in [0, 360) that gives the orientation.\n\n";

  const bool group = !table.classes.empty();
  std::vector<std::string> header{"#", cell(names[0]), cell(names[1]), cell(names[2]), "matrix", "quaternion (w, x, y, z)",
                                  "axis", "angle", "singular", "combinations"};
  if (group) header.emplace_back("class");
  out += row(header);
  out += std::string("|---:|---:|---:|---:|---|---|---|---:|---|---|") + (group ? "---|" : "") + "\n";
  for (const orientation& o : table.orientations) {
    std::vector<std::string> cells{std::to_string(o.index), std::to_string(o.angles[0]), std::to_string(o.angles[1]),
                                   std::to_string(o.angles[2]), cell(code(matrix_text(o.matrix))), cell(code(quaternion_text(o.q))),
                                   cell(code("(" + axis_component(o.rotation, 0) + ", " + axis_component(o.rotation, 1) + ", " +
                                             axis_component(o.rotation, 2) + ")")),
                                   o.rotation.angle_known ? std::to_string(o.rotation.angle_degrees)
                                                          : cell(code("acos(" + o.rotation.cos_angle.to_string() + ")")),
                                   o.singular ? "yes" : "no", cell(combinations_text(o.combinations))};
    if (group) cells.push_back(cell(o.class_name));
    out += row(cells);
  }
  if (group) {
    out += "\n## The group of " + std::to_string(table.orientations.size()) + "\n\n";
    out += "These orientations are the rotations of a cube: closed under composition and inverse. "
           "Conjugacy classes:\n\n";
    for (const group_class& c : table.classes) {
      std::string members;
      for (const int m : c.members) members += (members.empty() ? "#" : ", #") + std::to_string(m);
      out += "- " + c.name + " (" + axis_description(c.axis_kind) + "): " + counted(c.members.size(), "element") + ": " + members + "\n";
    }
    out += "\nComposition: row i, column j holds the index of matrix(i) * matrix(j) (apply j first, then i).\n\n";
    std::vector<std::string> head{"*"};
    std::string rule = "|---:|";
    for (std::size_t j = 0; j < table.composition.size(); ++j) {
      head.push_back(std::to_string(j + 1));
      rule += "---:|";
    }
    out += row(head) + rule + "\n";
    for (std::size_t i = 0; i < table.composition.size(); ++i) {
      std::vector<std::string> cells{std::to_string(i + 1)};
      for (const int k : table.composition[i]) cells.push_back(std::to_string(k));
      out += row(cells);
    }
  } else if (table.step != 90) {
    out += "\nOff the quarter-turn grid these orientations do not form a group: products of grid "
           "rotations leave the grid. An axis-angle angle that is not a multiple of 15 degrees is "
           "given by its exact cosine, acos(c); an axis written (a, b, c)*sqrt(r) is a unit vector "
           "only with that factor.\n";
  }
  return out;
}

}  // namespace rotproof
