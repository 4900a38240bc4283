/// @file
/// What a theorem returns: its statement, method, exact intermediate steps and verdict.
#pragma once

#include <string>
#include <vector>

namespace rotproof {

enum class verdict { proven, refuted, undecided };

/// "proven", "refuted" or "undecided".
const char* to_string(verdict v);

struct proof_step {
  std::string description;  ///< what was done, in one line
  std::string result;       ///< the exact intermediate result, canonically printed
};

struct certificate {
  std::string name;       ///< e.g. "orthogonality"
  std::string statement;  ///< the claim, in one sentence
  std::string method;     ///< how it is decided
  std::vector<proof_step> steps;
  verdict outcome = verdict::undecided;
  std::string counterexample;  ///< when refuted: an exact witness (angles and offending values)
};

}  // namespace rotproof
