/// @file
/// The double builders against the exact core: every convention, active and passive, on the grid.
#include "all_conventions_48.hpp"
#include "rotproof/encodings.hpp"
#include "rotproof/grid.hpp"
#include "rotproof/symbolic.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/precise.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotproof;
using namespace rotproof::validate;

namespace {
std::array<double, 3> radians_of(const std::array<int, 3>& d) {
  return {d[0] * degrees_to_radians, d[1] * degrees_to_radians, d[2] * degrees_to_radians};
}
using rotproof_test::all_48;
}  // namespace

TEST_CASE("matrix_from_angles equals the exact symbolic matrix on the 90-degree grid, all 48 conventions") {
  for (const convention& conv : all_48()) {
    const angle_symbols sym = make_angle_symbols(conv);
    const fast_convention fc = make_fast_convention(conv);
    const std::vector<grid_point> points = evaluate_grid(rotation_matrix(conv, sym), sym, 90);
    REQUIRE(points.size() == 64);
    for (const grid_point& p : points) {
      const mat3 m = matrix_from_angles(fc, radians_of(p.degrees));
      for (std::size_t i = 0; i < 9; ++i) {
        INFO(conv.full_id() << " at " << p.degrees[0] << ", " << p.degrees[1] << ", " << p.degrees[2] << " entry " << i);
        REQUIRE(std::fabs(m[i] - p.matrix[i / 3][i % 3].to_double()) <= 1e-15);
      }
    }
  }
}

TEST_CASE("quaternion_from_angles equals the exact from_euler on the 45-degree grid, all 48 conventions") {
  for (const convention& conv : all_48()) {
    const fast_convention fc = make_fast_convention(conv);
    for (const std::array<int, 3>& t : grid_triples(45)) {
      const quaternion e = from_euler(conv, t);
      const quat q = quaternion_from_angles(fc, radians_of(t));
      INFO(conv.full_id() << " at " << t[0] << ", " << t[1] << ", " << t[2]);
      REQUIRE(std::fabs(q[0] - e.w.to_double()) <= 1e-15);
      REQUIRE(std::fabs(q[1] - e.x.to_double()) <= 1e-15);
      REQUIRE(std::fabs(q[2] - e.y.to_double()) <= 1e-15);
      REQUIRE(std::fabs(q[3] - e.z.to_double()) <= 1e-15);
      // The quaternion's matrix is the convention's matrix.
      const mat3 from_q = matrix_from_quaternion(q);
      const mat3 m = matrix_from_angles(fc, radians_of(t));
      for (std::size_t i = 0; i < 9; ++i) REQUIRE(std::fabs(from_q[i] - m[i]) <= 1e-15);
    }
  }
}

TEST_CASE("the exact lattice references equal the double builders on the 45-degree grid") {
  for (const convention& conv : all_48()) {
    const lattice_cache cache(conv);
    const fast_convention fc = make_fast_convention(conv);
    for (const std::array<int, 3>& t : grid_triples(45)) {
      const lattice_entry& e = cache.get(t);
      const mat3 m = matrix_from_angles(fc, radians_of(t));
      for (std::size_t i = 0; i < 9; ++i) REQUIRE(std::fabs(m[i] - e.m[i]) <= 1e-15);
    }
  }
}

TEST_CASE("quaternion_from_matrix inverts matrix_from_quaternion up to sign") {
  const fast_convention fc = make_fast_convention(heading_attitude_bank());
  for (const std::array<double, 3>& a : {std::array<double, 3>{0.1, 0.2, 0.3}, {3.0, -1.5, 2.0}, {0, 1.5707963267948966, 0},
                                         {3.141592653589793, 0, 0}}) {
    quat q = quaternion_from_angles(fc, a);
    const quat back = quaternion_from_matrix(matrix_from_quaternion(q));
    const double sign = back[0] * q[0] + back[1] * q[1] + back[2] * q[2] + back[3] * q[3] < 0 ? -1 : 1;
    for (std::size_t i = 0; i < 4; ++i) REQUIRE(std::fabs(back[i] - sign * q[i]) <= 1e-15);
  }
}
