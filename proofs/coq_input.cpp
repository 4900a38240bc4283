/// @file
/// Extraction of the Coq script's data, and the ideal-membership certificates: each identity
/// p = d modulo s_i^2 + c_i^2 = 1 is divided by those relations so that Coq only checks.
#include "coq_input.hpp"

#include "proof_support.hpp"

#include <stdexcept>

namespace rotproof {
namespace {

// The symbols renamed to c1, s1, ..., s3 (angles in application order), so that the Coq text
// reads the same whatever a convention's letters are.
struct numbering {
  angle_symbols numbered;
  GiNaC::exmap rename;
};

numbering make_numbering(const angle_symbols& sym) {
  numbering n;
  for (int i = 0; i < 3; ++i) {
    n.numbered.cos[i] = GiNaC::realsymbol("c" + std::to_string(i + 1));
    n.numbered.sin[i] = GiNaC::realsymbol("s" + std::to_string(i + 1));
    n.rename[sym.cos[i]] = n.numbered.cos[i];
    n.rename[sym.sin[i]] = n.numbered.sin[i];
  }
  return n;
}

// Cofactors q_i with p - d = sum q_i (s_i^2 + c_i^2 - 1): divide by each relation in turn as
// a polynomial in s_i (monic of degree 2, so the division is exact over the other symbols);
// what remains is the normal form of reduce_trig, which must be 0.
coq_cofactors certify(const GiNaC::ex& p, const GiNaC::ex& d, const angle_symbols& sym, const std::string& what) {
  coq_cofactors out;
  GiNaC::ex rest = (p - d).expand();
  for (int i = 0; i < 3; ++i) {
    const GiNaC::ex relation = GiNaC::pow(sym.sin[i], 2) + GiNaC::pow(sym.cos[i], 2) - 1;
    const GiNaC::ex q = GiNaC::quo(rest, relation, sym.sin[i]).expand();
    rest = GiNaC::rem(rest, relation, sym.sin[i]).expand();
    out.q[i] = canonical_string(q, sym);
  }
  if (!rest.is_zero())
    throw std::logic_error("make_coq_input(): " + what + " does not hold: the remainder is " +
                           canonical_string(rest, sym));
  return out;
}

}  // namespace

coq_input make_coq_input(const proof_input& in, const std::vector<std::string>& theorems) {
  coq_input out;
  out.conv = in.conv;
  out.step = in.step;
  out.table = in.table;
  out.theorems = theorems;

  const numbering n = make_numbering(in.sym);
  const angle_symbols& sym = n.numbered;
  const GiNaC::matrix closed = GiNaC::ex_to<GiNaC::matrix>(in.closed_form.subs(n.rename));
  const GiNaC::matrix product = GiNaC::ex_to<GiNaC::matrix>(in.product.subs(n.rename));
  const GiNaC::matrix gram = closed.transpose().mul(closed);
  const std::string cell[3] = {"1", "2", "3"};
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) {
      const std::string at = "(" + cell[i] + ", " + cell[j] + ")";
      out.closed_form[i][j] = canonical_string(closed(i, j), sym);
      out.closed_form_certificate[i][j] = certify(product(i, j), closed(i, j), sym, "closed form entry " + at);
      out.orthogonality_certificate[i][j] =
          certify(gram(i, j), i == j ? GiNaC::ex(1) : GiNaC::ex(0), sym, "R^T R = I entry " + at);
    }
  }
  out.determinant_certificate = certify(closed.determinant(), 1, sym, "det R = 1");

  out.poles = in.conv.is_proper_euler() ? std::array<int, 2>{0, 180} : std::array<int, 2>{90, -90};
  for (int k = 0; k < 2; ++k) {
    out.pole_signs[k] = surviving_sign(in, out.poles[k]);
    if (out.pole_signs[k] == 0)
      throw std::logic_error("make_coq_input(): no gimbal lock at " + std::to_string(out.poles[k]) + " degrees");
  }
  return out;
}

}  // namespace rotproof
