/// @file
/// The orientation table: plain data, exact values already canonical. Emitters read it and
/// never touch GiNaC.
#pragma once

#include "rotproof/encodings.hpp"
#include "rotproof/exact_matrix.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotproof {

struct orientation {
  int index = 0;                                    ///< 1-based, in table order
  std::array<int, 3> angles{};                      ///< canonical, degrees
  exact_matrix matrix;
  quaternion q;                                     ///< canonical sign
  axis_angle rotation;                              ///< canonical axis-angle
  bool singular = false;
  std::vector<std::array<int, 3>> combinations;     ///< grid triples in [0, 360), sorted
  std::string class_name;                           ///< cube-group class (step 90 only), e.g. "edge half-turn"
  std::string axis_kind;                            ///< "none", "face", "edge", "vertex" (step 90 only)
};

/// A conjugacy class of the group of the 24 quarter-turn orientations.
struct group_class {
  std::string name;          ///< e.g. "vertex third-turn"
  std::string axis_kind;     ///< e.g. "vertex"
  std::vector<int> members;  ///< 1-based orientation indices, sorted
};

struct orientation_table {
  std::string convention_name;                      ///< e.g. "heading-attitude-bank"
  std::string convention_id;                        ///< e.g. "intrinsic-YZX" (", passive" appended)
  std::string sequence;                             ///< e.g. "YZX"
  std::string frame;                                ///< "intrinsic" or "extrinsic"
  bool passive = false;                             ///< frame rotations (transposed matrices)
  std::array<std::string, 3> angle_names;
  int step = 90;                                    ///< grid step, degrees
  int combinations = 0;                             ///< (360 / step)^3
  std::vector<orientation> orientations;            ///< distinct, in table order
  /// Only for step 90, where the orientations form a group (finer grids do not):
  /// composition[i][j] = index of matrix(i + 1) * matrix(j + 1), and the conjugacy classes.
  std::vector<std::vector<int>> composition;
  std::vector<group_class> classes;
};

}  // namespace rotproof
