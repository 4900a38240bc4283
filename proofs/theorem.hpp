/// @file
/// The theorem registry and the input every theorem examines (normally the true matrices;
/// tests hand in corrupted ones and expect "refuted").
#pragma once

#include "rotproof/certificate.hpp"
#include "rotproof/convention.hpp"
#include "rotproof/orientation_table.hpp"
#include "rotproof/symbolic.hpp"

#include <string>
#include <variant>
#include <vector>

namespace rotproof {

/// What a symbolic theorem examines: the matrices, and no table. A theorem that takes this
/// (and not proof_input) may run while the tables are still being built; the compiler keeps
/// it from reading them.
struct symbolic_input {
  convention conv;
  int step = 90;              ///< the grid the grid theorem and singular counts use
  angle_symbols sym;
  GiNaC::matrix product;      ///< the product of elementary rotations
  GiNaC::matrix closed_form;  ///< the stated entry-by-entry closed form
  GiNaC::matrix rotation;     ///< the matrix the other theorems examine (normally = product)
};

/// The whole input: the matrices and the tables built from them.
struct proof_input : symbolic_input {
  orientation_table table;          ///< the table whose encodings are checked
  orientation_table quarter_turns;  ///< the step-90 table, whose group structure is checked
};

/// The genuine input for a convention and grid step: product, stated closed form, table.
proof_input make_proof_input(const convention& conv, int step = 90);

struct theorem {
  /// Symbolic work on the calling thread that reads no table: run while the other cores build
  /// the tables (prove_on_genuine_input). Its input type has no tables to read.
  using early_proof = certificate (*)(const symbolic_input&);
  /// Run once the tables are made: it reads them, or needs the cores itself (the grid).
  using late_proof = certificate (*)(const proof_input&);
  std::string name;  ///< command-line name, e.g. "orthogonality"
  std::variant<early_proof, late_proof> proof;

  /// True for an early proof.
  bool before_tables() const { return std::holds_alternative<early_proof>(proof); }
  /// The certificate of this theorem on the whole input.
  certificate prove(const proof_input& in) const;
  /// The certificate of an early proof on an input without tables; std::logic_error for a
  /// late one.
  certificate prove_early(const symbolic_input& in) const;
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
certificate prove_closed_form(const symbolic_input& in);
certificate prove_orthogonality(const symbolic_input& in);
certificate prove_unit_determinant(const symbolic_input& in);
certificate prove_grid(const proof_input& in);
certificate prove_twenty_four(const proof_input& in);
certificate prove_singularities(const symbolic_input& in);
certificate prove_gimbal_lock(const symbolic_input& in);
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
