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

/// One convention's certificates as an element of `prove --convention all`'s array
/// (json_array.hpp): "convention": convention_id first, then the members of
/// certificates_to_json's object in its layout, and no final newline.
std::string certificates_to_json_element(const std::vector<certificate>& certificates, const std::string& convention_id);

}  // namespace rotproof
