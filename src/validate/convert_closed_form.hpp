/// @file
/// Canonical Euler angles of an exact rotation matrix in closed form when they are off the
/// 15-degree lattice: atan2 of exact entries, asin or acos of an exact one.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"

#include <array>
#include <optional>
#include <string>

namespace rotproof::validate {

/// One angle: its degrees when on the lattice, else a SymPy-readable expression in radians
/// ("atan2(4/5, 3/5)", "asin(1/3)", "acos(-1/3)").
struct closed_angle {
  std::optional<int> degrees;
  std::string radians_form;
};

/// The canonical angles (the decoder's formulas of euler.hpp on exact entries) of a rotation
/// matrix; singular: whether the convention is singular there (then the third angle is 0).
std::array<closed_angle, 3> closed_form_angles(const exact_matrix& m, const convention& c, bool singular);

}  // namespace rotproof::validate
