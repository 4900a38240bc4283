/// @file
/// The stress families of `vectors --stress`: the angle triples where real decoders break.
#pragma once

#include "rotproof/convention.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotproof::validate {

struct stress_case {
  std::string family;             ///< "near-pole-1e-7", "pole", "half-turn", ...
  std::array<double, 3> degrees;  ///< in the convention's canonical ranges
};

/// In this order: near-pole-1e-1 ... near-pole-1e-9 (the middle angle that many degrees inside
/// each singularity, for several first and third angles), pole (exactly at each singularity),
/// half-turn (180 degrees about axes along and between the coordinate axes, and others),
/// signed-permutation (the 24 rotations whose matrices are signed permutations),
/// near-identity-1e-3, -1e-6, -1e-9 (tiny angles, alone and together).
std::vector<stress_case> stress_cases(const convention& conv);

}  // namespace rotproof::validate
