/// @file
/// The theorem registry and the input every theorem examines (normally the true matrices;
/// tests hand in corrupted ones and expect "refuted").
#pragma once

#include "rotproof/certificate.hpp"
#include "rotproof/convention.hpp"
#include "rotproof/orientation_table.hpp"
#include "rotproof/symbolic.hpp"

#include <string>
#include <vector>

namespace rotproof {

struct proof_input {
  convention conv;
  int step = 90;              ///< the grid the grid theorem and singular counts use
  angle_symbols sym;
  GiNaC::matrix product;      ///< the product of elementary rotations
  GiNaC::matrix closed_form;  ///< the stated entry-by-entry closed form
  GiNaC::matrix rotation;     ///< the matrix the other theorems examine (normally = product)
  orientation_table table;    ///< the table whose encodings are checked
  orientation_table quarter_turns;  ///< the step-90 table, whose group structure is checked
};

/// The genuine input for a convention and grid step: product, stated closed form, table.
proof_input make_proof_input(const convention& conv, int step = 90);

struct theorem {
  std::string name;  ///< command-line name, e.g. "orthogonality"
  certificate (*prove)(const proof_input&);
  /// Reads neither table of the input (symbolic work, on the calling thread): may be proven
  /// while the tables are still being built (prove_on_genuine_input).
  bool before_tables = false;
};

/// The certificates of the chosen theorems (in that order) on make_proof_input(conv, step),
/// and that input. The theorems marked before_tables run on this thread while the other cores
/// build the table (GiNaC work would otherwise leave them idle), the others once it is made;
/// each certificate is the one t.prove(make_proof_input(conv, step)) gives.
struct proven_input {
  proof_input input;
  std::vector<certificate> certificates;
};
proven_input prove_on_genuine_input(const convention& conv, int step, const std::vector<const theorem*>& chosen);

/// Every theorem, in the order `rotproof prove` runs them.
const std::vector<theorem>& all_theorems();

/// The theorem with this name, or nullptr.
const theorem* find_theorem(const std::string& name);

// One per file in proofs/.
certificate prove_closed_form(const proof_input& in);
certificate prove_orthogonality(const proof_input& in);
certificate prove_unit_determinant(const proof_input& in);
certificate prove_grid(const proof_input& in);
certificate prove_twenty_four(const proof_input& in);
certificate prove_singularities(const proof_input& in);
certificate prove_gimbal_lock(const proof_input& in);
certificate prove_encodings(const proof_input& in);
certificate prove_group(const proof_input& in);

/// The heading-attitude-bank closed form as stated (c = cos, s = sin; h, a, b):
/// [[ch*ca, -ch*sa*cb + sh*sb, ch*sa*sb + sh*cb], [sa, ca*cb, -ca*sb],
///  [-sh*ca, sh*sa*cb + ch*sb, -sh*sa*sb + ch*cb]].
GiNaC::matrix heading_attitude_bank_closed_form(const angle_symbols& sym);

/// The closed form the closed-form theorem checks the product against: the stated one for
/// heading-attitude-bank; for other conventions, the product of Rodrigues' formula
/// I + s K + (1 - c) K^2 for each axis, built independently of elementary_rotation().
/// Transposed for passive conventions.
GiNaC::matrix stated_closed_form(const convention& conv, const angle_symbols& sym);

}  // namespace rotproof
