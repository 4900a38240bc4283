/// @file
/// Double-double numbers (an unevaluated sum hi + lo of two doubles, about 106 bits): enough
/// precision that a 17-digit decimal of a rotation's value can nearly always be certified from
/// it, at a small multiple of the cost of double. The batch converter's arithmetic.
#pragma once

#include <cmath>

namespace rotproof::validate {

/// hi + lo with |lo| <= ulp(hi) / 2 after every operation below. Each operation's relative
/// error is a few units of 2^-104 (Dekker's and Knuth's error-free transformations); the
/// callers keep their own, much larger, error bounds.
struct double_double {
  double hi = 0;
  double lo = 0;
  constexpr double_double() = default;
  constexpr double_double(double value) : hi(value) {}  // NOLINT: a double is exact as one
  constexpr double_double(double h, double l) : hi(h), lo(l) {}
};

namespace dd_detail {

// a + b exactly as s + e (any magnitudes).
inline double_double two_sum(double a, double b) {
  const double s = a + b;
  const double b_part = s - a;
  const double e = (a - (s - b_part)) + (b - b_part);
  return {s, e};
}

// a + b exactly as s + e, when |a| >= |b| or a == 0.
inline double_double quick_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// a * b exactly as p + e: fma gives the product's rounding error exactly.
inline double_double two_product(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

}  // namespace dd_detail

inline double_double operator-(const double_double& a) { return {-a.hi, -a.lo}; }

inline double_double operator+(const double_double& a, const double_double& b) {
  // The accurate sum: both parts' errors carried, so that cancellation of the high parts
  // keeps the low parts' digits.
  double_double s = dd_detail::two_sum(a.hi, b.hi);
  const double_double t = dd_detail::two_sum(a.lo, b.lo);
  s = dd_detail::quick_two_sum(s.hi, s.lo + t.hi);
  return dd_detail::quick_two_sum(s.hi, s.lo + t.lo);
}

inline double_double operator-(const double_double& a, const double_double& b) { return a + (-b); }

inline double_double operator*(const double_double& a, const double_double& b) {
  double_double p = dd_detail::two_product(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return dd_detail::quick_two_sum(p.hi, p.lo);
}

inline double_double operator/(const double_double& a, const double_double& b) {
  // Long division: three quotient digits, each from the remainder of the previous ones.
  const double q1 = a.hi / b.hi;
  double_double r = a - b * double_double(q1);
  const double q2 = r.hi / b.hi;
  r = r - b * double_double(q2);
  const double q3 = r.hi / b.hi;
  return dd_detail::quick_two_sum(q1, q2) + double_double(q3);
}

inline double_double& operator+=(double_double& a, const double_double& b) { return a = a + b; }
inline double_double& operator-=(double_double& a, const double_double& b) { return a = a - b; }
inline double_double& operator*=(double_double& a, const double_double& b) { return a = a * b; }

/// Exact scaling by a power of two (halving, doubling).
inline double_double scaled(const double_double& a, double power_of_two) { return {a.hi * power_of_two, a.lo * power_of_two}; }

inline double_double abs(const double_double& a) { return a.hi < 0 ? -a : a; }

/// The square root (0 for a <= 0): one Newton step from the double root doubles its digits.
inline double_double sqrt(const double_double& a) {
  if (a.hi <= 0) return {};
  const double x = std::sqrt(a.hi);
  const double_double r = a - dd_detail::two_product(x, x);
  return dd_detail::quick_two_sum(x, r.hi / (2 * x));
}

/// The nearest double.
inline double to_double(const double_double& a) { return a.hi + a.lo; }

}  // namespace rotproof::validate
