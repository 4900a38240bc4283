/// @file
/// The data a Maxima re-check restates, taken from the very proof input `rotproof prove`
/// certifies (its closed form, its grid matrices and its table).
#pragma once

#include "rotproof/maxima_input.hpp"
#include "theorem.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// The closed form as polynomials in rp_c1, rp_s1, ..., rp_s3 (canonically printed), the
/// matrix in.rotation takes at every triple of the grid of in.step (as the grid theorem
/// evaluates it), in.table and in.quarter_turns. theorems: restate only these theorems' claims (empty: all).
maxima_input make_maxima_input(const proof_input& in, const std::vector<std::string>& theorems = {});

}  // namespace rotproof
