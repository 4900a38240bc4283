/// @file
/// Exact real numbers of the form q0 + q1*sqrt(n1) + ... (rational q, square-free n): a field
/// with a complete zero test and one canonical printed form, used for every reported value.
#pragma once

#include <cln/rational.h>

#include <map>
#include <string>

namespace rotproof {

/// An element of the multi-quadratic field Q(sqrt(2), sqrt(3), sqrt(5), ...).
/// Square roots of distinct square-free integers are linearly independent over Q, so the
/// representation (radicand -> non-zero rational coefficient) is unique: two values are equal
/// exactly when their term maps are equal. That is the complete zero test GiNaC lacks.
class exact {
 public:
  exact() = default;
  exact(long value);  // NOLINT(google-explicit-constructor): integers read naturally in formulas
  explicit exact(const cln::cl_RA& value);

  /// sqrt(r) for a rational r >= 0; throws std::domain_error for r < 0.
  static exact sqrt_of(const cln::cl_RA& r);

  bool is_zero() const { return terms_.empty(); }
  /// True when the value is rational (no radical term).
  bool is_rational() const;
  /// The value as a rational; precondition: is_rational().
  cln::cl_RA rational_value() const;
  /// -1, 0 or +1, decided exactly (the value is known to be non-zero before any rounding).
  int sign() const;
  double to_double() const;

  /// The canonical form: terms by increasing radicand over one common denominator, e.g.
  /// "0", "-1", "1/2", "sqrt(2)/2", "-sqrt(3)/3", "(sqrt(2) + sqrt(6))/4". SymPy and Maxima
  /// both parse it.
  std::string to_string() const;

  /// Radicand -> coefficient; radicand 1 holds the rational part.
  const std::map<unsigned long, cln::cl_RA>& terms() const { return terms_; }

  exact operator-() const;
  exact& operator+=(const exact& other);
  exact& operator-=(const exact& other);
  exact& operator*=(const exact& other);
  exact& operator/=(const exact& other);
  /// 1/x; throws std::domain_error for x = 0.
  exact inverse() const;

  friend bool operator==(const exact& a, const exact& b) { return a.terms_ == b.terms_; }
  friend bool operator!=(const exact& a, const exact& b) { return !(a == b); }

 private:
  void add_term(unsigned long radicand, const cln::cl_RA& coefficient);
  std::map<unsigned long, cln::cl_RA> terms_;
};

inline exact operator+(exact a, const exact& b) { return a += b; }
inline exact operator-(exact a, const exact& b) { return a -= b; }
inline exact operator*(exact a, const exact& b) { return a *= b; }
inline exact operator/(exact a, const exact& b) { return a /= b; }

/// A rational p/q as an exact value.
exact rational(long p, long q);

/// cos and sin of an angle in degrees; the angle must be a multiple of 15 degrees (the values
/// then lie in Q(sqrt(2), sqrt(3))). Throws std::domain_error otherwise.
exact cos_degrees(int degrees);
exact sin_degrees(int degrees);

}  // namespace rotproof
