/// @file
/// The Coq script's sections for the 45- and 30-degree grids: values in Q(sqrt 2) or Q(sqrt 3)
/// computed by the kernel (pairs of rationals), the grid lemmas, and the distinct orientations
/// decided in Q.
#pragma once

#include "rotproof/coq_input.hpp"

#include <string>

namespace rotproof::coq_sqrt2 {

/// Arithmetic on a + b sqrt r (a, b rational; r = 2 at step 45, 3 at step 30), matrices over
/// it, the convention's product carried to R, and the decision procedure for "these matrices
/// are pairwise different".
std::string library(const coq_input& in);

/// The value lemmas (each exact value once), cos and sin at the grid angles as such values, the
/// orientations as matrices over Q(sqrt r) with their links to the orientation definitions
/// (which must come first), and the grid lemmas.
std::string grid(const coq_input& in);

/// NoDup orientations, decided by the kernel on the Q(sqrt r) matrices.
std::string distinct(const coq_input& in);

}  // namespace rotproof::coq_sqrt2
