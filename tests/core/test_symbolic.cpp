// Tests of the symbolic matrix, trig normal form, canonical printing and exact conversion.
#include <catch2/catch.hpp>

#include "rotproof/symbolic.hpp"

using namespace rotproof;

TEST_CASE("symbolic: heading-attitude-bank is Ry * Rz * Rx", "[symbolic]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  CHECK(canonical_string(r(1, 0), sym) == "sa");
  CHECK(canonical_string(r(0, 1), sym) == "-ch*sa*cb + sh*sb");
  CHECK(canonical_string(r(2, 2), sym) == "-sh*sa*sb + ch*cb");
  CHECK(conv.product_string() == "Ry(heading) Rz(attitude) Rx(bank)");
  CHECK(conv.sequence_string() == "YZX");
}

TEST_CASE("symbolic: normal form modulo c^2 + s^2 = 1", "[symbolic]") {
  const angle_symbols sym = make_angle_symbols(heading_attitude_bank());
  const GiNaC::ex& s = sym.sin[0];
  const GiNaC::ex& c = sym.cos[0];
  CHECK(reduce_trig(GiNaC::pow(s, 2) + GiNaC::pow(c, 2) - 1, sym).is_zero());
  CHECK(canonical_string(reduce_trig(GiNaC::pow(s, 3), sym), sym) == "-ch^2*sh + sh");
  CHECK(canonical_string(reduce_trig(GiNaC::pow(s, 4) - 1, sym), sym) == "ch^4 - 2*ch^2");
  CHECK_FALSE(reduce_trig(GiNaC::pow(s, 2) + GiNaC::pow(c, 2), sym).is_zero());
}

TEST_CASE("symbolic: canonical printing does not depend on construction order", "[symbolic]") {
  const angle_symbols sym = make_angle_symbols(heading_attitude_bank());
  const GiNaC::ex a = sym.cos[0] * sym.sin[2] + 3 * sym.sin[1] - GiNaC::numeric(1, 2);
  const GiNaC::ex b = -GiNaC::numeric(1, 2) + 3 * sym.sin[1] + sym.sin[2] * sym.cos[0];
  CHECK(canonical_string(a, sym) == canonical_string(b, sym));
  CHECK(canonical_string(a, sym) == "ch*sb + 3*sa - 1/2");
}

TEST_CASE("symbolic: GiNaC values convert to exact and back", "[symbolic]") {
  const GiNaC::ex e = GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::sqrt(GiNaC::ex(3)) - GiNaC::sqrt(GiNaC::ex(6));
  CHECK(to_exact(e).is_zero());
  const exact x = cos_degrees(15);
  CHECK(to_exact(to_ex(x)) == x);
  CHECK(to_exact(GiNaC::pow(GiNaC::ex(2), GiNaC::numeric(-1, 2))).to_string() == "sqrt(2)/2");
  const GiNaC::symbol t("t");
  CHECK_THROWS_AS(to_exact(t + 1), std::invalid_argument);
}

TEST_CASE("symbolic: evaluation at exact angles", "[symbolic]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const exact_matrix m = evaluate(rotation_matrix(conv, sym), sym, {90, 0, 0});
  CHECK(to_string(m) == "[[0, 0, 1], [0, 1, 0], [-1, 0, 0]]");
  CHECK(determinant(evaluate(rotation_matrix(conv, sym), sym, {15, 45, 30})) == exact(1));
}
