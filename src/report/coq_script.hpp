/// @file
/// A Coq proof script of what `rotproof prove` certifies, over Coq's own real numbers, sin,
/// cos and PI: every algebraic step carries rotproof's certificate, so `coqc FILE` only checks.
#pragma once

#include "rotproof/coq_input.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// The theorems of rotproof that the Coq script states, in script order.
const std::vector<std::string>& coq_supported_theorems();

/// The names of the script's main theorems (those a reader runs `Print Assumptions` on), in
/// script order, for the theorems selected in in.theorems (empty: all supported ones).
/// Throws std::invalid_argument when in.step is not 90, 45 or 30 or the table is not of that
/// step. Off step 90 the group is not stated (a step-90 theorem), nor the axis-angle pairs
/// (their axes need radicals such as sqrt 7 and sqrt 14, their angles arc cosines off the
/// lattice); at step 45 the encodings are the quaternions (in sqrt 2 and sqrt(2 + sqrt 2)), at
/// step 30 they are skipped (skipped theorems are left out even when selected).
std::vector<std::string> coq_theorem_names(const coq_input& in);

/// The script: `coqc FILE` accepts it exactly when every certificate checks. Byte-identical
/// across runs (every value comes from canonical printers). Throws as coq_theorem_names.
/// At step 90, when it states the twenty-four, encodings or group theorems, the script rests on
/// the shared library (coq_library): with library_source it includes that library, made from
/// library_source (a step-90 input of every theorem, for coq_library), as its first part, so
/// that the file stands alone; without, it requires the library as RotproofCube.vo from its
/// folder (many conventions' files then share one compiled library).
std::string coq_script(const coq_input& in, const coq_input* library_source);

/// The shared library RotproofCube.v: the 24 step-90 orientations in a convention-free order,
/// their distinctness, encodings and group. Byte-identical for every convention's input (a
/// step-90 input with its composition table and encodings). Throws std::invalid_argument
/// for another step.
std::string coq_library(const coq_input& in);

}  // namespace rotproof
