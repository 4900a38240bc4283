/// @file
/// Small hand-made tables for the emitter tests: values and names that the real 90-degree
/// table never contains (sums of radicals, commas, quotes, pipes, LaTeX specials).
#pragma once

#include "rotproof/orientation_table.hpp"
#include "rotproof/table_builder.hpp"

namespace rotproof::test {

/// The real heading-attitude-bank table, built once: building it runs GiNaC on 64 triples.
inline const orientation_table& real_table() {
  static const orientation_table table = build_orientation_table(heading_attitude_bank());
  return table;
}

/// One orientation: a 15-degree roll about x, whose values are sums of two radicals. The
/// quaternion is arbitrary data (not that roll's) chosen to exercise signs and fractions.
inline orientation_table tricky_table(const std::array<std::string, 3>& angle_names) {
  const exact c = cos_degrees(15);  // (sqrt(2) + sqrt(6))/4
  const exact s = sin_degrees(15);  // (-sqrt(2) + sqrt(6))/4
  orientation o;
  o.index = 1;
  o.angles = {0, 0, 15};
  o.matrix = {{{exact(1), exact(0), exact(0)}, {exact(0), c, -s}, {exact(0), s, c}}};
  o.q = {rational(1, 2), -exact::sqrt_of(3) * rational(1, 3), exact(0), exact(-1)};
  o.rotation = {{exact(1), exact(0), exact(0)}, 15};
  o.singular = false;
  o.combinations = {{0, 0, 15}, {180, 180, 195}};

  orientation_table table;
  table.convention_name = "odd name";
  table.sequence = "XYZ";
  table.frame = "extrinsic";
  table.angle_names = angle_names;
  table.step = 15;
  table.combinations = 13824;
  table.orientations.push_back(o);
  return table;
}

}  // namespace rotproof::test
