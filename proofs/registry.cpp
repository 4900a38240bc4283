/// @file
/// The list of theorems and the genuine proof input.
#include "theorem.hpp"

#include "rotproof/table_builder.hpp"

namespace rotproof {

proof_input make_proof_input(const convention& conv, int step) {
  proof_input in{conv, step, make_angle_symbols(conv), {}, {}, {}, build_orientation_table(conv, step), {}};
  in.quarter_turns = step == 90 ? in.table : build_orientation_table(conv, 90);
  in.product = rotation_matrix(conv, in.sym);
  in.closed_form = stated_closed_form(conv, in.sym);
  in.rotation = in.product;
  return in;
}

const std::vector<theorem>& all_theorems() {
  static const std::vector<theorem> theorems{
      {"closed-form", prove_closed_form},   {"orthogonality", prove_orthogonality},
      {"unit-determinant", prove_unit_determinant}, {"grid", prove_grid},
      {"twenty-four", prove_twenty_four},   {"singularities", prove_singularities},
      {"gimbal-lock", prove_gimbal_lock},   {"encodings", prove_encodings},
      {"group", prove_group}};
  return theorems;
}

const theorem* find_theorem(const std::string& name) {
  for (const theorem& t : all_theorems())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace rotproof
