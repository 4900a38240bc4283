/// @file
/// Arithmetic, canonical printing and exact sign of multi-quadratic numbers.
#include "rotproof/exact.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/real.h>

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
  if (value != 0) terms_.emplace(1UL, cln::cl_RA(value));
}

exact::exact(const cln::cl_RA& value) {
  if (!cln::zerop(value)) terms_.emplace(1UL, value);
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
  result.terms_.emplace(to_radicand(m), cln::cl_RA(f) / cln::cl_RA(q));
  return result;
}

bool exact::is_rational() const {
  return terms_.empty() || (terms_.size() == 1 && terms_.begin()->first == 1UL);
}

cln::cl_RA exact::rational_value() const {
  if (!is_rational()) throw std::domain_error("exact::rational_value(): value has a radical");
  return terms_.empty() ? cln::cl_RA(0) : terms_.begin()->second;
}

void exact::add_term(unsigned long radicand, const cln::cl_RA& coefficient) {
  if (cln::zerop(coefficient)) return;
  auto [it, inserted] = terms_.emplace(radicand, coefficient);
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

exact& exact::operator*=(const exact& other) {
  exact product;
  for (const auto& [a, ca] : terms_) {
    for (const auto& [b, cb] : other.terms_) {
      // For square-free a, b with g = gcd(a, b): sqrt(a) * sqrt(b) = g * sqrt((a/g) * (b/g)).
      unsigned long g = a;
      unsigned long r = b;
      while (r != 0) {
        const unsigned long t = g % r;
        g = r;
        r = t;
      }
      product.add_term((a / g) * (b / g), ca * cb * cln::cl_RA(static_cast<long>(g)));
    }
  }
  terms_ = std::move(product.terms_);
  return *this;
}

exact exact::inverse() const {
  if (is_zero()) throw std::domain_error("exact::inverse(): division by zero");
  if (terms_.size() == 1) {
    // 1 / (c * sqrt(n)) = sqrt(n) / (c * n)
    const auto& [n, c] = *terms_.begin();
    exact result;
    result.terms_.emplace(n, cln::cl_RA(1) / (c * cln::cl_RA(static_cast<long>(n))));
    return result;
  }
  // Write x = a + b*sqrt(p) for the largest prime p in any radicand, with a and b free of
  // sqrt(p). Then x * (a - b*sqrt(p)) = a^2 - p*b^2 has one radical fewer; recurse on it.
  unsigned long p = 1;
  for (const auto& term : terms_) {
    const unsigned long q = largest_prime_factor(term.first);
    if (q > p) p = q;
  }
  exact a;
  exact b;
  for (const auto& [n, c] : terms_) {
    if (n % p == 0) {
      b.terms_.emplace(n / p, c);
    } else {
      a.terms_.emplace(n, c);
    }
  }
  exact sqrt_p;
  sqrt_p.terms_.emplace(p, cln::cl_RA(1));
  const exact conjugate = a - b * sqrt_p;
  const exact norm = a * a - exact(static_cast<long>(p)) * b * b;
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
    for (const auto& [n, c] : terms_) {
      const cln::cl_F root = cln::sqrt(cln::cl_float(cln::cl_I(static_cast<long>(n)), format));
      const cln::cl_F term = cln::cl_float(c, format) * root;
      sum = sum + term;
      magnitude = magnitude + cln::abs(term);
    }
    const cln::cl_F bound = magnitude * cln::cl_float(cln::expt(cln::cl_RA(10), -static_cast<long>(digits) + 5), format);
    if (cln::abs(sum) > bound) return cln::minusp(sum) ? -1 : 1;
  }
}

double exact::to_double() const {
  double value = 0.0;
  for (const auto& [n, c] : terms_) value += cln::double_approx(c) * std::sqrt(static_cast<double>(n));
  return value;
}

std::string exact::to_string() const {
  if (terms_.empty()) return "0";
  cln::cl_I denominator = 1;
  for (const auto& term : terms_) denominator = cln::lcm(denominator, cln::denominator(term.second));
  std::string body;
  bool first = true;
  for (const auto& [n, c] : terms_) {
    const cln::cl_I numerator = cln::numerator(c * cln::cl_RA(denominator));
    const bool negative = cln::minusp(numerator);
    const cln::cl_I magnitude = cln::abs(numerator);
    if (first) {
      if (negative) body += "-";
    } else {
      body += negative ? " - " : " + ";
    }
    first = false;
    if (n == 1UL) {
      body += integer_string(magnitude);
    } else {
      if (magnitude != 1) body += integer_string(magnitude) + "*";
      body += "sqrt(" + std::to_string(n) + ")";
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
