/// @file
/// Theorem certificates as plain text, for people reading proofs.txt or a terminal.
#pragma once

#include "rotproof/certificate.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// Every certificate (name, statement, method, numbered steps, verdict, and the counterexample
/// when refuted), a blank line between them, then a blank line and summary_line() with "\n".
std::string certificates_to_text(const std::vector<certificate>& certificates);

/// The same text in pieces, in order (parts of at most 512 steps of each certificate, then the
/// summary), built over the cores and written out one after another: a fine step's text is
/// never copied into one string.
std::vector<std::string> certificates_to_text_pieces(const std::vector<certificate>& certificates);

/// "8 theorems: 8 proven, 0 refuted, 0 undecided" (no newline).
std::string summary_line(const std::vector<certificate>& certificates);

/// The last line of `prove --convention all`: "24 conventions: 23 with every theorem proven, 1
/// with a theorem refuted or undecided" (no newline), from the conventions' count and how many
/// of them had every theorem proven.
std::string conventions_summary_line(std::size_t conventions, std::size_t fully_proven);

}  // namespace rotproof
