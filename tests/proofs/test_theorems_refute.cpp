// Each theorem, fed a wrong input, says "refuted" and gives an exact counterexample.
#include <catch2/catch.hpp>

#include "corruptions.hpp"

#include <utility>

using namespace rotproof;
using namespace rotproof::test;

namespace {

const proof_input& genuine() {
  static const proof_input in = make_proof_input(heading_attitude_bank());
  return in;
}

void require_refuted(const certificate& c, const std::string& witness_part) {
  INFO(c.name << " counterexample: " << c.counterexample);
  CHECK(c.outcome == verdict::refuted);
  CHECK_THAT(c.counterexample, Catch::Contains(witness_part));
}

}  // namespace

TEST_CASE("refute closed-form: a sign flipped, two entries swapped", "[refute]") {
  proof_input in = genuine();
  in.closed_form = flip_sign(genuine().closed_form, 1, 0);  // -sa instead of sa
  require_refuted(prove_closed_form(in), "entry (1, 0)");
  in.closed_form = swap_entries(genuine().closed_form, 0, 1, 1, 0);
  require_refuted(prove_closed_form(in), "attitude = 90");
}

TEST_CASE("refute orthogonality: a sign flipped, two entries swapped", "[refute]") {
  require_refuted(prove_orthogonality(with_rotation(genuine(), flip_sign(genuine().rotation, 0, 1))), "R^T R - I");
  require_refuted(prove_orthogonality(with_rotation(genuine(), swap_entries(genuine().rotation, 0, 0, 0, 1))),
                  "heading = 0");
}

TEST_CASE("refute unit-determinant: a sign flipped, a reflection", "[refute]") {
  require_refuted(prove_unit_determinant(with_rotation(genuine(), flip_sign(genuine().rotation, 1, 1))),
                  "det R - 1 is -2");
  GiNaC::matrix reflected = genuine().rotation;
  for (unsigned i = 0; i < 3; ++i) reflected(i, 2) = -reflected(i, 2);
  require_refuted(prove_unit_determinant(with_rotation(genuine(), reflected)), "is -2, not 0");
}

TEST_CASE("refute grid: a sign flipped shows at an exact grid point", "[refute]") {
  const certificate c = prove_grid(with_rotation(genuine(), flip_sign(genuine().rotation, 2, 2)));
  require_refuted(c, "heading = 0, attitude = 0, bank = 0");
  CHECK_THAT(c.counterexample, Catch::Contains("det R = -1, not 1"));
  const certificate swapped = prove_grid(with_rotation(genuine(), swap_entries(genuine().rotation, 0, 0, 1, 0)));
  require_refuted(swapped, "not I");
}

TEST_CASE("refute twenty-four: a non-rotation, a lost angle", "[refute]") {
  require_refuted(prove_twenty_four(with_rotation(genuine(), flip_sign(genuine().rotation, 0, 0))),
                  "is not a signed permutation matrix of determinant +1");
  // Forgetting bank (as a buggy decoder might) reaches only some of the 24.
  const GiNaC::exmap no_bank{{genuine().sym.cos[2], 1}, {genuine().sym.sin[2], 0}};
  const GiNaC::matrix flat = GiNaC::ex_to<GiNaC::matrix>(genuine().rotation.subs(no_bank));
  require_refuted(prove_twenty_four(with_rotation(genuine(), flat)), "is reached by no grid combination");
}

// J^T J sums products of the partial derivatives of each entry, so it does not change when
// entries are permuted or negated: those corruptions keep the same singular set, and the
// theorem rightly stays proven for them. Wrong inputs that move the singular set:
TEST_CASE("refute singularities: a wrong sign inside one entry", "[refute]") {
  const angle_symbols& s = genuine().sym;
  GiNaC::matrix wrong = genuine().rotation;
  wrong(0, 1) = -s.cos[0] * s.sin[1] * s.cos[2] - s.sin[0] * s.sin[2];
  require_refuted(prove_singularities(with_rotation(genuine(), wrong)), "det(J^T J) - 8 cos^2(attitude)");
}

TEST_CASE("refute per convention: a sign flipped in one entry is refuted for all 24", "[refute][conventions]") {
  for (const convention& conv : all_conventions()) {
    const proof_input good = make_proof_input(conv);
    const proof_input bad = with_rotation(good, flip_sign(good.rotation, 2, 1));
    INFO(conv.id);
    CHECK(prove_orthogonality(bad).outcome == verdict::refuted);
    CHECK(prove_grid(bad).outcome == verdict::refuted);
    CHECK(prove_twenty_four(bad).outcome == verdict::refuted);
    proof_input wrong_form = good;
    wrong_form.closed_form = flip_sign(good.closed_form, 0, 0);
    CHECK(prove_closed_form(wrong_form).outcome == verdict::refuted);
  }
}

TEST_CASE("refute singularities: a proper Euler sequence (Y-Z-Y) locks at attitude 0, not 90", "[refute]") {
  convention yzy = heading_attitude_bank();
  yzy.sequence = {axis::y, axis::z, axis::y};
  const GiNaC::matrix wrong = rotation_matrix(yzy, genuine().sym);
  require_refuted(prove_singularities(with_rotation(genuine(), wrong)), "attitude = 0");
}

TEST_CASE("refute gimbal-lock: a wrong sign inside one entry", "[refute]") {
  const angle_symbols& s = genuine().sym;
  GiNaC::matrix wrong = genuine().rotation;
  // -ch*sa*cb + sh*sb written as -ch*sa*cb - sh*sb: at the pole it depends on heading - bank.
  wrong(0, 1) = -s.cos[0] * s.sin[1] * s.cos[2] - s.sin[0] * s.sin[2];
  require_refuted(prove_gimbal_lock(with_rotation(genuine(), wrong)), "R at attitude = 90 - R(heading + bank, 90, 0)");
}

TEST_CASE("refute encodings: a wrong quaternion, axis, angles or matrix", "[refute]") {
  proof_input in = genuine();
  in.table.orientations[5].q.x = -in.table.orientations[5].q.x;
  require_refuted(prove_encodings(in), "orientation 6: quaternion");

  in = genuine();
  in.table.orientations[1].q = quaternion{-in.table.orientations[1].q.w, -in.table.orientations[1].q.x,
                                          -in.table.orientations[1].q.y, -in.table.orientations[1].q.z};
  require_refuted(prove_encodings(in), "canonical sign");

  in = genuine();
  in.table.orientations[6].rotation.angle_degrees = 90;
  require_refuted(prove_encodings(in), "orientation 7: axis-angle");

  in = genuine();
  in.table.orientations[4].angles = {0, 90, 90};  // singular, but bank is not 0
  require_refuted(prove_encodings(in), "not canonical");

  in = genuine();
  in.table.orientations[13].matrix = transpose(in.table.orientations[13].matrix);
  require_refuted(prove_encodings(in), "orientation 14");
}

TEST_CASE("refute encodings: canonical angles of another orientation, on a finer grid", "[refute]") {
  // Not heading-attitude-bank, so the quaternion is judged by its matrix and the angles reach
  // their own check: read from the evaluated grid, they rebuild another matrix.
  const proof_input genuine_zyx = make_proof_input(find_convention("extrinsic-ZYX"), 45);
  REQUIRE(prove_encodings(genuine_zyx).outcome == verdict::proven);
  proof_input in = genuine_zyx;
  std::swap(in.table.orientations[2].angles, in.table.orientations[3].angles);
  const certificate refuted = prove_encodings(in);
  require_refuted(refuted, "orientation 3: angles");
  CHECK(refuted.counterexample.find(" give ") != std::string::npos);
}

TEST_CASE("refute group: a member replaced, a wrong label, a wrong composition entry", "[refute]") {
  proof_input in = genuine();
  // Orientation 7 replaced by a rotation that is not a quarter-turn orientation (30 degrees about z).
  in.quarter_turns.orientations[6].matrix = exact_matrix{{{cos_degrees(30), -sin_degrees(30), 0},
                                                          {sin_degrees(30), cos_degrees(30), 0},
                                                          {0, 0, 1}}};
  require_refuted(prove_group(in), "is not among them");

  in = genuine();
  in.quarter_turns.orientations[5].class_name = "face half-turn";
  require_refuted(prove_group(in), "#6 is labelled face half-turn but is a vertex third-turn");

  in = genuine();
  std::swap(in.quarter_turns.composition[1][2], in.quarter_turns.composition[1][3]);
  require_refuted(prove_group(in), "composition table disagrees");

  // The table of m[j] * m[i] instead of m[i] * m[j] (a transposed table): the group does not
  // commute, so the theorem's own products refute it.
  in = genuine();
  auto& table = in.quarter_turns.composition;
  for (std::size_t i = 0; i < table.size(); ++i)
    for (std::size_t j = i + 1; j < table.size(); ++j) std::swap(table[i][j], table[j][i]);
  require_refuted(prove_group(in), "composition table disagrees with the products: #");
}
