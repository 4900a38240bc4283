/// @file
/// Theorem orthogonality: R^T R = I for all real angles.
#include "proof_support.hpp"

namespace rotproof {

certificate prove_orthogonality(const symbolic_input& in) {
  certificate c;
  c.name = "orthogonality";
  c.statement = "R^T R = I for all real " + in.conv.angle_names[0] + ", " + in.conv.angle_names[1] +
                ", " + in.conv.angle_names[2];
  c.method = "expand R^T R - I as polynomials in the cosines and sines and reduce modulo "
             "c^2 + s^2 = 1 for each angle; the normal form is 0 exactly when the identity holds";
  const GiNaC::matrix gram = in.rotation.transpose().mul(in.rotation);
  c.steps.push_back({"R^T R, expanded", canonical_string(gram, in.sym)});
  const GiNaC::matrix residual = gram.sub(GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3)));
  c.steps.push_back({"R^T R - I, normal form", canonical_string(reduce_trig(residual, in.sym), in.sym)});
  settle_identity(c, residual, in, "R^T R - I");
  return c;
}

}  // namespace rotproof
