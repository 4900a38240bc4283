// Every theorem on the finer grids: all 24 conventions at step 45, a sample at steps 30 and 15,
// each with a wrong matrix that must be refuted at that step.
#include <catch2/catch.hpp>

#include "corruptions.hpp"

using namespace rotproof;
using namespace rotproof::test;

namespace {

// n^3 triples; off the two poles pairs of triples meet, at each pole n^2 triples give n orientations.
std::size_t expected_distinct(int step) {
  const std::size_t n = static_cast<std::size_t>(360 / step);
  return (n * n * n - 2 * n * n) / 2 + 2 * n;
}

void check_step(const convention& conv, int step) {
  const proof_input in = make_proof_input(conv, step);
  INFO(conv.full_id() << " step " << step);
  CHECK(in.table.orientations.size() == expected_distinct(step));
  CHECK(in.table.composition.empty());  // finer grids are not groups
  for (const theorem& t : all_theorems()) {
    const certificate c = t.prove(in);
    INFO(t.name << ": " << c.counterexample);
    CHECK(c.outcome == verdict::proven);
  }
  // A wrong matrix is refuted on this grid, with a counterexample on it.
  const certificate wrong = prove_grid(with_rotation(in, swap_entries(in.rotation, 0, 1, 1, 0)));
  CHECK(wrong.outcome == verdict::refuted);
  CHECK_FALSE(wrong.counterexample.empty());
}

}  // namespace

TEST_CASE("steps: all 24 conventions at step 45", "[proofs][steps]") {
  for (const convention& conv : all_conventions()) check_step(conv, 45);
}

TEST_CASE("steps: a sample of conventions at steps 30 and 15", "[proofs][steps]") {
  check_step(heading_attitude_bank(), 30);
  check_step(find_convention("zxz", true), 30);
  check_step(heading_attitude_bank(), 15);
  check_step(find_convention("ZYZ"), 15);
}
