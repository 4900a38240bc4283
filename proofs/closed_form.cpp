/// @file
/// Theorem closed-form: Ry(h) Rz(a) Rx(b) equals the stated matrix entry by entry.
#include "proof_support.hpp"

namespace rotproof {

GiNaC::matrix heading_attitude_bank_closed_form(const angle_symbols& sym) {
  const GiNaC::ex &ch = sym.cos[0], &sh = sym.sin[0];
  const GiNaC::ex &ca = sym.cos[1], &sa = sym.sin[1];
  const GiNaC::ex &cb = sym.cos[2], &sb = sym.sin[2];
  return GiNaC::matrix{{ch * ca, -ch * sa * cb + sh * sb, ch * sa * sb + sh * cb},
                       {sa, ca * cb, -ca * sb},
                       {-sh * ca, sh * sa * cb + ch * sb, -sh * sa * sb + ch * cb}};
}

certificate prove_closed_form(const proof_input& in) {
  certificate c;
  c.name = "closed-form";
  c.statement = in.conv.product_string() + " = " + canonical_string(in.closed_form, in.sym) +
                " for all real angles (c = cos, s = sin of " + in.conv.angle_names[0] + ", " +
                in.conv.angle_names[1] + ", " + in.conv.angle_names[2] + ")";
  c.method = "multiply the elementary rotations symbolically, expand, subtract the stated form, "
             "and reduce modulo c^2 + s^2 = 1; the identity holds exactly when the normal form is 0";
  c.steps.push_back({"product of the elementary rotations, expanded", canonical_string(in.product, in.sym)});
  const GiNaC::matrix residual = in.product.sub(in.closed_form);
  c.steps.push_back({"product minus stated closed form, normal form",
                     canonical_string(reduce_trig(residual, in.sym), in.sym)});
  if (vanishes_identically(residual, in.sym)) {
    c.outcome = verdict::proven;
  } else {
    refute_identity(c, residual, in, "product - closed form");
  }
  return c;
}

}  // namespace rotproof
