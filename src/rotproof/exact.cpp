/// @file
/// Arithmetic, canonical printing and exact sign of multi-quadratic numbers.
#include "rotproof/exact.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rotproof {
namespace {

std::string integer_string(const cln::cl_I& value) {
  std::ostringstream out;
  cln::fprintdecimal(out, value);
  return out.str();
}

// n = f^2 * m with m square-free; radicands here are small, so trial division is enough.
void split_square(cln::cl_I n, cln::cl_I& f, cln::cl_I& m) {
  f = 1;
  m = 1;
  for (cln::cl_I p = 2; p * p <= n; p = p + 1) {
    while (cln::zerop(cln::mod(n, p * p))) {
      n = cln::exquo(n, p * p);
      f = f * p;
    }
    if (cln::zerop(cln::mod(n, p))) {
      n = cln::exquo(n, p);
      m = m * p;
    }
  }
  m = m * n;
}

unsigned long to_radicand(const cln::cl_I& m) {
  if (cln::integer_length(m) > 62) throw std::overflow_error("exact: radicand too large");
  return cln::cl_I_to_ulong(m);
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

}  // namespace

exact::exact(long value) {
  if (value != 0) terms_.emplace(radical{}, cln::cl_RA(value));
}

exact::exact(const cln::cl_RA& value) {
  if (!cln::zerop(value)) terms_.emplace(radical{}, value);
}

exact exact::nested_root() {
  exact t;
  t.terms_.emplace(radical{1, true}, cln::cl_RA(1));
  return t;
}

exact rational(long p, long q) { return exact(cln::cl_RA(p) / cln::cl_RA(q)); }

exact exact::sqrt_of(const cln::cl_RA& r) {
  if (cln::minusp(r)) throw std::domain_error("exact::sqrt_of(): negative argument");
  exact result;
  if (cln::zerop(r)) return result;
  // sqrt(p/q) = sqrt(p*q)/q, and p*q = f^2 * m.
  const cln::cl_I p = cln::numerator(r);
  const cln::cl_I q = cln::denominator(r);
  cln::cl_I f;
  cln::cl_I m;
  split_square(p * q, f, m);
  result.terms_.emplace(radical{to_radicand(m), false}, cln::cl_RA(f) / cln::cl_RA(q));
  return result;
}

bool exact::is_rational() const {
  return terms_.empty() || (terms_.size() == 1 && terms_.begin()->first == radical{});
}

cln::cl_RA exact::rational_value() const {
  if (!is_rational()) throw std::domain_error("exact::rational_value(): value has a radical");
  return terms_.empty() ? cln::cl_RA(0) : terms_.begin()->second;
}

void exact::add_term(const radical& r, const cln::cl_RA& coefficient) {
  if (cln::zerop(coefficient)) return;
  auto [it, inserted] = terms_.emplace(r, coefficient);
  if (inserted) return;
  it->second = it->second + coefficient;
  if (cln::zerop(it->second)) terms_.erase(it);
}

exact exact::operator-() const {
  exact result;
  for (const auto& [n, c] : terms_) result.terms_.emplace(n, -c);
  return result;
}

exact& exact::operator+=(const exact& other) {
  for (const auto& [n, c] : other.terms_) add_term(n, c);
  return *this;
}

exact& exact::operator-=(const exact& other) {
  for (const auto& [n, c] : other.terms_) add_term(n, -c);
  return *this;
}

namespace {
unsigned long gcd(unsigned long a, unsigned long b) {
  while (b != 0) {
    const unsigned long t = a % b;
    a = b;
    b = t;
  }
  return a;
}
}  // namespace

exact& exact::operator*=(const exact& other) {
  exact product;
  for (const auto& [a, ca] : terms_) {
    for (const auto& [b, cb] : other.terms_) {
      // For square-free a, b with g = gcd(a, b): sqrt(a) * sqrt(b) = g * sqrt((a/g) * (b/g)).
      const unsigned long g = gcd(a.radicand, b.radicand);
      const unsigned long n = (a.radicand / g) * (b.radicand / g);
      const cln::cl_RA c = ca * cb * cln::cl_RA(static_cast<long>(g));
      if (a.nested && b.nested) {
        // t^2 = 2 + sqrt(2): sqrt(n) t^2 = 2 sqrt(n) + sqrt(2 n).
        product.add_term(radical{n, false}, 2 * c);
        const unsigned long h = gcd(n, 2);
        product.add_term(radical{(n / h) * (2 / h), false}, c * cln::cl_RA(static_cast<long>(h)));
      } else {
        product.add_term(radical{n, a.nested || b.nested}, c);
      }
    }
  }
  terms_ = std::move(product.terms_);
  return *this;
}

exact exact::inverse() const {
  if (is_zero()) throw std::domain_error("exact::inverse(): division by zero");
  if (terms_.size() == 1 && !terms_.begin()->first.nested) {
    // 1 / (c * sqrt(n)) = sqrt(n) / (c * n)
    const auto& [r, c] = *terms_.begin();
    exact result;
    result.terms_.emplace(r, cln::cl_RA(1) / (c * cln::cl_RA(static_cast<long>(r.radicand))));
    return result;
  }
  // Split x = a + b*g for the top generator g (t if any term has it, else sqrt(p) for the
  // largest prime p in any radicand), a and b free of g. Then x * (a - b*g) = a^2 - g^2 b^2
  // has one generator fewer; recurse on it.
  const bool nested = std::any_of(terms_.begin(), terms_.end(), [](const auto& t) { return t.first.nested; });
  unsigned long p = 1;
  if (!nested) {
    for (const auto& term : terms_) p = std::max(p, largest_prime_factor(term.first.radicand));
  }
  exact a;
  exact b;
  for (const auto& [r, c] : terms_) {
    if (nested ? r.nested : r.radicand % p == 0) {
      b.terms_.emplace(radical{nested ? r.radicand : r.radicand / p, false}, c);
    } else {
      a.terms_.emplace(r, c);
    }
  }
  exact g;
  g.terms_.emplace(nested ? radical{1, true} : radical{p, false}, cln::cl_RA(1));
  const exact conjugate = a - b * g;
  const exact norm = a * a - g * g * b * b;
  return conjugate * norm.inverse();
}

exact& exact::operator/=(const exact& other) { return *this *= other.inverse(); }

int exact::sign() const {
  if (is_zero()) return 0;
  if (terms_.size() == 1) return cln::minusp(terms_.begin()->second) ? -1 : 1;
  // The value is non-zero, so evaluating at growing precision must eventually separate it
  // from zero by more than the evaluation error.
  for (unsigned long digits = 40;; digits *= 2) {
    const cln::float_format_t format = cln::float_format(digits);
    cln::cl_F sum = cln::cl_float(cln::cl_I(0), format);
    cln::cl_F magnitude = sum;
    const cln::cl_F t = cln::sqrt(cln::cl_float(cln::cl_I(2), format) + cln::sqrt(cln::cl_float(cln::cl_I(2), format)));
    for (const auto& [r, c] : terms_) {
      cln::cl_F root = cln::sqrt(cln::cl_float(cln::cl_I(static_cast<long>(r.radicand)), format));
      if (r.nested) root = root * t;
      const cln::cl_F term = cln::cl_float(c, format) * root;
      sum = sum + term;
      magnitude = magnitude + cln::abs(term);
    }
    const cln::cl_F bound = magnitude * cln::cl_float(cln::expt(cln::cl_RA(10), -static_cast<long>(digits) + 5), format);
    if (cln::abs(sum) > bound) return cln::minusp(sum) ? -1 : 1;
  }
}

double exact::to_double() const {
  const double t = std::sqrt(2.0 + std::sqrt(2.0));
  double value = 0.0;
  for (const auto& [r, c] : terms_)
    value += cln::double_approx(c) * std::sqrt(static_cast<double>(r.radicand)) * (r.nested ? t : 1.0);
  return value;
}

std::string exact::to_string() const {
  if (terms_.empty()) return "0";
  cln::cl_I denominator = 1;
  for (const auto& term : terms_) denominator = cln::lcm(denominator, cln::denominator(term.second));
  std::string body;
  bool first = true;
  for (const auto& [r, c] : terms_) {
    const cln::cl_I numerator = cln::numerator(c * cln::cl_RA(denominator));
    const bool negative = cln::minusp(numerator);
    const cln::cl_I magnitude = cln::abs(numerator);
    if (first) {
      if (negative) body += "-";
    } else {
      body += negative ? " - " : " + ";
    }
    first = false;
    std::string factors;
    if (r.radicand != 1UL) factors = "sqrt(" + std::to_string(r.radicand) + ")";
    if (r.nested) factors += (factors.empty() ? "" : "*") + std::string("sqrt(2 + sqrt(2))");
    if (factors.empty()) {
      body += integer_string(magnitude);
    } else {
      if (magnitude != 1) body += integer_string(magnitude) + "*";
      body += factors;
    }
  }
  if (denominator == 1) return body;
  const std::string denom = "/" + integer_string(denominator);
  return terms_.size() == 1 ? body + denom : "(" + body + ")" + denom;
}

namespace {
// cos of k*15 degrees for k = 0..6; the rest follows from symmetry.
exact cos_first_quadrant(int k) {
  const exact r2 = exact::sqrt_of(2);
  const exact r3 = exact::sqrt_of(3);
  const exact r6 = exact::sqrt_of(6);
  switch (k) {
    case 0: return 1;
    case 1: return (r6 + r2) * rational(1, 4);  // cos 15 = (sqrt 6 + sqrt 2) / 4
    case 2: return r3 * rational(1, 2);
    case 3: return r2 * rational(1, 2);
    case 4: return rational(1, 2);
    case 5: return (r6 - r2) * rational(1, 4);  // cos 75 = (sqrt 6 - sqrt 2) / 4
    default: return 0;
  }
}
}  // namespace

exact cos_degrees(int degrees) {
  if (degrees % 15 != 0) {
    throw std::domain_error("cos_degrees(): " + std::to_string(degrees) +
                            " is not a multiple of 15 degrees");
  }
  int d = ((degrees % 360) + 360) % 360;  // [0, 360)
  if (d > 180) d = 360 - d;               // cos is even
  if (d > 90) return -cos_first_quadrant((180 - d) / 15);
  return cos_first_quadrant(d / 15);
}

exact sin_degrees(int degrees) {
  if (degrees % 15 != 0) {
    throw std::domain_error("sin_degrees(): " + std::to_string(degrees) +
                            " is not a multiple of 15 degrees");
  }
  return cos_degrees(90 - degrees);  // sin t = cos(90 - t)
}

}  // namespace rotproof

namespace rotproof {

exact cos_half_degrees(int half_of) {
  if (half_of % 15 != 0) {
    throw std::domain_error("cos_half_degrees(): " + std::to_string(half_of) + " is not a multiple of 15 degrees");
  }
  if (half_of % 30 == 0) return cos_degrees(half_of / 2);
  // half_of / 2 = a + 22.5 with a a multiple of 15: cos(a + 22.5) = cos a cos 22.5 - sin a sin 22.5,
  // where cos 22.5 = t/2 and sin 22.5 = t (sqrt(2) - 1)/2 for t = sqrt(2 + sqrt(2)).
  const int a = (half_of - 45) / 2;
  const exact t = exact::nested_root();
  const exact c = t * rational(1, 2);
  const exact s = t * (exact::sqrt_of(2) - exact(1)) * rational(1, 2);
  return cos_degrees(a) * c - sin_degrees(a) * s;
}

exact sin_half_degrees(int half_of) {
  if (half_of % 15 != 0) {
    throw std::domain_error("sin_half_degrees(): " + std::to_string(half_of) + " is not a multiple of 15 degrees");
  }
  return cos_half_degrees(180 - half_of);  // sin(x/2) = cos(90 - x/2) = cos((180 - x)/2)
}

}  // namespace rotproof
