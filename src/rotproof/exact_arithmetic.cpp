/// @file
/// exact's field operations: on words (word_number) while both operands are in the fast
/// form, on term maps otherwise.
#include "rotproof/exact.hpp"

#include "rotproof/exact_terms.hpp"

#include <cln/integer.h>
#include <cln/rational.h>

#include <algorithm>
#include <stdexcept>

namespace rotproof {

using exact_terms::add_into;
using exact_terms::term_map;

namespace {

unsigned long gcd_ul(unsigned long a, unsigned long b) {
  while (b != 0) {
    const unsigned long t = a % b;
    a = b;
    b = t;
  }
  return a;
}

unsigned long largest_prime_factor(unsigned long n) {
  unsigned long largest = 1;
  for (unsigned long p = 2; p * p <= n; ++p) {
    while (n % p == 0) {
      largest = p;
      n /= p;
    }
  }
  return n > 1 ? n : largest;
}

term_map multiply_maps(const term_map& x, const term_map& y) {
  term_map product;
  for (const auto& [a, ca] : x) {
    for (const auto& [b, cb] : y) {
      // For square-free a, b with g = gcd(a, b): sqrt(a) * sqrt(b) = g * sqrt((a/g) * (b/g)).
      const unsigned long g = gcd_ul(a.radicand, b.radicand);
      const unsigned long n = (a.radicand / g) * (b.radicand / g);
      const cln::cl_RA c = ca * cb * cln::cl_RA(static_cast<long>(g));
      if (a.nested && b.nested) {
        // t^2 = 2 + sqrt(2): sqrt(n) t^2 = 2 sqrt(n) + sqrt(2 n).
        add_into(product, radical{n, false}, 2 * c);
        const unsigned long h = gcd_ul(n, 2);
        add_into(product, radical{(n / h) * (2 / h), false}, c * cln::cl_RA(static_cast<long>(h)));
      } else {
        add_into(product, radical{n, a.nested || b.nested}, c);
      }
    }
  }
  return product;
}

void negate(std::array<std::int64_t, 8>& num) {
  for (std::int64_t& n : num) n = -n;  // within fast_bits: no overflow
}

// The field automorphism that negates one generator: t (basis 4..7), sqrt(3) (radicands 3, 6)
// or sqrt(2) (radicands 2, 6), applied to the fast form's numerators.
std::array<std::int64_t, 8> conjugate_numerators(std::array<std::int64_t, 8> num, int generator) {
  for (std::size_t k = 0; k < 8; ++k) {
    const std::size_t r = k % 4;
    const bool flips = generator == 0 ? k >= 4 : generator == 1 ? (r == 2 || r == 3) : (r == 1 || r == 3);
    if (flips) num[k] = -num[k];
  }
  return num;
}

}  // namespace

exact exact::operator-() const {
  exact result = *this;
  if (in_fast_form()) {
    negate(result.fast_.num);
  } else {
    term_map negated = general();
    for (auto& term : negated) term.second = -term.second;
    result.set_general(std::move(negated));
  }
  return result;
}

exact& exact::operator+=(const exact& other) {
  if (in_fast_form() && other.in_fast_form()) {
    if (other.is_zero()) return *this;
    if (is_zero()) return *this = other;
    // Two fast forms always add on the wide word (see fast_bits); most add on 64 bits.
    const word_number<8> sum = words<8>() + other.words<8>();
    return *this = sum.fits() ? from_words(sum) : from_words(words<8>().widened() + other.words<8>().widened());
  }
  term_map sum = terms();
  for (const auto& [r, c] : other.terms()) add_into(sum, r, c);
  set_terms(std::move(sum));
  return *this;
}

exact& exact::operator-=(const exact& other) { return *this += -other; }

exact& exact::operator*=(const exact& other) {
  const fast_form* a = fast();
  const fast_form* b = other.fast();
  if (a != nullptr && b != nullptr) {
    // Zeros fill most matrices (every quarter-turn one, the skew matrices of Rodrigues).
    if (is_zero()) return *this;
    if (other.is_zero()) return *this = exact();
    // Times +-1 (the coefficients of every rotation polynomial): a copy or a sign change.
    const auto unit = [](const fast_form& f) {
      return f.den == 1 && (f.num[0] == 1 || f.num[0] == -1) &&
             std::all_of(f.num.begin() + 1, f.num.end(), [](std::int64_t n) { return n == 0; });
    };
    if (unit(*b)) {
      if (b->num[0] < 0) negate(fast_.num);
      return *this;
    }
    if (unit(*a)) {
      const bool negative = a->num[0] < 0;
      set_fast(*b);
      if (negative) negate(fast_.num);
      return *this;
    }
    // Two fast forms always multiply on the wide word (see fast_bits); most on 64 bits.
    const word_number<8> product = words<8>() * other.words<8>();
    return *this = product.fits() ? from_words(product) : from_words(words<8>().widened() * other.words<8>().widened());
  }
  set_terms(multiply_maps(terms(), other.terms()));
  return *this;
}

exact exact::inverse() const {
  if (is_zero()) throw std::domain_error("exact::inverse(): division by zero");
  if (in_fast_form()) {
    // x * conj_t(x) has no t; times its sqrt(3)-conjugate, no sqrt(3); times its
    // sqrt(2)-conjugate, a rational r. So 1/x = (product of the three conjugates) / r.
    exact norm = *this;
    exact cofactor = 1;
    bool stayed_fast = true;
    for (int generator = 0; generator < 3 && stayed_fast; ++generator) {
      const fast_form& n = norm.fast_;
      // A conjugate of a reduced fast form is one too (the same magnitudes).
      const fast_form conjugate_form{conjugate_numerators(n.num, generator), n.den};
      if (conjugate_form.num == n.num) continue;  // no such generator in it
      exact conjugate;
      conjugate.set_fast(conjugate_form);
      cofactor *= conjugate;
      norm *= conjugate;
      stayed_fast = norm.in_fast_form() && cofactor.in_fast_form();
    }
    if (stayed_fast && norm.is_rational()) {
      // 1 / (p/q) = q/p, still in lowest terms and within fast_bits; the sign moves up.
      const fast_form& n = norm.fast_;
      const std::int64_t p = n.num[0];
      fast_form reciprocal;
      reciprocal.num[0] = p < 0 ? -n.den : n.den;
      reciprocal.den = p < 0 ? -p : p;
      exact r;
      r.set_fast(reciprocal);
      return cofactor * r;
    }
  }
  const term_map terms = this->terms();
  if (terms.size() == 1 && !terms.begin()->first.nested) {
    // 1 / (c * sqrt(n)) = sqrt(n) / (c * n)
    const auto& [r, c] = *terms.begin();
    exact result;
    result.set_terms(term_map{{r, cln::cl_RA(1) / (c * cln::cl_RA(static_cast<long>(r.radicand)))}});
    return result;
  }
  // Split x = a + b*g for the top generator g (t if any term has it, else sqrt(p) for the
  // largest prime p in any radicand), a and b free of g. Then x * (a - b*g) = a^2 - g^2 b^2
  // has one generator fewer; recurse on it.
  const bool nested = std::any_of(terms.begin(), terms.end(), [](const auto& t) { return t.first.nested; });
  unsigned long p = 1;
  if (!nested) {
    for (const auto& term : terms) p = std::max(p, largest_prime_factor(term.first.radicand));
  }
  term_map a_terms;
  term_map b_terms;
  for (const auto& [r, c] : terms) {
    if (nested ? r.nested : r.radicand % p == 0) {
      b_terms.emplace(radical{nested ? r.radicand : r.radicand / p, false}, c);
    } else {
      a_terms.emplace(r, c);
    }
  }
  exact a;
  a.set_terms(std::move(a_terms));
  exact b;
  b.set_terms(std::move(b_terms));
  exact g;
  g.set_terms(term_map{{nested ? radical{1, true} : radical{p, false}, cln::cl_RA(1)}});
  const exact conjugate = a - b * g;
  const exact norm = a * a - g * g * b * b;
  return conjugate * norm.inverse();
}

exact& exact::operator/=(const exact& other) { return *this *= other.inverse(); }

}  // namespace rotproof
