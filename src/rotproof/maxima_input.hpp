/// @file
/// What a Maxima re-check restates: plain data taken from the input `rotproof prove` certifies.
/// It lives in the core, like certificate and orientation_table, because the proofs fill it in
/// (proofs/maxima_input.hpp) and the report writes it out (report/maxima_script.hpp), and
/// neither of those two layers depends on the other.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"
#include "rotproof/orientation_table.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotproof {

/// One point of the grid theorem: the angles and the matrix rotproof evaluated there.
struct maxima_grid_point {
  std::array<int, 3> degrees{};
  exact_matrix matrix;
};

/// What the script restates (no GiNaC here; proofs/maxima_input.hpp builds it from a
/// proof_input).
struct maxima_input {
  convention conv;
  int step = 90;  ///< the grid step of the grid, singularities and encodings theorems
  /// The stated closed form; each entry a polynomial with canonical exact coefficients in
  /// rp_c1, rp_s1, rp_c2, rp_s2, rp_c3, rp_s3 (cosine and sine of the angles in application
  /// order), e.g. "-rp_c1*rp_s2*rp_c3 + rp_s1*rp_s3".
  std::array<std::array<std::string, 3>, 3> closed_form;
  std::vector<maxima_grid_point> grid;  ///< every grid triple, as the grid theorem sees it
  orientation_table table;              ///< the table the encodings theorem checks (this step)
  orientation_table quarter_turns;      ///< the step-90 table the twenty-four and group theorems see
  std::vector<std::string> theorems;    ///< restate only these theorems' claims; empty: all
};

}  // namespace rotproof
