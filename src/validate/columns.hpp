/// @file
/// Column roles: which header names (CSV) or keys (JSON Lines) hold angles, matrix entries,
/// quaternion and axis-angle components, and which groups a file provides.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace rotproof::validate {

/// Where a value lives in a row: three angles, a 4x4 matrix m[r][c] (3x3 uses r, c < 3), the
/// quaternion (w, x, y, z), the axis and the axis-angle's angle.
enum slot : int {
  slot_angle0 = 0,
  slot_m00 = 3,             ///< m[r][c] at slot_m00 + 4 r + c
  slot_qw = 19,
  slot_axis_x = 23,
  slot_axis_angle = 26,
  slot_count = 27,
};
constexpr int matrix_slot(int r, int c) { return slot_m00 + 4 * r + c; }

/// slot_of_column's mark for the text column "family" (which stress family a vectors row is in).
constexpr int slot_family = -2;

/// The values of one data row, by slot; line is the row's line in the file. family views the
/// row's "family" field in the input text: valid only while its block is being checked.
struct row {
  long line = 0;
  std::array<double, slot_count> v{};
  std::string_view family;
};

/// The name of a slot as written in a header: "heading", "m01", "qw", "axis_x", "angle".
std::string slot_name(int s, const std::array<std::string, 3>& angle_names);

/// What a header provides and where each column goes.
struct schema {
  std::vector<int> slot_of_column;         ///< per column; -1 for an ignored column (JSONL "exact")
  std::vector<std::string> column_names;   ///< as written, trimmed
  std::array<std::string, 3> angle_names;  ///< as found in the file (detect: any three names)
  bool has_angles = false;
  int matrix_size = 0;                     ///< 0, 3 or 4
  bool has_quaternion = false;
  bool has_axis_angle = false;
  bool has_family = false;                 ///< a "family" text column (vectors --stress)
  bool angles_by_position = false;         ///< angles were the three columns of no other role
  /// How many representations a row carries (angles, matrix, quaternion, axis-angle).
  int representations() const {
    return int{has_angles} + int{matrix_size != 0} + int{has_quaternion} + int{has_axis_angle};
  }
};

/// How angle columns are recognised.
struct angle_naming {
  std::array<std::string, 3> names;  ///< the convention's angle names, or the columns the user named
  bool any_names = false;            ///< detect: the three columns that are no other role, in file order
  /// validate: when no column carries one of `names`, the three columns of no other role, in
  /// file order, are the angles (as detect takes them); off when the user named the columns.
  bool by_position_fallback = false;
  /// convert --from: angles alone are the whole input (validate and detect need a second
  /// representation to compare them with).
  bool angles_alone = false;
};

/// Maps header names to slots. Throws input_error(line, column) for an unknown or repeated
/// name, a group with some members missing (naming the first missing one), or no usable group.
/// With by_position_fallback, unknown names are the angles only when there are exactly three
/// of them and no column has an angle name; any other unknown name is an error at its column.
/// ignored: names accepted and skipped (JSONL's "exact" object).
schema make_schema(const std::vector<std::string>& names, const angle_naming& naming, long line,
                   const std::vector<std::string>& ignored = {});

}  // namespace rotproof::validate
