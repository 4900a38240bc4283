/// @file
/// The data and certificates of the Coq proof script, taken from the very proof input
/// `rotproof prove` certifies (its closed form, its table) and from GiNaC's division by the
/// unit-circle relations.
#pragma once

#include "rotproof/coq_input.hpp"
#include "theorem.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// The closed form in c1, s1, ..., s3, the cofactor certificates of the closed form, R^T R = I
/// and det R = 1, the gimbal-lock signs, and in.table. Throws std::logic_error when an
/// identity does not hold (the input is not genuine: there is no certificate to write).
/// theorems: state only these theorems' claims (empty: all).
coq_input make_coq_input(const proof_input& in, const std::vector<std::string>& theorems = {});

}  // namespace rotproof
