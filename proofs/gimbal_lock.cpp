/// @file
/// Theorem gimbal-lock: at attitude = +90 the matrix depends only on heading + bank, at -90
/// only on heading - bank; so one of the two can be fixed (bank = 0) without losing orientations.
#include "proof_support.hpp"

namespace rotproof {
namespace {

// R at the pole minus R at the pole with (first, last) -> (first +- last, 0), the angle sum
// expanded by the addition formulas; zero exactly when only first +- last matters.
GiNaC::matrix pole_residual(const proof_input& in, int pole_sign) {
  const angle_symbols& s = in.sym;
  const GiNaC::exmap pole{{s.cos[1], 0}, {s.sin[1], pole_sign}};
  const GiNaC::matrix at_pole = GiNaC::ex_to<GiNaC::matrix>(in.rotation.subs(pole));
  const GiNaC::exmap last_zero{{s.cos[1], 0}, {s.sin[1], pole_sign}, {s.cos[2], 1}, {s.sin[2], 0}};
  const GiNaC::matrix folded = GiNaC::ex_to<GiNaC::matrix>(in.rotation.subs(last_zero));
  // cos(h +- b) = ch cb -+ sh sb, sin(h +- b) = sh cb +- ch sb (substituted simultaneously).
  const GiNaC::exmap sum{{s.cos[0], s.cos[0] * s.cos[2] - pole_sign * s.sin[0] * s.sin[2]},
                         {s.sin[0], s.sin[0] * s.cos[2] + pole_sign * s.cos[0] * s.sin[2]}};
  const GiNaC::matrix combined = GiNaC::ex_to<GiNaC::matrix>(folded.subs(sum));
  return at_pole.sub(combined);
}

}  // namespace

certificate prove_gimbal_lock(const proof_input& in) {
  const auto& n = in.conv.angle_names;
  certificate c;
  c.name = "gimbal-lock";
  c.statement = "R(" + n[0] + ", 90, " + n[2] + ") = R(" + n[0] + " + " + n[2] + ", 90, 0) and R(" + n[0] +
                ", -90, " + n[2] + ") = R(" + n[0] + " - " + n[2] + ", -90, 0) for all real " + n[0] +
                ", " + n[2] + ": at the poles only the sum (or difference) matters, which is why the "
                "canonical form sets " + n[2] + " = 0 there";
  c.method = "substitute cos = 0, sin = +-1 for " + n[1] + ", expand the angle-sum formulas, and reduce "
             "the difference modulo c^2 + s^2 = 1";
  c.outcome = verdict::proven;
  for (const int pole : {1, -1}) {
    const std::string label = n[1] + " = " + (pole > 0 ? "90" : "-90");
    const GiNaC::exmap at{{in.sym.cos[1], 0}, {in.sym.sin[1], pole}};
    c.steps.push_back({"R at " + label,
                       canonical_string(GiNaC::ex_to<GiNaC::matrix>(in.rotation.subs(at)), in.sym)});
    const GiNaC::matrix residual = pole_residual(in, pole);
    c.steps.push_back({"difference at " + label + ", normal form",
                       canonical_string(reduce_trig(residual, in.sym), in.sym)});
    if (c.outcome == verdict::proven && !vanishes_identically(residual, in.sym)) {
      refute_identity(c, residual, in, "the difference at " + label, std::make_pair(1, pole * 90));
    }
  }
  return c;
}

}  // namespace rotproof
