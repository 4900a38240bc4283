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
};

}  // namespace rotproof
