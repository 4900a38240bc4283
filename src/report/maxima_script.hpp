/// @file
/// A Maxima batch script that re-derives every claim `rotproof prove` certifies, on its own
/// (Maxima's trig simplifier and exact arithmetic, not GiNaC nor rotproof's), one PASS or
/// FAIL line per claim.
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

/// What the script restates: plain data taken from the input prove certifies (no GiNaC here;
/// proofs/maxima_input.hpp builds it from a proof_input).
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

/// The claim names in script order. Each is its theorem's name, alone or followed by "/" and
/// a detail ("closed-form", "grid/90,0,270", "encodings/07/quaternion", "singularities/07");
/// unique, stable from run to run, without whitespace. Throws std::invalid_argument when the
/// step does not divide 360 or a table's step disagrees with it.
std::vector<std::string> maxima_claim_names(const maxima_input& in);

/// The batch script. `maxima -q -r 'batchload("FILE")$' </dev/null` prints "PASS name" or
/// "FAIL name" for each claim in the order of maxima_claim_names (a claim whose check raises
/// a Maxima error is a FAIL), then "rotproof-maxima: N claims, P passed, F failed". Exact
/// values are written with exact::to_string(), so the script is byte-identical across runs.
std::string maxima_script(const maxima_input& in);

}  // namespace rotproof
