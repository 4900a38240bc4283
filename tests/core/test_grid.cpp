// Tests of grid enumeration, exact evaluation and grouping.
#include <catch2/catch.hpp>

#include "rotproof/grid.hpp"

using namespace rotproof;

TEST_CASE("grid: triples in lexicographic order", "[grid]") {
  const auto t = grid_triples(90);
  REQUIRE(t.size() == 64);
  CHECK(t.front() == std::array<int, 3>{0, 0, 0});
  CHECK(t[1] == std::array<int, 3>{0, 0, 90});
  CHECK(t.back() == std::array<int, 3>{270, 270, 270});
  CHECK(grid_triples(30).size() == 1728);
  CHECK_THROWS_AS(grid_triples(7), std::invalid_argument);
  CHECK_THROWS_AS(grid_triples(0), std::invalid_argument);
  CHECK_THROWS_AS(grid_triples(20), std::invalid_argument);  // divides 360 but not a multiple of 15
}

TEST_CASE("grid: 64 exact matrices group into 24 classes of sizes 2 and 4", "[grid]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const auto classes = distinct_matrices(evaluate_grid(rotation_matrix(conv, sym), sym, 90));
  REQUIRE(classes.size() == 24);
  int twos = 0, fours = 0;
  for (const auto& c : classes) {
    if (c.triples.size() == 2) ++twos;
    if (c.triples.size() == 4) ++fours;
    CHECK(std::is_sorted(c.triples.begin(), c.triples.end()));
  }
  CHECK(twos == 16);  // (h, a, b) and (h + 180, 180 - a, b + 180)
  CHECK(fours == 8);  // singular: only h +- b matters
  CHECK(classes.front().triples == std::vector<std::array<int, 3>>{{0, 0, 0}, {180, 180, 180}});
}
