// Every theorem is proven for the genuine heading-attitude-bank input, deterministically.
#include <catch2/catch.hpp>

#include "theorem.hpp"

using namespace rotproof;

TEST_CASE("theorems: all nine are proven for heading-attitude-bank", "[proofs]") {
  const proof_input in = make_proof_input(heading_attitude_bank());
  REQUIRE(all_theorems().size() == 9);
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

TEST_CASE("theorems: every theorem holds for all 24 conventions, active and passive", "[proofs][conventions]") {
  for (const convention& base : all_conventions()) {
    for (const bool passive : {false, true}) {
      const proof_input in = make_proof_input(find_convention(base.id, passive));
      for (const theorem& t : all_theorems()) {
        const certificate c = t.prove(in);
        INFO(in.conv.full_id() << " " << t.name << ": " << c.counterexample);
        CHECK(c.outcome == verdict::proven);
      }
    }
  }
}

TEST_CASE("theorems: the surviving combination at the poles is derived per convention", "[proofs][conventions]") {
  const certificate baker = prove_gimbal_lock(make_proof_input(heading_attitude_bank()));
  CHECK(baker.steps[1].result.find("only heading + bank survives") != std::string::npos);
  CHECK(baker.steps[3].result.find("only heading - bank survives") != std::string::npos);
  const certificate zxz = prove_gimbal_lock(make_proof_input(find_convention("ZXZ")));
  CHECK(zxz.steps[0].description == "R at beta = 0");
  CHECK(zxz.steps[1].result.find("only alpha + gamma survives") != std::string::npos);
  CHECK(zxz.steps[3].result.find("only alpha - gamma survives") != std::string::npos);
  const certificate s = prove_singularities(make_proof_input(find_convention("zyz")));
  CHECK(s.steps[1].result == "-8*c2^2 + 8");  // 8 sin^2(beta), reduced
}

namespace {

bool same_certificate(const certificate& x, const certificate& y) {
  if (x.name != y.name || x.statement != y.statement || x.method != y.method || x.outcome != y.outcome ||
      x.counterexample != y.counterexample || x.steps.size() != y.steps.size())
    return false;
  for (std::size_t i = 0; i < x.steps.size(); ++i)
    if (x.steps[i].description != y.steps[i].description || x.steps[i].result != y.steps[i].result) return false;
  return true;
}

}  // namespace

TEST_CASE("theorems: proven while the tables are built, each certificate is the one proven on its own", "[proofs]") {
  for (const char* name : {"heading-attitude-bank", "extrinsic-XYX", "ZXZ"}) {
    for (const int step : {90, 45}) {
      INFO(name << " step " << step);
      const convention conv = find_convention(name);
      std::vector<const theorem*> chosen;
      for (const theorem& t : all_theorems()) chosen.push_back(&t);
      const proven_input together = prove_on_genuine_input(conv, step, chosen);
      const proof_input alone = make_proof_input(conv, step);
      REQUIRE(together.certificates.size() == chosen.size());
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        INFO(chosen[k]->name);
        CHECK(together.certificates[k].outcome == verdict::proven);
        CHECK(same_certificate(together.certificates[k], chosen[k]->prove(alone)));
      }
      CHECK(together.input.table.orientations.size() == alone.table.orientations.size());
      CHECK(together.input.quarter_turns.orientations.size() == 24);
      CHECK(together.input.quarter_turns.composition == alone.quarter_turns.composition);
      // The comparison can fail: another theorem's certificate differs.
      CHECK_FALSE(same_certificate(together.certificates[0], chosen[1]->prove(alone)));
    }
  }
  // One theorem chosen, early or late: its certificate alone.
  for (const char* only : {"orthogonality", "encodings"}) {
    const proven_input one = prove_on_genuine_input(heading_attitude_bank(), 90, {find_theorem(only)});
    REQUIRE(one.certificates.size() == 1);
    CHECK(one.certificates[0].name == only);
    CHECK(one.certificates[0].outcome == verdict::proven);
  }
}

TEST_CASE("theorems: those proven before the tables exist see no tables", "[proofs]") {
  // An early theorem takes a symbolic_input, which has no tables (the compiler keeps it from
  // reading them): on that part alone it gives the certificate it gives on the whole input.
  const proof_input whole = make_proof_input(find_convention("YXY"), 45);
  const symbolic_input& without_tables = whole;
  std::vector<std::string> early;
  for (const theorem& t : all_theorems()) {
    INFO(t.name);
    if (!t.before_tables()) {
      // A late one cannot be run early.
      CHECK_THROWS_AS(t.prove_early(without_tables), std::logic_error);
      continue;
    }
    early.push_back(t.name);
    CHECK(same_certificate(t.prove_early(without_tables), t.prove(whole)));
  }
  // The symbolic ones, the ones that would otherwise leave the cores idle beside the table.
  CHECK(early == std::vector<std::string>{"closed-form", "orthogonality", "unit-determinant", "singularities", "gimbal-lock"});
}
