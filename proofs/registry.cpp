/// @file
/// The list of theorems and the genuine proof input.
#include "theorem.hpp"

#include "rotproof/table_builder.hpp"

#include <functional>
#include <stdexcept>

namespace rotproof {

namespace {

// The input without its tables, then the tables, built while beside(input) runs.
proof_input input_with_tables_beside(const convention& conv, int step, const std::function<void(const symbolic_input&)>& beside) {
  proof_input in{{conv, step, make_angle_symbols(conv), {}, {}, {}}, {}, {}};
  in.product = rotation_matrix(conv, in.sym);
  in.closed_form = stated_closed_form(conv, in.sym);
  in.rotation = in.product;
  // The quarter-turn table (a grid of 64) is built there too, on this thread, when it is not
  // the table itself.
  orientation_table quarter_turns;
  in.table = build_orientation_table(conv, step, [&] {
    beside(static_cast<const symbolic_input&>(in));
    if (step != 90) quarter_turns = build_orientation_table(conv, 90);
  });
  in.quarter_turns = step == 90 ? in.table : std::move(quarter_turns);
  return in;
}

}  // namespace

proof_input make_proof_input(const convention& conv, int step) {
  return input_with_tables_beside(conv, step, [](const symbolic_input&) {});
}

certificate theorem::prove(const proof_input& in) const {
  if (const auto* early = std::get_if<early_proof>(&proof)) return (*early)(in);
  return std::get<late_proof>(proof)(in);
}

certificate theorem::prove_early(const symbolic_input& in) const {
  const auto* early = std::get_if<early_proof>(&proof);
  if (early == nullptr) throw std::logic_error("theorem " + name + " reads the tables: it cannot be proven before them");
  return (*early)(in);
}

proven_input prove_on_genuine_input(const convention& conv, int step, const std::vector<const theorem*>& chosen) {
  std::vector<certificate> certificates(chosen.size());
  // The early ones see the input before its tables are set (their type has none).
  proof_input input = input_with_tables_beside(conv, step, [&](const symbolic_input& without_tables) {
    for (std::size_t k = 0; k < chosen.size(); ++k)
      if (chosen[k]->before_tables()) certificates[k] = chosen[k]->prove_early(without_tables);
  });
  for (std::size_t k = 0; k < chosen.size(); ++k)
    if (!chosen[k]->before_tables()) certificates[k] = chosen[k]->prove(input);
  return {std::move(input), std::move(certificates)};
}

const std::vector<theorem>& all_theorems() {
  // Early: symbolic theorems (GiNaC) that read neither table.
  using early = theorem::early_proof;
  using late = theorem::late_proof;
  static const std::vector<theorem> theorems{
      {"closed-form", early{prove_closed_form}},      {"orthogonality", early{prove_orthogonality}},
      {"unit-determinant", early{prove_unit_determinant}}, {"grid", late{prove_grid}},
      {"twenty-four", late{prove_twenty_four}},       {"singularities", early{prove_singularities}},
      {"gimbal-lock", early{prove_gimbal_lock}},      {"encodings", late{prove_encodings}},
      {"group", late{prove_group}}};
  return theorems;
}

const theorem* find_theorem(const std::string& name) {
  for (const theorem& t : all_theorems())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace rotproof
