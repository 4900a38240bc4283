/// @file
/// Theorem certificates as JSON, for programs that check or archive the proofs.
#pragma once

#include "rotproof/certificate.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// {"theorems": [...], "summary": {"theorems", "proven", "refuted", "undecided"}}, two-space
/// indent and a trailing newline; "counterexample" appears only for refuted theorems.
std::string certificates_to_json(const std::vector<certificate>& certificates);

}  // namespace rotproof
