// Every theorem on the finer grids: all 24 conventions at step 45, a sample at steps 30 and 15,
// each with a wrong matrix that must be refuted at that step.
#include <catch2/catch.hpp>

#include "corruptions.hpp"

using namespace rotproof;
using namespace rotproof::test;

namespace {

// n^3 triples. At each singular middle angle on the grid n^2 triples give n orientations; off
// the poles the triples meet in pairs, (a, b, c) ~ (a + 180, 180 - b, c + 180) (proper Euler:
// -b), when the grid contains the half turn.
std::size_t expected_distinct(const convention& conv, int step) {
  const std::size_t n = static_cast<std::size_t>(360 / step);
  std::size_t poles = 0;
  for (const int pole : conv.is_proper_euler() ? std::array<int, 2>{0, 180} : std::array<int, 2>{90, 270})
    poles += pole % step == 0 ? 1 : 0;
  const std::size_t paired = 180 % step == 0 ? 2 : 1;
  return (n * n * n - poles * n * n) / paired + poles * n;
}

void check_step(const convention& conv, int step) {
  const proof_input in = make_proof_input(conv, step);
  INFO(conv.full_id() << " step " << step);
  CHECK(in.table.orientations.size() == expected_distinct(conv, step));
  CHECK(in.table.composition.empty() == (step != 90));  // only the quarter-turn grid is a group
  for (const theorem& t : all_theorems()) {
    const certificate c = t.prove(in);
    INFO(t.name << ": " << c.counterexample);
    CHECK(c.outcome == verdict::proven);
  }
  // A wrong matrix is refuted on this grid, with a counterexample on it.
  // (A swap of two off-diagonal entries can stay invisible on the coarsest grids, where they
  // vanish at every point; a flipped diagonal entry shows at the identity on every grid.)
  const certificate wrong = prove_grid(with_rotation(in, flip_sign(in.rotation, 0, 0)));
  CHECK(wrong.outcome == verdict::refuted);
  CHECK_FALSE(wrong.counterexample.empty());
}

}  // namespace

TEST_CASE("steps: all 24 conventions at step 45", "[proofs][steps]") {
  for (const convention& conv : all_conventions()) check_step(conv, 45);
}

TEST_CASE("steps: all 24 conventions, active and passive, on the coarse grids 60, 120, 180, 360", "[proofs][steps]") {
  for (const convention& base : all_conventions())
    for (const bool passive : {false, true})
      for (const int step : {60, 120, 180, 360}) check_step(find_convention(base.id, passive), step);
}

TEST_CASE("steps: a sample of conventions at steps 30 and 15", "[proofs][steps]") {
  check_step(heading_attitude_bank(), 30);
  check_step(find_convention("zxz", true), 30);
  check_step(heading_attitude_bank(), 15);
  check_step(find_convention("ZYZ"), 15);
}
