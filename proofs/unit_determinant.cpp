/// @file
/// Theorem unit-determinant: det R = 1 for all real angles.
#include "proof_support.hpp"

namespace rotproof {

certificate prove_unit_determinant(const symbolic_input& in) {
  certificate c;
  c.name = "unit-determinant";
  c.statement = "det R = 1 for all real " + in.conv.angle_names[0] + ", " + in.conv.angle_names[1] +
                ", " + in.conv.angle_names[2];
  c.method = "expand det R - 1 and reduce modulo c^2 + s^2 = 1 for each angle";
  const GiNaC::ex det = in.rotation.determinant().expand();
  c.steps.push_back({"det R, expanded", canonical_string(det, in.sym)});
  const GiNaC::matrix residual{{det - 1}};
  c.steps.push_back({"det R - 1, normal form", canonical_string(reduce_trig(det - 1, in.sym), in.sym)});
  settle_identity(c, residual, in, "det R - 1");
  return c;
}

}  // namespace rotproof
