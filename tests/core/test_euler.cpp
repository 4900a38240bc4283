// Tests of the exact heading-attitude-bank decoder and singular test.
#include <catch2/catch.hpp>

#include "rotproof/angles.hpp"
#include "rotproof/euler.hpp"
#include "rotproof/grid.hpp"

using namespace rotproof;

TEST_CASE("euler: decoding rebuilds every grid matrix, in canonical ranges", "[euler]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  for (const grid_point& p : evaluate_grid(r, sym, 90)) {
    const auto a = to_canonical_angles(p.matrix, conv);
    INFO(to_string(p.matrix) << " -> " << a[0] << " " << a[1] << " " << a[2]);
    CHECK(evaluate(r, sym, a) == p.matrix);
    CHECK(a[1] >= -90);
    CHECK(a[1] <= 90);
    CHECK(a[0] == wrap_degrees(a[0]));
    CHECK(a[2] == wrap_degrees(a[2]));
    if (is_singular(conv, p.degrees)) CHECK(a[2] == 0);
  }
}

TEST_CASE("euler: a finer grid decodes too (multiples of 30 degrees)", "[euler]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  const exact_matrix m = evaluate(r, sym, {30, 60, -150});
  const auto a = to_canonical_angles(m, conv);
  CHECK(a == std::array<int, 3>{30, 60, -150});
}

TEST_CASE("euler: singular exactly where cos(attitude) = 0", "[euler]") {
  const convention& conv = heading_attitude_bank();
  CHECK(is_singular(conv, {0, 90, 0}));
  CHECK(is_singular(conv, {90, 270, 180}));
  CHECK_FALSE(is_singular(conv, {90, 0, 90}));
  CHECK_FALSE(is_singular(conv, {0, 180, 0}));
}

TEST_CASE("euler: a matrix off the lattice is rejected with a reason", "[euler]") {
  const exact_matrix m{{{rational(3, 5), 0, rational(4, 5)}, {0, 1, 0}, {rational(-4, 5), 0, rational(3, 5)}}};
  CHECK_THROWS_WITH(to_canonical_angles(m, heading_attitude_bank()), Catch::Contains("multiple of 15"));
}
