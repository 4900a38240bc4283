/// @file
/// The list of theorems and the genuine proof input.
#include "theorem.hpp"

#include "rotproof/table_builder.hpp"

#include <functional>

namespace rotproof {

namespace {

// The input without its tables, then the tables, built while beside(input) runs.
proof_input input_with_tables_beside(const convention& conv, int step, const std::function<void(const proof_input&)>& beside) {
  proof_input in{conv, step, make_angle_symbols(conv), {}, {}, {}, {}, {}};
  in.product = rotation_matrix(conv, in.sym);
  in.closed_form = stated_closed_form(conv, in.sym);
  in.rotation = in.product;
  // The quarter-turn table (a grid of 64) is built there too, on this thread, when it is not
  // the table itself.
  orientation_table quarter_turns;
  in.table = build_orientation_table(conv, step, [&] {
    beside(in);
    if (step != 90) quarter_turns = build_orientation_table(conv, 90);
  });
  in.quarter_turns = step == 90 ? in.table : std::move(quarter_turns);
  return in;
}

}  // namespace

proof_input make_proof_input(const convention& conv, int step) {
  return input_with_tables_beside(conv, step, [](const proof_input&) {});
}

proven_input prove_on_genuine_input(const convention& conv, int step, const std::vector<const theorem*>& chosen) {
  std::vector<certificate> certificates(chosen.size());
  // The early ones see the input before its tables are set, which they do not read.
  proof_input input = input_with_tables_beside(conv, step, [&](const proof_input& without_tables) {
    for (std::size_t k = 0; k < chosen.size(); ++k)
      if (chosen[k]->before_tables) certificates[k] = chosen[k]->prove(without_tables);
  });
  for (std::size_t k = 0; k < chosen.size(); ++k)
    if (!chosen[k]->before_tables) certificates[k] = chosen[k]->prove(input);
  return {std::move(input), std::move(certificates)};
}

const std::vector<theorem>& all_theorems() {
  // before_tables: symbolic theorems (GiNaC) that read neither table.
  static const std::vector<theorem> theorems{
      {"closed-form", prove_closed_form, true},   {"orthogonality", prove_orthogonality, true},
      {"unit-determinant", prove_unit_determinant, true}, {"grid", prove_grid, false},
      {"twenty-four", prove_twenty_four, false},  {"singularities", prove_singularities, true},
      {"gimbal-lock", prove_gimbal_lock, true},   {"encodings", prove_encodings, false},
      {"group", prove_group, false}};
  return theorems;
}

const theorem* find_theorem(const std::string& name) {
  for (const theorem& t : all_theorems())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace rotproof
