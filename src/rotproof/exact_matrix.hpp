/// @file
/// 3x3 matrices and 3-vectors of exact numbers, with the few operations the proofs need.
#pragma once

#include "rotproof/exact.hpp"

#include <array>
#include <optional>
#include <string>

namespace rotproof {

using exact_vector = std::array<exact, 3>;
using exact_matrix = std::array<std::array<exact, 3>, 3>;  ///< row-major: m[row][column]

exact_matrix identity_matrix();
exact_matrix transpose(const exact_matrix& m);
exact_matrix operator*(const exact_matrix& a, const exact_matrix& b);
exact determinant(const exact_matrix& m);
bool is_identity(const exact_matrix& m);

/// Whether R^T R = I and det R = 1, decided on machine words (word_number) when every entry
/// is a fast form in Q(sqrt(2), sqrt(3)) (every matrix of the 15-degree grid); nullopt when an
/// entry is not or a word overflows, and the matrix then needs exact arithmetic. Once
/// R^T R = I holds, det R = +-1 and r0 x r1 = det(R) r2 for the rows, so the sign is read from
/// one component of that cross product.
std::optional<bool> rotation_on_words(const exact_matrix& m);

/// Orders matrices by representation, entry by entry: a key order for maps, not mathematics.
struct structural_less {
  bool operator()(const exact_matrix& a, const exact_matrix& b) const;
};

/// Hashes matrices by representation (equal matrices hash alike), for unordered containers.
struct structural_hash {
  std::size_t operator()(const exact_matrix& m) const;
};

/// "[[a, b, c], [d, e, f], [g, h, i]]" with canonical entries.
std::string to_string(const exact_matrix& m);
/// Appends to_string(m) to out, in place.
void append_to(std::string& out, const exact_matrix& m);
/// "(a, b, c)" with canonical entries.
std::string to_string(const exact_vector& v);

}  // namespace rotproof
