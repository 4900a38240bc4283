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

TEST_CASE("euler: picking canonical angles among a class's triples agrees with decoding, all 48, steps 15 and 120", "[euler]") {
  // The table picks canonical angles among the triples that reach a matrix; the decoder reads
  // them from the matrix. Two methods, one answer: on the step-15 grid every class has its
  // canonical triple, on the step-120 grid (no mirror triples) some classes lack it and the
  // table decodes those.
  for (const int step : {15, 120}) {
    std::size_t picked = 0;
    std::size_t lacking = 0;
    for (const convention& conv : every_convention()) {
      const angle_symbols sym = make_angle_symbols(conv);
      const std::vector<grid_point> grid = evaluate_grid(rotation_matrix(conv, sym), sym, step);
      for (const matrix_class& c : distinct_matrices(grid)) {
        const std::optional<std::array<int, 3>> among = canonical_among(c.triples, conv);
        if (!among) {
          ++lacking;
          continue;
        }
        ++picked;
        if (*among != to_canonical_angles(*c.matrix, conv)) FAIL(conv.full_id() << " step " << step << ": " << to_string(*c.matrix));
      }
    }
    INFO("step " << step);
    CHECK(picked > 0);
    if (step == 15) CHECK(lacking == 0);
    if (step == 120) CHECK(lacking > 0);
  }
}

TEST_CASE("euler: picking canonical angles refuses none and several", "[euler]") {
  const convention& tb = heading_attitude_bank();
  // (0, 120, 0) is outside [-90, 90] whichever turn; (30, 60, 90) and (30, 60, -270) are one
  // triple; two different in-range triples cannot reach one matrix.
  CHECK_FALSE(canonical_among({{0, 120, 0}}, tb).has_value());
  CHECK_FALSE(canonical_among({}, tb).has_value());
  CHECK(canonical_among({{0, 120, 0}, {390, 60, 90}}, tb) == std::array<int, 3>{30, 60, 90});
  CHECK(canonical_among({{180, 300, 270}}, tb) == std::array<int, 3>{180, -60, -90});
  CHECK_FALSE(canonical_among({{30, 60, 90}, {30, 60, 60}}, tb).has_value());
  // At a singular middle angle only the triple with third angle 0 is canonical.
  CHECK(canonical_among({{60, 90, 30}, {90, 90, 0}}, tb) == std::array<int, 3>{90, 90, 0});
}
