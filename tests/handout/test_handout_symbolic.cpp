/// @file
/// The handout's symbolic matrix (its own expansion, printed on page 1) against the core's
/// GiNaC matrix, for all 24 conventions, active and passive, evaluated at angles of no pattern.
#include "report/handout_content.hpp"
#include "rotproof/symbolic.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotproof;

namespace {

double evaluate(const symbolic_entry& entry, const std::array<double, 3>& a) {
  double sum = 0;
  for (const symbolic_term& t : entry) {
    double product = t.sign;
    for (const symbolic_factor& f : t.factors) product *= f.is_sin ? std::sin(a[static_cast<std::size_t>(f.angle)]) : std::cos(a[static_cast<std::size_t>(f.angle)]);
    sum += product;
  }
  return sum;
}

}  // namespace

TEST_CASE("the handout's symbolic matrix is the core's, for every convention and frame", "[handout]") {
  const std::array<double, 3> a{0.3, -1.1, 2.0};
  for (bool passive : {false, true}) {
    for (convention c : all_conventions()) {
      c.passive = passive;
      INFO(c.full_id());
      const symbolic_matrix handout = symbolic_rotation(c);
      const angle_symbols sym = make_angle_symbols(c);
      GiNaC::exmap values;
      for (std::size_t i = 0; i < 3; ++i) {
        values[sym.cos[i]] = GiNaC::numeric(std::cos(a[i]));
        values[sym.sin[i]] = GiNaC::numeric(std::sin(a[i]));
      }
      const GiNaC::matrix core = rotation_matrix(c, sym);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned k = 0; k < 3; ++k) {
          const double expected = GiNaC::ex_to<GiNaC::numeric>(core(r, k).subs(values).evalf()).to_double();
          CHECK(evaluate(handout[r][k], a) == Approx(expected).margin(1e-12));
        }
    }
  }
}
