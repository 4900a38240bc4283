// Tests of the exact Euler decoder over all 24 conventions, active and passive.
#include <catch2/catch.hpp>

#include "rotproof/angles.hpp"
#include "rotproof/euler.hpp"
#include "rotproof/grid.hpp"

using namespace rotproof;

namespace {
std::vector<convention> every_convention() {
  std::vector<convention> out;
  for (const convention& c : all_conventions()) {
    out.push_back(c);
    out.push_back(find_convention(c.id, true));
  }
  return out;
}
}  // namespace

TEST_CASE("euler: decoding rebuilds every quarter-turn matrix, in canonical ranges, for all 48", "[euler]") {
  for (const convention& conv : every_convention()) {
    const angle_symbols sym = make_angle_symbols(conv);
    const GiNaC::matrix r = rotation_matrix(conv, sym);
    for (const grid_point& p : evaluate_grid(r, sym, 90)) {
      const auto a = to_canonical_angles(p.matrix, conv);
      INFO(conv.full_id() << ": " << to_string(p.matrix) << " -> " << a[0] << " " << a[1] << " " << a[2]);
      CHECK(evaluate(r, sym, a) == p.matrix);
      CHECK(in_canonical_ranges(conv, a));
    }
  }
}

TEST_CASE("euler: generic angles (multiples of 30) come back unchanged when canonical", "[euler]") {
  for (const convention& conv : every_convention()) {
    const angle_symbols sym = make_angle_symbols(conv);
    const GiNaC::matrix r = rotation_matrix(conv, sym);
    const std::array<int, 3> angles{30, conv.is_proper_euler() ? 120 : 60, -150};
    INFO(conv.full_id());
    CHECK(to_canonical_angles(evaluate(r, sym, angles), conv) == angles);
    // The other solution (a + 180, 180 - b, c + 180) for Tait-Bryan, (a + 180, -b, c + 180)
    // for proper Euler, decodes to the canonical one.
    const std::array<int, 3> alias{angles[0] + 180, conv.is_proper_euler() ? -angles[1] : 180 - angles[1], angles[2] + 180};
    CHECK(to_canonical_angles(evaluate(r, sym, alias), conv) == angles);
  }
}

TEST_CASE("euler: heading-attitude-bank decodes with Baker's formulas and bank = 0 at the poles", "[euler]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  CHECK(to_canonical_angles(evaluate(r, sym, {90, 90, 90}), conv) == std::array<int, 3>{180, 90, 0});
  CHECK(to_canonical_angles(evaluate(r, sym, {90, -90, 90}), conv) == std::array<int, 3>{0, -90, 0});
  CHECK(to_canonical_angles(evaluate(r, sym, {0, 180, 0}), conv) == std::array<int, 3>{180, 0, 180});
}

TEST_CASE("euler: canonical ranges", "[euler]") {
  const convention& tb = heading_attitude_bank();
  const convention zxz = find_convention("ZXZ");
  CHECK(in_canonical_ranges(tb, {180, 90, 0}));
  CHECK_FALSE(in_canonical_ranges(tb, {180, 90, 30}));  // singular: the third angle must be 0
  CHECK_FALSE(in_canonical_ranges(tb, {-180, 0, 0}));
  CHECK_FALSE(in_canonical_ranges(tb, {0, 120, 0}));
  CHECK(in_canonical_ranges(zxz, {0, 120, 0}));
  CHECK_FALSE(in_canonical_ranges(zxz, {0, -30, 0}));
  CHECK_FALSE(in_canonical_ranges(zxz, {0, 180, 90}));
}

TEST_CASE("euler: a matrix off the lattice is rejected with a reason", "[euler]") {
  const exact_matrix m{{{rational(3, 5), 0, rational(4, 5)}, {0, 1, 0}, {rational(-4, 5), 0, rational(3, 5)}}};
  CHECK_THROWS_WITH(to_canonical_angles(m, heading_attitude_bank()), Catch::Contains("multiple of 15"));
}
