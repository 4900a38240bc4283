/// @file
/// The Coq script's singularities section: the Jacobian columns proven to be the derivatives,
/// and the Gram determinant, zero exactly where the middle angle is singular.
#pragma once

#include "rotproof/coq_input.hpp"

#include <string>
#include <vector>

namespace rotproof::coq_singularities_text {

/// The section (after the closed form, whose definitions it uses).
std::string section(const coq_input& in);

/// Its main theorems, in script order.
std::vector<std::string> theorem_names();

}  // namespace rotproof::coq_singularities_text
