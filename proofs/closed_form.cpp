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

namespace {

// Rodrigues' formula about a coordinate axis: I + s K + (1 - c) K^2, K = [e]_x.
GiNaC::matrix rodrigues(axis about, const GiNaC::ex& c, const GiNaC::ex& s) {
  GiNaC::matrix k(3, 3);
  const unsigned i = static_cast<unsigned>(about);
  const unsigned j = (i + 1) % 3;
  const unsigned l = (i + 2) % 3;
  k(l, j) = 1;   // e_i x e_j = e_l
  k(j, l) = -1;
  const GiNaC::matrix k2 = k.mul(k);
  GiNaC::matrix r = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3));
  return r.add(k.mul_scalar(s)).add(k2.mul_scalar(1 - c));
}

}  // namespace

GiNaC::matrix stated_closed_form(const convention& conv, const angle_symbols& sym) {
  GiNaC::matrix m;
  if (is_heading_attitude_bank_sequence(conv)) {
    m = heading_attitude_bank_closed_form(sym);
  } else {
    std::array<GiNaC::matrix, 3> f;
    for (int i = 0; i < 3; ++i) f[i] = rodrigues(conv.sequence[i], sym.cos[i], sym.sin[i]);
    m = compose(conv.kind, f[0], f[1], f[2], [](const GiNaC::matrix& a, const GiNaC::matrix& b) { return a.mul(b); });
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) m(i, j) = m(i, j).expand();
  }
  return conv.passive ? m.transpose() : m;
}

certificate prove_closed_form(const symbolic_input& in) {
  certificate c;
  c.name = "closed-form";
  c.statement = in.conv.product_string() + " = " + canonical_string(in.closed_form, in.sym) +
                " for all real angles (c = cos, s = sin of " + in.conv.angle_names[0] + ", " +
                in.conv.angle_names[1] + ", " + in.conv.angle_names[2] + ")";
  const bool stated = is_heading_attitude_bank_sequence(in.conv);
  c.method = std::string("multiply the elementary rotations symbolically, expand, subtract ") +
             (stated ? "the stated form" : "the product of Rodrigues' formula for each axis") +
             ", and reduce modulo c^2 + s^2 = 1; the identity holds exactly when the normal form is 0";
  c.steps.push_back({"product of the elementary rotations, expanded", canonical_string(in.product, in.sym)});
  const GiNaC::matrix residual = in.product.sub(in.closed_form);
  c.steps.push_back({"product minus stated closed form, normal form",
                     canonical_string(reduce_trig(residual, in.sym), in.sym)});
  settle_identity(c, residual, in, "product - closed form");
  return c;
}

}  // namespace rotproof
