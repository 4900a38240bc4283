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

// sqrt 2, sqrt 3 and sqrt(2 + sqrt 2) as symbols (named as Coq writes them, so that
// canonical_string prints Coq text).
struct radicals {
  angle_symbols sym;  // cos[0] = sqrt 2, cos[1] = sqrt 3, cos[2] = sqrt(2 + sqrt 2); the rest unused
};

const radicals& radical_symbols() {
  static const radicals r = [] {
    radicals out;
    out.sym.cos[0] = GiNaC::realsymbol("sqrt(2)");
    out.sym.cos[1] = GiNaC::realsymbol("sqrt(3)");
    out.sym.cos[2] = GiNaC::realsymbol("sqrt(2 + sqrt(2))");
    for (int i = 0; i < 3; ++i) out.sym.sin[i] = GiNaC::realsymbol("rp_unused_s" + std::to_string(i + 1));
    return out;
  }();
  return r;
}

// An exact value as a polynomial in the radical symbols, term by term from its basis (sqrt 6
// is sqrt 2 sqrt 3); a radicand outside 1, 2, 3, 6 has no symbol, and no certificate here.
GiNaC::ex radical_polynomial(const exact& value) {
  const radicals& r = radical_symbols();
  const GiNaC::ex r2 = r.sym.cos[0], r3 = r.sym.cos[1], nested = r.sym.cos[2];
  GiNaC::ex sum = 0;
  for (const auto& [basis, coefficient] : value.terms()) {
    GiNaC::ex term = GiNaC::numeric(cln::cl_N(coefficient));
    switch (basis.radicand) {
      case 1: break;
      case 2: term *= r2; break;
      case 3: term *= r3; break;
      case 6: term *= r2 * r3; break;
      default:
        throw std::invalid_argument("make_coq_input(): " + value.to_string() + ": sqrt(" +
                                    std::to_string(basis.radicand) + ") is not among the certified radicals");
    }
    if (basis.nested) term *= nested;
    sum += term;
  }
  return sum.expand();
}

// Cofactors of p - d modulo sqrt(2 + sqrt 2)^2 = 2 + sqrt 2, then sqrt(2)^2 = 2 and sqrt(3)^2 = 3
// (each relation monic in its radical, so the division is exact; the nested radical first,
// since its relation brings in sqrt 2); the remainder must be 0.
coq_radical_cofactors certify_radicals(const GiNaC::ex& p, const GiNaC::ex& d, const std::string& what) {
  const radicals& r = radical_symbols();
  coq_radical_cofactors out;
  GiNaC::ex rest = (p - d).expand();
  const GiNaC::ex r2 = r.sym.cos[0], r3 = r.sym.cos[1], nested = r.sym.cos[2];
  const GiNaC::ex nested_relation = GiNaC::pow(nested, 2) - (2 + r2);
  const GiNaC::ex qr = GiNaC::quo(rest, nested_relation, nested).expand();
  rest = GiNaC::rem(rest, nested_relation, nested).expand();
  const GiNaC::ex q2 = GiNaC::quo(rest, GiNaC::pow(r2, 2) - 2, r2).expand();
  rest = GiNaC::rem(rest, GiNaC::pow(r2, 2) - 2, r2).expand();
  const GiNaC::ex q3 = GiNaC::quo(rest, GiNaC::pow(r3, 2) - 3, r3).expand();
  rest = GiNaC::rem(rest, GiNaC::pow(r3, 2) - 3, r3).expand();
  if (!rest.is_zero())
    throw std::logic_error("make_coq_input(): " + what + " does not hold: the remainder is " +
                           canonical_string(rest, r.sym));
  out.qr = canonical_string(qr, r.sym);
  out.q2 = canonical_string(q2, r.sym);
  out.q3 = canonical_string(q3, r.sym);
  return out;
}

// The quaternion's rotation matrix and Rodrigues' formula, as Coq's qmat and rodrigues
// define them, over the radical polynomials.
GiNaC::matrix quaternion_matrix(const std::array<GiNaC::ex, 4>& q) {
  const GiNaC::ex &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  return GiNaC::matrix{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                       {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                       {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
}

GiNaC::matrix rodrigues_matrix(const std::array<GiNaC::ex, 3>& n, const GiNaC::ex& c, const GiNaC::ex& s) {
  const GiNaC::matrix k{{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
  const GiNaC::matrix id = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3));
  return id.add(k.mul_scalar(s)).add(k.mul(k).mul_scalar(1 - c));
}

// axis_angle: certify the axis-angle pair too (on the quarter-turn lattice only, step 90).
coq_encoding encode(const orientation& o, bool axis_angle) {
  const std::string label = "orientation " + std::to_string(o.index);
  if (axis_angle && (!(o.rotation.root == exact(1)) || !o.rotation.angle_known))
    throw std::logic_error("make_coq_input(): " + label + ": the axis or the angle is off the quarter-turn lattice");
  coq_encoding e;
  e.axis_angle = axis_angle;
  const std::array<exact, 4> q{o.q.w, o.q.x, o.q.y, o.q.z};
  std::array<GiNaC::ex, 4> qe;
  for (int i = 0; i < 4; ++i) {
    e.quaternion[i] = q[i].to_string();
    qe[i] = radical_polynomial(q[i]);
  }
  const GiNaC::matrix by_q = quaternion_matrix(qe);
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) {
      const std::string at = " entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")";
      e.quaternion_certificate[i][j] =
          certify_radicals(by_q(i, j), radical_polynomial(o.matrix[i][j]), label + " quaternion" + at);
    }
  }
  if (!axis_angle) return e;
  std::array<GiNaC::ex, 3> n;
  for (int i = 0; i < 3; ++i) {
    e.axis[i] = o.rotation.axis[i].to_string();
    n[i] = radical_polynomial(o.rotation.axis[i]);
  }
  e.angle_degrees = o.rotation.angle_degrees;
  const GiNaC::matrix by_aa = rodrigues_matrix(n, radical_polynomial(cos_degrees(e.angle_degrees)),
                                               radical_polynomial(sin_degrees(e.angle_degrees)));
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) {
      const std::string at = " entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")";
      e.axis_angle_certificate[i][j] =
          certify_radicals(by_aa(i, j), radical_polynomial(o.matrix[i][j]), label + " axis-angle" + at);
    }
  }
  return e;
}

// The singularities theorem's polynomials and certificates, from the closed form C.
coq_singularities singularity_data(const GiNaC::matrix& closed, const angle_symbols& sym, bool proper) {
  coq_singularities out;
  out.sine = proper;
  std::array<GiNaC::matrix, 3> column{GiNaC::matrix(3, 3), GiNaC::matrix(3, 3), GiNaC::matrix(3, 3)};
  for (unsigned k = 0; k < 3; ++k) {
    const GiNaC::ex& c = sym.cos[k];
    const GiNaC::ex& s = sym.sin[k];
    for (unsigned i = 0; i < 3; ++i) {
      for (unsigned j = 0; j < 3; ++j) {
        const GiNaC::ex entry = closed(i, j).expand();
        const GiNaC::ex a = entry.coeff(c, 1), b = entry.coeff(s, 1), e = entry.subs(GiNaC::lst{c == 0, s == 0});
        if (a.has(c) || a.has(s) || b.has(c) || b.has(s) || !(entry - (a * c + b * s + e)).expand().is_zero())
          throw std::logic_error("make_coq_input(): closed-form entry (" + std::to_string(i + 1) + ", " +
                                 std::to_string(j + 1) + ") is not linear in the cosine and sine of angle " +
                                 std::to_string(k + 1));
        out.linear[k][i][j] = {canonical_string(a, sym), canonical_string(b, sym), canonical_string(e, sym)};
        // dc/dt = -s, ds/dt = c.
        column[k](i, j) = (entry.diff(GiNaC::ex_to<GiNaC::symbol>(c)) * (-s) +
                           entry.diff(GiNaC::ex_to<GiNaC::symbol>(s)) * c).expand();
        out.derivative[k][i][j] = canonical_string(column[k](i, j), sym);
      }
    }
  }
  GiNaC::matrix gram(3, 3);
  for (unsigned k = 0; k < 3; ++k) {
    for (unsigned l = 0; l < 3; ++l) {
      GiNaC::ex dot = 0;
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) dot += column[k](i, j) * column[l](i, j);
      gram(k, l) = reduce_trig(dot.expand(), sym);
      out.gram[k][l] = canonical_string(gram(k, l), sym);
      out.gram_certificate[k][l] = certify(dot, gram(k, l), sym,
                                           "Gram entry (" + std::to_string(k + 1) + ", " + std::to_string(l + 1) + ")");
    }
  }
  const GiNaC::ex& t = proper ? sym.sin[1] : sym.cos[1];
  out.determinant_certificate = certify(gram.determinant(), 8 * GiNaC::pow(t, 2), sym, "det(J^T J) = 8 t2^2");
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
  out.singularities = singularity_data(closed, sym, in.conv.is_proper_euler());

  // The encodings: at step 90 both, at step 45 the quaternions only (coq_script.hpp says why).
  if (in.step == 90 || in.step == 45)
    for (const orientation& o : in.table.orientations) out.encodings.push_back(encode(o, in.step == 90));

  out.poles = in.conv.is_proper_euler() ? std::array<int, 2>{0, 180} : std::array<int, 2>{90, -90};
  for (int k = 0; k < 2; ++k) {
    out.pole_signs[k] = surviving_sign(in, out.poles[k]);
    if (out.pole_signs[k] == 0)
      throw std::logic_error("make_coq_input(): no gimbal lock at " + std::to_string(out.poles[k]) + " degrees");
  }
  return out;
}

}  // namespace rotproof
