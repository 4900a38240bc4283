// Shared by the handout tests: tables built once, the documented projection typed out again.
#pragma once

#include "report/handout_content.hpp"
#include "report/handout_text_extents.hpp"
#include "rotproof/table_builder.hpp"

#include <array>
#include <cmath>
#include <string>

namespace rotproof::test {

/// The heading-attitude-bank table (building runs GiNaC on 64 triples, so only once).
inline const orientation_table& hab_table() {
  static const orientation_table table = build_orientation_table(heading_attitude_bank());
  return table;
}

/// The renderers' text measurer, shared by the tests (it caches what it measured).
inline const handout::text_measurer& label_measurer() {
  static const handout::text_measurer measure = handout::cairo_text_measurer();
  return measure;
}

inline const handout::handout_content& hab_handout() {
  static const handout::handout_content content =
      handout::build_handout(hab_table(), heading_attitude_bank(), label_measurer());
  return content;
}

/// The view as the header documents it (az = -30, el = 20 degrees), written independently of
/// the implementation: u to the right, v up.
inline std::array<double, 2> documented_view(double x, double y, double z) {
  const double pi = 3.14159265358979323846;
  const double az = -30.0 * pi / 180.0;
  const double el = 20.0 * pi / 180.0;
  return {std::cos(az) * x + std::sin(az) * z, std::cos(el) * y - std::sin(el) * (-std::sin(az) * x + std::cos(az) * z)};
}

/// Column k of an exact matrix (row k when transposed), in doubles: R e_k.
inline std::array<double, 3> column(const exact_matrix& m, std::size_t k, bool transposed = false) {
  if (transposed) return {m[k][0].to_double(), m[k][1].to_double(), m[k][2].to_double()};
  return {m[0][k].to_double(), m[1][k].to_double(), m[2][k].to_double()};
}

}  // namespace rotproof::test
