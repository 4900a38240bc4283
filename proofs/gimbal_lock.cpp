/// @file
/// Theorem gimbal-lock: at each singular value of the middle angle the matrix depends only on
/// first + third or first - third (which one is derived per convention and pole), so the
/// canonical form can set the third angle to 0 there without losing orientations.
#include "proof_support.hpp"

namespace rotproof {

// R at the pole minus R at the pole with (first, third) -> (first + sign * third, 0), the
// angle sum expanded by the addition formulas; zero exactly when only that combination matters.
GiNaC::matrix pole_residual(const symbolic_input& in, int pole_degrees, int sign) {
  const angle_symbols& s = in.sym;
  GiNaC::exmap pole{{s.cos[1], to_ex(cos_degrees(pole_degrees))}, {s.sin[1], to_ex(sin_degrees(pole_degrees))}};
  const GiNaC::matrix at_pole = GiNaC::ex_to<GiNaC::matrix>(in.rotation.subs(pole));
  GiNaC::exmap third_zero = pole;
  third_zero[s.cos[2]] = 1;
  third_zero[s.sin[2]] = 0;
  const GiNaC::matrix folded = GiNaC::ex_to<GiNaC::matrix>(in.rotation.subs(third_zero));
  // cos(a + sign c) = ca cc - sign sa sc, sin(a + sign c) = sa cc + sign ca sc (simultaneous).
  const GiNaC::exmap sum{{s.cos[0], s.cos[0] * s.cos[2] - sign * s.sin[0] * s.sin[2]},
                         {s.sin[0], s.sin[0] * s.cos[2] + sign * s.cos[0] * s.sin[2]}};
  return at_pole.sub(GiNaC::ex_to<GiNaC::matrix>(folded.subs(sum)));
}

int surviving_sign(const symbolic_input& in, int pole_degrees) {
  for (const int sign : {1, -1})
    if (vanishes_identically(pole_residual(in, pole_degrees, sign), in.sym)) return sign;
  return 0;
}

certificate prove_gimbal_lock(const symbolic_input& in) {
  const auto& n = in.conv.angle_names;
  const std::array<int, 2> poles = in.conv.is_proper_euler() ? std::array<int, 2>{0, 180} : std::array<int, 2>{90, -90};
  certificate c;
  c.name = "gimbal-lock";
  c.statement = "at " + n[1] + " = " + std::to_string(poles[0]) + " and at " + n[1] + " = " + std::to_string(poles[1]) +
                ", R depends on " + n[0] + " and " + n[2] + " only through " + n[0] + " + " + n[2] + " or " + n[0] +
                " - " + n[2] + ": R(" + n[0] + ", pole, " + n[2] + ") = R(" + n[0] + " +- " + n[2] +
                ", pole, 0) for all real angles, which is why the canonical form sets " + n[2] + " = 0 there";
  c.method = "substitute the pole's exact cosine and sine for " + n[1] + ", expand the angle-sum formulas for "
             "each sign, and reduce the difference modulo c^2 + s^2 = 1; the sign whose difference vanishes "
             "is the combination that survives";
  c.outcome = verdict::proven;
  for (const int pole : poles) {
    const std::string label = n[1] + " = " + std::to_string(pole);
    const GiNaC::exmap at{{in.sym.cos[1], to_ex(cos_degrees(pole))}, {in.sym.sin[1], to_ex(sin_degrees(pole))}};
    c.steps.push_back({"R at " + label, canonical_string(GiNaC::ex_to<GiNaC::matrix>(in.rotation.subs(at)), in.sym)});
    const int survivor = surviving_sign(in, pole);
    if (survivor != 0) {
      const std::string combination = n[0] + (survivor > 0 ? " + " : " - ") + n[2];
      c.steps.push_back({"R(" + n[0] + ", " + std::to_string(pole) + ", " + n[2] + ") - R(" + combination + ", " +
                             std::to_string(pole) + ", 0), normal form",
                         "[[0, 0, 0], [0, 0, 0], [0, 0, 0]]: only " + combination + " survives"});
    } else if (c.outcome == verdict::proven) {
      c.steps.push_back({"at " + label + ", neither " + n[0] + " + " + n[2] + " nor " + n[0] + " - " + n[2] + " fits",
                         canonical_string(reduce_trig(pole_residual(in, pole, 1), in.sym), in.sym)});
      refute_identity(c, pole_residual(in, pole, 1), in, "R at " + label + " - R(" + n[0] + " + " + n[2] + ", " +
                                                         std::to_string(pole) + ", 0)",
                      std::make_pair(1, pole));
    }
  }
  return c;
}

}  // namespace rotproof
