/// @file
/// Where an Euler parametrisation loses rank: the Gram determinant of its Jacobian.
#pragma once

#include "rotproof/symbolic.hpp"

namespace rotproof {

/// J^T J for the Jacobian J of the three angles -> R (R read as a vector of 9 entries), in
/// trig normal form. rank J < 3 exactly where det(J^T J) = 0.
GiNaC::matrix jacobian_gram(const GiNaC::matrix& r, const angle_symbols& sym);

/// det(J^T J) in trig normal form (8 cos^2(middle) for Tait-Bryan, 8 sin^2(middle) for proper
/// Euler sequences, as the singularities theorem proves).
GiNaC::ex jacobian_gram_determinant(const GiNaC::matrix& r, const angle_symbols& sym);

}  // namespace rotproof
