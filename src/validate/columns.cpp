/// @file
/// Header names to slots, with an error naming the column for anything unknown or missing.
#include "validate/columns.hpp"

#include "validate/input_error.hpp"

#include <algorithm>

namespace rotproof::validate {

namespace {
constexpr const char* quaternion_names[4] = {"qw", "qx", "qy", "qz"};
constexpr const char* axis_names[4] = {"axis_x", "axis_y", "axis_z", "angle"};

// The slot a fixed (non-angle) name stands for, or -1.
int fixed_slot(std::string_view name) {
  if (name.size() == 3 && name[0] == 'm' && name[1] >= '0' && name[1] <= '3' && name[2] >= '0' && name[2] <= '3')
    return matrix_slot(name[1] - '0', name[2] - '0');
  for (int i = 0; i < 4; ++i) {
    if (name == quaternion_names[i]) return slot_qw + i;
    if (name == axis_names[i]) return slot_axis_x + i;
  }
  return -1;
}
}  // namespace

std::string slot_name(int s, const std::array<std::string, 3>& angle_names) {
  if (s < slot_m00) return angle_names[static_cast<std::size_t>(s)];
  if (s < slot_qw) return "m" + std::to_string((s - slot_m00) / 4) + std::to_string((s - slot_m00) % 4);
  if (s < slot_axis_x) return quaternion_names[s - slot_qw];
  return axis_names[s - slot_axis_x];
}

schema make_schema(const std::vector<std::string>& names, const angle_naming& naming, long line,
                   const std::vector<std::string>& ignored) {
  schema out;
  out.column_names = names;
  out.angle_names = naming.names;
  // Columns that no fixed name, angle name or ignored name claims: the angles by position
  // (detect, or validate's fallback), else an error.
  std::vector<std::size_t> unknown;
  bool named_angle = false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (name.empty()) throw input_error(line, static_cast<long>(i) + 1, "empty column name");
    const bool known = fixed_slot(name) >= 0 || name == "family" ||
                       std::find(ignored.begin(), ignored.end(), name) != ignored.end();
    const bool angle = !naming.any_names && std::find(naming.names.begin(), naming.names.end(), name) != naming.names.end();
    named_angle = named_angle || angle;
    if (!known && !angle) unknown.push_back(i);
  }
  const bool by_position =
      naming.any_names || (naming.by_position_fallback && !named_angle && unknown.size() == 3);
  if (!by_position && !unknown.empty()) {
    const std::size_t i = unknown.front();
    std::string why = "unknown column '" + names[i] + "' (expected " + naming.names[0] + ", " + naming.names[1] + ", " +
                      naming.names[2] + ", m00 ... m22 or m00 ... m33, qw qx qy qz, axis_x axis_y axis_z angle, family";
    // Taking angles by position was possible only with three unknown columns; say why not when
    // there were at least that many and no angle names (else the column is simply unknown).
    if (naming.by_position_fallback && !named_angle && unknown.size() > 3)
      why += "; " + std::to_string(unknown.size()) +
             " columns have no known name, so the three angles cannot be taken by position; --angle-columns A,B,C "
             "names them";
    throw input_error(line, static_cast<long>(i) + 1, why + ")");
  }
  out.angles_by_position = by_position && !naming.any_names;

  std::array<long, slot_count> column_of{};  // 1-based column of each slot, 0 when absent
  long family_column = 0;
  int next_angle = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const long column = static_cast<long>(i) + 1;
    int s = fixed_slot(name);
    if (s < 0 && name == "family") {
      if (family_column != 0)
        throw input_error(line, column, "column 'family' appears twice (first in column " + std::to_string(family_column) + ")");
      family_column = column;
      out.has_family = true;
      out.slot_of_column.push_back(slot_family);
      continue;
    }
    if (s < 0 && std::find(ignored.begin(), ignored.end(), name) != ignored.end()) {
      out.slot_of_column.push_back(-1);
      continue;
    }
    if (s < 0 && !by_position) {
      for (int a = 0; a < 3; ++a)
        if (name == naming.names[static_cast<std::size_t>(a)]) s = slot_angle0 + a;
    }
    if (s < 0) {  // by position: one of the unknown columns
      if (next_angle == 3)
        throw input_error(line, column, "unknown column '" + name + "': three angle columns were already found");
      out.angle_names[static_cast<std::size_t>(next_angle)] = name;
      s = slot_angle0 + next_angle++;
    }
    if (column_of[static_cast<std::size_t>(s)] != 0)
      throw input_error(line, column, "column '" + name + "' appears twice (first in column " +
                                          std::to_string(column_of[static_cast<std::size_t>(s)]) + ")");
    column_of[static_cast<std::size_t>(s)] = column;
    out.slot_of_column.push_back(s);
  }

  // A group is present when any member is; then every member must be.
  const auto require = [&](const std::vector<int>& slots, const char* group) {
    bool any = false;
    for (int s : slots) any = any || column_of[static_cast<std::size_t>(s)] != 0;
    if (!any) return false;
    for (int s : slots)
      if (column_of[static_cast<std::size_t>(s)] == 0)
        throw input_error(line, 0, std::string("missing column '") + slot_name(s, out.angle_names) + "' (the " + group +
                                       " needs all of its columns)");
    return true;
  };
  out.has_angles = require({0, 1, 2}, "angles");
  std::vector<int> m3, m4_extra;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) (r < 3 && c < 3 ? m3 : m4_extra).push_back(matrix_slot(r, c));
  bool any_extra = false;
  for (int s : m4_extra) any_extra = any_extra || column_of[static_cast<std::size_t>(s)] != 0;
  if (any_extra) {
    std::vector<int> all = m3;
    all.insert(all.end(), m4_extra.begin(), m4_extra.end());
    require(all, "4x4 matrix");
    out.matrix_size = 4;
  } else if (require(m3, "matrix")) {
    out.matrix_size = 3;
  }
  out.has_quaternion = require({slot_qw, slot_qw + 1, slot_qw + 2, slot_qw + 3}, "quaternion");
  out.has_axis_angle = require({slot_axis_x, slot_axis_x + 1, slot_axis_x + 2, slot_axis_angle}, "axis-angle");
  if (out.matrix_size == 0 && !out.has_quaternion && !out.has_axis_angle && !(naming.angles_alone && out.has_angles)) {
    throw input_error(line, 0, out.has_angles
                                   ? "nothing to check: angles alone; add a matrix (m00 ... m22), a quaternion (qw qx qy qz) "
                                     "or an axis-angle (axis_x axis_y axis_z angle)"
                                   : "no columns: expected angles, m00 ... m22, qw qx qy qz or axis_x axis_y axis_z angle");
  }
  return out;
}

}  // namespace rotproof::validate
