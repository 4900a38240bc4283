// Tests of the orientation table: order, canonical forms, singular flags, combinations.
#include <catch2/catch.hpp>

#include "rotproof/table_builder.hpp"

#include <set>

using namespace rotproof;

TEST_CASE("table: the 24 orientations in the documented order", "[table]") {
  const orientation_table t = build_orientation_table(heading_attitude_bank());
  REQUIRE(t.orientations.size() == 24);
  CHECK(t.combinations == 64);
  CHECK(t.sequence == "YZX");
  CHECK(t.frame == "intrinsic");
  const std::array<std::array<int, 2>, 6> attitude_bank{{{0, 0}, {90, 0}, {-90, 0}, {0, 90}, {0, 180}, {0, -90}}};
  const std::array<int, 4> headings{0, 90, 180, -90};
  for (std::size_t g = 0; g < 6; ++g) {
    for (std::size_t h = 0; h < 4; ++h) {
      const orientation& o = t.orientations[g * 4 + h];
      INFO("index " << o.index);
      CHECK(o.index == static_cast<int>(g * 4 + h + 1));
      CHECK(o.angles == std::array<int, 3>{headings[h], attitude_bank[g][0], attitude_bank[g][1]});
    }
  }
}

TEST_CASE("table: singular flags, combinations and canonical encodings", "[table]") {
  const orientation_table t = build_orientation_table(heading_attitude_bank());
  int singular = 0;
  std::set<std::array<int, 3>> all;
  for (const orientation& o : t.orientations) {
    INFO("index " << o.index);
    CHECK(o.singular == (o.angles[1] == 90 || o.angles[1] == -90));
    CHECK(o.combinations.size() == (o.singular ? 4u : 2u));
    if (o.singular) ++singular;
    all.insert(o.combinations.begin(), o.combinations.end());
    CHECK(canonical_sign(o.q) == o.q);
    CHECK(to_matrix(o.q) == o.matrix);
    CHECK(to_matrix(o.rotation) == o.matrix);
  }
  CHECK(singular == 8);
  CHECK(all.size() == 64);
  const orientation& six = t.orientations[5];  // heading 90, attitude 90
  CHECK(six.q == quaternion{rational(1, 2), rational(1, 2), rational(1, 2), rational(1, 2)});
  CHECK(six.rotation.angle_degrees == 120);
  CHECK(to_string(six.rotation.axis) == "(sqrt(3)/3, sqrt(3)/3, sqrt(3)/3)");
  CHECK(t.orientations[2].q == quaternion{0, 0, 1, 0});  // heading 180: half turn about y
}

TEST_CASE("table: finer grids count their distinct orientations; no group there", "[table]") {
  const orientation_table t45 = build_orientation_table(heading_attitude_bank(), 45);
  CHECK(t45.combinations == 512);
  // 8 x 8 x 8 triples: pairs (h, a, b) ~ (h + 180, 180 - a, b + 180) off the poles, and at
  // each of the 2 poles 8 x 8 triples collapse to 8 orientations.
  CHECK(t45.orientations.size() == (512 - 2 * 64) / 2 + 2 * 8);
  CHECK(t45.composition.empty());
  CHECK(t45.classes.empty());
  int singular = 0;
  for (const orientation& o : t45.orientations) {
    singular += o.singular ? 1 : 0;
    INFO(o.index);
    CHECK(to_matrix(o.q) == o.matrix);
    CHECK(to_matrix(o.rotation) == o.matrix);
  }
  CHECK(singular == 16);
  CHECK_THROWS_AS(build_orientation_table(heading_attitude_bank(), 7), std::invalid_argument);
}
