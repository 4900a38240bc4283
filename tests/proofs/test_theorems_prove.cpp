// Every theorem is proven for the genuine heading-attitude-bank input, deterministically.
#include <catch2/catch.hpp>

#include "theorem.hpp"

using namespace rotproof;

TEST_CASE("theorems: all eight are proven for heading-attitude-bank", "[proofs]") {
  const proof_input in = make_proof_input(heading_attitude_bank());
  REQUIRE(all_theorems().size() == 8);
  for (const theorem& t : all_theorems()) {
    const certificate c = t.prove(in);
    INFO(t.name << ": " << c.counterexample);
    CHECK(c.name == t.name);
    CHECK(c.outcome == verdict::proven);
    CHECK(c.counterexample.empty());
    CHECK_FALSE(c.steps.empty());
  }
}

TEST_CASE("theorems: certificates print identically every time", "[proofs]") {
  const proof_input a = make_proof_input(heading_attitude_bank());
  const proof_input b = make_proof_input(heading_attitude_bank());
  for (const theorem& t : all_theorems()) {
    const certificate x = t.prove(a);
    const certificate y = t.prove(b);
    REQUIRE(x.steps.size() == y.steps.size());
    for (std::size_t i = 0; i < x.steps.size(); ++i) CHECK(x.steps[i].result == y.steps[i].result);
  }
}

TEST_CASE("theorems: key intermediate results", "[proofs]") {
  const proof_input in = make_proof_input(heading_attitude_bank());
  const certificate s = prove_singularities(in);
  CHECK(s.steps[1].result == "8*ca^2");
  CHECK(s.steps[2].result == "32");
  CHECK(s.steps[3].result.rfind("8: ", 0) == 0);
  const certificate d = prove_unit_determinant(in);
  CHECK(d.steps.back().result == "0");
  CHECK(prove_grid(in).steps.size() == 64);
  CHECK(prove_encodings(in).steps.size() == 24);
  CHECK(find_theorem("gimbal-lock") != nullptr);
  CHECK(find_theorem("no-such-theorem") == nullptr);
}
