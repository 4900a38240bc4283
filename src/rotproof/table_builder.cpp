/// @file
/// Grid -> distinct matrices -> canonical encodings -> ordered table.
#include "rotproof/table_builder.hpp"

#include "rotproof/euler.hpp"
#include "rotproof/grid.hpp"
#include "rotproof/group.hpp"
#include "rotproof/jacobian.hpp"
#include "rotproof/parallel.hpp"
#include "rotproof/polynomial_matrix.hpp"
#include "rotproof/symbolic.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>

namespace rotproof {
namespace {

// The table order: canonical angles taken in [0, 360), the last angle most significant, packed
// into one integer (each turn below 2^9) so that sorting compares words, not arrays.
std::uint32_t table_key(const std::array<int, 3>& angles) {
  auto turn = [](int d) { return static_cast<std::uint32_t>(((d % 360) + 360) % 360); };
  return turn(angles[2]) << 18 | turn(angles[1]) << 9 | turn(angles[0]);
}

// The 24 quarter-turn orientations are the rotation group of the cube: label each with its
// class and tabulate composition and conjugacy (the group theorem checks all of it).
void add_group_structure(orientation_table& table) {
  std::vector<exact_matrix> matrices;
  for (const orientation& o : table.orientations) matrices.push_back(o.matrix);
  table.composition = composition_table(matrices);
  for (orientation& o : table.orientations) {
    const rotation_kind kind = classify(o.rotation);
    o.class_name = kind.class_name;
    o.axis_kind = kind.axis_kind;
  }
  for (const std::vector<int>& members : conjugacy_classes(matrices)) {
    const orientation& first = table.orientations[static_cast<std::size_t>(members.front())];
    group_class cls{first.class_name, first.axis_kind, {}};
    for (const int m : members) cls.members.push_back(m + 1);
    table.classes.push_back(std::move(cls));
  }
}

}  // namespace

orientation_table build_orientation_table(const convention& conv, int step) { return build_orientation_table(conv, step, {}); }

orientation_table build_orientation_table(const convention& conv, int step, const std::function<void()>& beside) {
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  // Shared with the theorems of a prove run, which read the same classes.
  const std::shared_ptr<const grid_classes> grouped = shared_classes(r, sym, step);
  const std::vector<grid_point>& points = grouped->points();

  orientation_table table;
  table.convention_name = conv.passive ? conv.name + ", passive" : conv.name;
  table.convention_id = conv.full_id();
  table.sequence = conv.sequence_string();
  table.frame = conv.frame_string();
  table.passive = conv.passive;
  table.angle_names = conv.angle_names;
  table.step = step;
  table.combinations = static_cast<int>(points.size());
  const std::vector<matrix_class>& classes = grouped->classes();
  // Canonical angles first: they fix the table order, so every orientation is then built in
  // its final place (orientations are large; building and then sorting them moved each again).
  // Picked among the triples that reach each matrix (integers only; the encodings theorem
  // checks that they rebuild it); decoded from the matrix when the grid lacks them.
  // Meanwhile this thread makes room for the orientations (large at fine steps, and
  // value-initialised: work that would otherwise leave the other cores waiting).
  std::vector<std::array<int, 3>> angles(classes.size());
  parallel_for_after([&] { table.orientations.resize(classes.size()); }, classes.size(), 64, [&](std::size_t i) {
    const std::optional<std::array<int, 3>> picked = canonical_among(classes[i].triples, conv);
    angles[i] = picked ? *picked : to_canonical_angles(*classes[i].matrix, conv);
  });
  std::vector<std::pair<std::uint32_t, std::size_t>> order;
  order.reserve(classes.size());
  for (std::size_t i = 0; i < classes.size(); ++i) order.emplace_back(table_key(angles[i]), i);
  std::sort(order.begin(), order.end());
  std::vector<std::array<int, 3>> ranked_angles;
  ranked_angles.reserve(classes.size());
  for (const auto& entry : order) ranked_angles.push_back(angles[entry.second]);
  from_euler_each(conv, ranked_angles, [&table](std::size_t rank) -> quaternion& { return table.orientations[rank].q; });
  // Singular where det(J^T J) vanishes at the exact angles. Its derivation is GiNaC work, for
  // this thread alone (as is the caller's beside): done here while the other cores start on
  // the encodings, which are exact arithmetic only, one orientation each.
  std::optional<vanishing_test> singular;
  const auto on_this_thread = [&] {
    singular.emplace(exact_polynomial(jacobian_gram_determinant(r, sym), sym));
    if (beside) beside();
  };
  parallel_for_after(on_this_thread, classes.size(), 64, [&](std::size_t rank) {
    const std::size_t i = order[rank].second;
    orientation& o = table.orientations[rank];
    o.index = static_cast<int>(rank + 1);
    o.angles = ranked_angles[rank];
    o.q = canonical_sign(o.q);
    o.rotation = to_axis_angle(*classes[i].matrix);
    o.matrix = *classes[i].matrix;
    o.combinations = classes[i].triples;
  });
  for (orientation& o : table.orientations) o.singular = (*singular)(o.combinations.front());  // caches, so on this thread only
  if (step == 90) add_group_structure(table);
  return table;
}

}  // namespace rotproof
