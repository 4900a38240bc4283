/// @file
/// Grid -> distinct matrices -> canonical encodings -> ordered table.
#include "rotproof/table_builder.hpp"

#include "rotproof/euler.hpp"
#include "rotproof/grid.hpp"
#include "rotproof/symbolic.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotproof {
namespace {

std::array<int, 3> table_key(const std::array<int, 3>& angles) {
  auto turn = [](int d) { return ((d % 360) + 360) % 360; };
  return {turn(angles[2]), turn(angles[1]), turn(angles[0])};
}

}  // namespace

orientation_table build_orientation_table(const convention& conv, int step) {
  if (step != 90) {
    throw std::invalid_argument("build_orientation_table(): step " + std::to_string(step) +
                                " is not supported yet (only 90)");
  }
  const angle_symbols sym = make_angle_symbols(conv);
  const std::vector<grid_point> points = evaluate_grid(rotation_matrix(conv, sym), sym, step);

  orientation_table table;
  table.convention_name = conv.name;
  table.sequence = conv.sequence_string();
  table.frame = conv.frame_string();
  table.angle_names = conv.angle_names;
  table.step = step;
  table.combinations = static_cast<int>(points.size());
  for (auto& cls : distinct_matrices(points)) {
    orientation o;
    o.angles = to_canonical_angles(cls.matrix, conv);
    o.matrix = cls.matrix;
    o.q = canonical_sign(from_euler(conv, o.angles));
    o.rotation = to_axis_angle(cls.matrix);
    o.singular = is_singular(conv, cls.triples.front());
    o.combinations = std::move(cls.triples);
    table.orientations.push_back(std::move(o));
  }
  std::sort(table.orientations.begin(), table.orientations.end(),
            [](const orientation& a, const orientation& b) { return table_key(a.angles) < table_key(b.angles); });
  for (std::size_t i = 0; i < table.orientations.size(); ++i) table.orientations[i].index = static_cast<int>(i + 1);
  return table;
}

}  // namespace rotproof
