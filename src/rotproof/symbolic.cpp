/// @file
/// GiNaC construction of rotation matrices, trig normal form, and exact <-> GiNaC conversion.
#include "rotproof/symbolic.hpp"

#include <cln/integer.h>
#include <cln/rational.h>

#include <sstream>

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rotproof {

namespace {

// One symbol per name for the whole process: two conventions (or two calls for one) that name
// an angle alike then build structurally equal expressions, so derived results can be shared
// (jacobian.cpp keeps the Jacobian of each matrix it has seen). The symbols are shared by the
// whole process, so GiNaC work stays on the main thread (their reference counts are not
// thread-safe; the lock guards the map only).
GiNaC::ex named_symbol(const std::string& name) {
  static std::mutex guard;
  static std::map<std::string, GiNaC::ex> symbols;
  const std::lock_guard<std::mutex> lock(guard);
  auto it = symbols.find(name);
  if (it == symbols.end()) it = symbols.emplace(name, GiNaC::realsymbol(name)).first;
  return it->second;
}

}  // namespace

angle_symbols make_angle_symbols(const convention& conv) {
  angle_symbols sym;
  for (int i = 0; i < 3; ++i) {
    sym.cos[i] = named_symbol("c" + conv.angle_letters[i]);
    sym.sin[i] = named_symbol("s" + conv.angle_letters[i]);
  }
  return sym;
}

std::vector<GiNaC::ex> expression_key(const GiNaC::matrix& m, const angle_symbols& sym) {
  std::vector<GiNaC::ex> key(sym.cos.begin(), sym.cos.end());
  key.insert(key.end(), sym.sin.begin(), sym.sin.end());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) key.push_back(m(i, j));
  return key;
}

GiNaC::matrix elementary_rotation(axis about, const GiNaC::ex& c, const GiNaC::ex& s) {
  switch (about) {
    case axis::x: return GiNaC::matrix{{1, 0, 0}, {0, c, -s}, {0, s, c}};
    case axis::y: return GiNaC::matrix{{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
    case axis::z: break;
  }
  return GiNaC::matrix{{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
}

GiNaC::matrix rotation_matrix(const convention& conv, const angle_symbols& sym) {
  std::array<GiNaC::matrix, 3> factors;
  for (int i = 0; i < 3; ++i) factors[i] = elementary_rotation(conv.sequence[i], sym.cos[i], sym.sin[i]);
  const GiNaC::matrix active = compose(conv.kind, factors[0], factors[1], factors[2],
                                       [](const GiNaC::matrix& a, const GiNaC::matrix& b) { return a.mul(b); });
  // A passive (frame) rotation is the inverse of the active one.
  return conv.passive ? active.transpose() : active;
}

GiNaC::ex reduce_trig(const GiNaC::ex& e, const angle_symbols& sym) {
  GiNaC::ex current = e.expand();
  for (;;) {
    GiNaC::ex next = current;
    for (int i = 0; i < 3; ++i) {
      next = next.subs(GiNaC::pow(sym.sin[i], 2) == 1 - GiNaC::pow(sym.cos[i], 2),
                       GiNaC::subs_options::algebraic);
    }
    next = next.expand();
    if (next.is_equal(current)) return current;
    current = next;
  }
}

GiNaC::matrix reduce_trig(const GiNaC::matrix& m, const angle_symbols& sym) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) out(i, j) = reduce_trig(m(i, j), sym);
  return out;
}

GiNaC::ex diff_angle(const GiNaC::ex& e, const angle_symbols& sym, int i) {
  return (-sym.sin[i] * e.diff(GiNaC::ex_to<GiNaC::symbol>(sym.cos[i])) +
          sym.cos[i] * e.diff(GiNaC::ex_to<GiNaC::symbol>(sym.sin[i])))
      .expand();
}

GiNaC::ex to_ex(const exact& value) {
  // ex, not numeric: GiNaC::sqrt(numeric) rounds to a float.
  const GiNaC::ex t = GiNaC::sqrt(2 + GiNaC::sqrt(GiNaC::ex(2)));
  GiNaC::ex sum = 0;
  for (const auto& [r, c] : value.terms()) {
    GiNaC::ex term = GiNaC::numeric(cln::cl_N(c));
    if (r.radicand != 1UL) term *= GiNaC::sqrt(GiNaC::ex(GiNaC::numeric(static_cast<long>(r.radicand))));
    if (r.nested) term *= t;
    sum += term;
  }
  return sum;
}

GiNaC::matrix to_ex(const exact_matrix& m) {
  GiNaC::matrix out(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) out(i, j) = to_ex(m[i][j]);
  return out;
}

GiNaC::exmap angle_values(const angle_symbols& sym, const std::array<int, 3>& degrees) {
  GiNaC::exmap values;
  for (int i = 0; i < 3; ++i) {
    values[sym.cos[i]] = to_ex(cos_degrees(degrees[i]));
    values[sym.sin[i]] = to_ex(sin_degrees(degrees[i]));
  }
  return values;
}

namespace {

// For error messages only: GiNaC's term order varies from run to run.
std::string ginac_string(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

cln::cl_RA rational_of(const GiNaC::numeric& n, const GiNaC::ex& whole) {
  if (!n.is_rational()) {
    throw std::invalid_argument("to_exact(): " + ginac_string(n) +
                                " in " + ginac_string(whole) + " is not rational");
  }
  return cln::the<cln::cl_RA>(n.to_cl_N());
}

exact power_of(const exact& base, long exponent) {
  exact result = 1;
  const exact factor = exponent < 0 ? base.inverse() : base;
  for (long k = 0; k < (exponent < 0 ? -exponent : exponent); ++k) result *= factor;
  return result;
}

exact to_exact_in(const GiNaC::ex& e, const GiNaC::ex& whole) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return exact(rational_of(GiNaC::ex_to<GiNaC::numeric>(e), whole));
  if (GiNaC::is_a<GiNaC::add>(e)) {
    exact sum;
    for (const auto& term : e) sum += to_exact_in(term, whole);
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    exact product = 1;
    for (const auto& factor : e) product *= to_exact_in(factor, whole);
    return product;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
    const cln::cl_RA exponent = rational_of(GiNaC::ex_to<GiNaC::numeric>(e.op(1)), whole);
    const cln::cl_I num = cln::numerator(exponent);
    const cln::cl_I den = cln::denominator(exponent);
    const long k = cln::cl_I_to_long(num);
    if (den == 1) return power_of(to_exact_in(e.op(0), whole), k);
    if (den == 2 && e.op(0).is_equal(2 + GiNaC::sqrt(GiNaC::ex(2)))) return power_of(exact::nested_root(), k);
    if (den == 2 && GiNaC::is_a<GiNaC::numeric>(e.op(0))) {
      // r^(k/2) = sqrt(r^|k|), inverted for negative k.
      const cln::cl_RA base = rational_of(GiNaC::ex_to<GiNaC::numeric>(e.op(0)), whole);
      const exact root = exact::sqrt_of(cln::expt(base, k < 0 ? -k : k));
      return k < 0 ? root.inverse() : root;
    }
  }
  throw std::invalid_argument("to_exact(): cannot read " + ginac_string(e) + " in " +
                              ginac_string(whole) + " as an exact number");
}

}  // namespace

exact to_exact(const GiNaC::ex& e) { return to_exact_in(e, e); }

exact_matrix evaluate(const GiNaC::matrix& m, const angle_symbols& sym,
                      const std::array<int, 3>& degrees) {
  const GiNaC::exmap values = angle_values(sym, degrees);
  exact_matrix out;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) out[i][j] = to_exact(m(i, j).subs(values));
  return out;
}

namespace {

using exponents = std::array<int, 6>;

std::vector<GiNaC::ex> ordered_symbols(const angle_symbols& sym) {
  return {sym.cos[0], sym.sin[0], sym.cos[1], sym.sin[1], sym.cos[2], sym.sin[2]};
}

std::string monomial_string(const exponents& e, const std::vector<GiNaC::ex>& symbols) {
  std::string out;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    if (e[i] == 0) continue;
    if (!out.empty()) out += "*";
    out += GiNaC::ex_to<GiNaC::symbol>(symbols[i]).get_name();
    if (e[i] > 1) out += "^" + std::to_string(e[i]);
  }
  return out;
}

}  // namespace

std::vector<GiNaC::ex> expanded_terms(const GiNaC::ex& e) {
  const GiNaC::ex expanded = e.expand();
  std::vector<GiNaC::ex> terms;
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (const auto& t : expanded) terms.push_back(t);
  } else if (!expanded.is_zero()) {
    terms.push_back(expanded);
  }
  return terms;
}

std::string canonical_string(const GiNaC::ex& e, const angle_symbols& sym) {
  const std::vector<GiNaC::ex> symbols = ordered_symbols(sym);
  const std::vector<GiNaC::ex> terms = expanded_terms(e);
  GiNaC::exmap ones;
  for (const auto& s : symbols) ones[s] = 1;
  std::vector<std::pair<exponents, exact>> monomials;
  for (const auto& t : terms) {
    exponents ex{};
    for (std::size_t i = 0; i < symbols.size(); ++i) ex[i] = t.degree(symbols[i]);
    monomials.emplace_back(ex, to_exact(t.subs(ones)));
  }
  // Graded order: higher total degree first, then larger exponents of earlier symbols first.
  std::sort(monomials.begin(), monomials.end(), [](const auto& a, const auto& b) {
    int da = 0;
    int db = 0;
    for (int i = 0; i < 6; ++i) {
      da += a.first[i];
      db += b.first[i];
    }
    if (da != db) return da > db;
    return a.first > b.first;
  });
  if (monomials.empty()) return "0";
  std::string out;
  for (const auto& [ex, coefficient] : monomials) {
    const std::string mono = monomial_string(ex, symbols);
    const bool negative = coefficient.sign() < 0;
    const exact magnitude = negative ? -coefficient : coefficient;
    std::string term;
    if (mono.empty()) {
      term = magnitude.to_string();
    } else if (magnitude == exact(1)) {
      term = mono;
    } else {
      term = magnitude.to_string() + "*" + mono;
    }
    if (out.empty()) {
      out = negative ? "-" + term : term;
    } else {
      out += (negative ? " - " : " + ") + term;
    }
  }
  return out;
}

std::string canonical_string(const GiNaC::matrix& m, const angle_symbols& sym) {
  std::string out = "[";
  for (unsigned i = 0; i < m.rows(); ++i) {
    if (i > 0) out += ", ";
    out += "[";
    for (unsigned j = 0; j < m.cols(); ++j) {
      if (j > 0) out += ", ";
      out += canonical_string(m(i, j), sym);
    }
    out += "]";
  }
  return out + "]";
}

}  // namespace rotproof
