/// @file
/// The rotation group of the cube: classifying its elements, composing and conjugating them.
#pragma once

#include "rotproof/encodings.hpp"
#include "rotproof/exact_matrix.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// The kind of a rotation of the cube, read off its canonical axis-angle pair: "identity";
/// "face half-turn" / "face quarter-turn" (axis through the centres of opposite faces: one
/// non-zero axis component); "edge half-turn" (through midpoints of opposite edges: two);
/// "vertex third-turn" (through opposite vertices: three); "other" for anything else.
struct rotation_kind {
  std::string class_name;
  std::string axis_kind;  ///< "none", "face", "edge", "vertex" or "other"
};
rotation_kind classify(const axis_angle& rotation);

/// composition[i][j] = 1-based index k with m[k-1] = m[i] * m[j], or 0 when the product is not
/// in the list.
std::vector<std::vector<int>> composition_table(const std::vector<exact_matrix>& m);

/// The conjugacy classes of a group given as a list of matrices: 0-based member indices, each
/// class sorted, classes in order of their first member. Precondition: the list is a group.
std::vector<std::vector<int>> conjugacy_classes(const std::vector<exact_matrix>& m);

}  // namespace rotproof
