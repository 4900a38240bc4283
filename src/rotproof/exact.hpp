/// @file
/// Exact real numbers: rational combinations of sqrt(n) (square-free n) and of
/// sqrt(n)*sqrt(2 + sqrt(2)); a field with a complete zero test and one canonical printed form,
/// used for every reported value.
#pragma once

#include <cln/rational.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <cstring>

namespace rotproof {

/// One basis element: sqrt(radicand), times t = sqrt(2 + sqrt(2)) when nested.
struct radical {
  unsigned long radicand = 1;  ///< square-free; 1 for the rational part
  bool nested = false;         ///< times t = sqrt(2 + sqrt(2)) = 2 cos(22.5 degrees)
  friend bool operator<(const radical& a, const radical& b) {
    return a.nested != b.nested ? b.nested : a.radicand < b.radicand;
  }
  friend bool operator==(const radical& a, const radical& b) { return a.radicand == b.radicand && a.nested == b.nested; }
};

/// An element of M(t), M the multi-quadratic field Q(sqrt(2), sqrt(3), sqrt(5), ...) and
/// t = sqrt(2 + sqrt(2)), so that cos and sin of every multiple of 7.5 degrees are exact.
/// Square roots of distinct square-free integers are linearly independent over Q, and t is not
/// in M (Q(t) is cyclic of degree 4) while t^2 is, so {sqrt(n), sqrt(n) t} is a basis: the
/// representation (basis element -> non-zero rational coefficient) is unique and two values
/// are equal exactly when their term maps are equal. That is the complete zero test GiNaC lacks.
class exact {
 public:
  exact() = default;
  exact(const exact& other) noexcept : fast_value_(other.fast_value_) {
    if (!fast()) retain();
  }
  exact(exact&& other) noexcept : fast_value_(other.fast_value_) {
    if (!fast()) other.fast_value_ = fast_form{};
  }
  exact& operator=(const exact& other) noexcept {
    if (!other.fast()) other.retain();  // first, so that self-assignment keeps the block
    release();
    fast_value_ = other.fast_value_;
    return *this;
  }
  exact& operator=(exact&& other) noexcept {
    if (this != &other) {
      release();
      fast_value_ = other.fast_value_;
      if (!fast()) other.fast_value_ = fast_form{};
    }
    return *this;
  }
  ~exact() { release(); }
  exact(long value);  // NOLINT(google-explicit-constructor): integers read naturally in formulas
  explicit exact(const cln::cl_RA& value);

  /// sqrt(r) for a rational r >= 0; throws std::domain_error for r < 0.
  static exact sqrt_of(const cln::cl_RA& r);

  bool is_zero() const;
  /// True when the value is rational (no radical term).
  bool is_rational() const;
  /// True when the value is held in the fast form (Q(sqrt 2, sqrt 3, t) with small integers):
  /// such a value owns no reference-counted CLN number, so threads may share its copies.
  bool in_fast_form() const { return fast(); }
  /// The value as a rational; precondition: is_rational().
  cln::cl_RA rational_value() const;
  /// True, with the value in `value`, when it is an integer below 2^27 in magnitude, so that
  /// integer-only work (the quarter-turn matrices) can run on machine words.
  bool small_integer(long& value) const;
  /// True, with value = (num[0] + num[1] sqrt(2) + num[2] sqrt(3) + num[3] sqrt(6) + t (num[4]
  /// + ... + num[7] sqrt(6))) / 2^exponent, reduced, when the value is held in the fast form
  /// over a power of two (every cosine of the lattice and their products), so that checks and
  /// sums can run on machine words.
  bool dyadic_parts(std::array<std::int64_t, 8>& num, int& exponent) const;
  /// The value num / den on that basis (den > 0, else std::domain_error; reduced here, held in
  /// whichever form fits).
  static exact from_parts(std::array<std::int64_t, 8> num, std::int64_t den);
  /// -1, 0 or +1, decided exactly (the value is known to be non-zero before any rounding).
  int sign() const;
  double to_double() const;

  /// The canonical form: terms by increasing radicand, plain before nested, over one common
  /// denominator, e.g. "0", "-1", "1/2", "sqrt(2)/2", "-sqrt(3)/3", "(sqrt(2) + sqrt(6))/4",
  /// "sqrt(2 + sqrt(2))/2". SymPy and Maxima both parse it.
  std::string to_string() const;
  /// Appends to_string() to out; values of the fast form are printed once per thread and then
  /// copied from a cache (a step-15 report prints the same few hundred values millions of times).
  void append_to(std::string& out) const;

  /// Basis element -> coefficient; {1, false} holds the rational part.
  std::map<radical, cln::cl_RA> terms() const;

  /// t = sqrt(2 + sqrt(2)).
  static exact nested_root();

  exact operator-() const;
  exact& operator+=(const exact& other);
  exact& operator-=(const exact& other);
  exact& operator*=(const exact& other);
  exact& operator/=(const exact& other);
  /// 1/x; throws std::domain_error for x = 0.
  exact inverse() const;

  /// Inline because the grid's grouping and the theorems compare hundreds of thousands of
  /// entries: equal words are the same fast form or a share of the same term map; otherwise two
  /// fast forms differ, and only a value in the general form needs a closer look.
  friend bool operator==(const exact& a, const exact& b) {
    if (a.fast_value_ == b.fast_value_) return true;
    if (a.fast() && b.fast()) return false;
    return general_equal(a, b);
  }
  /// A total order on representations (not on values): for maps and sorting, never for math.
  friend bool representation_less(const exact& a, const exact& b);
  /// A hash of the representation: equal values hash alike (each has one representation).
  std::size_t representation_hash() const;
  friend bool operator!=(const exact& a, const exact& b) { return !(a == b); }

 private:
  // Two forms of one value, never both: the fast form for Q(sqrt(2), sqrt(3), t) with small
  // integers, (num[0] + num[1] sqrt(2) + num[2] sqrt(3) + num[3] sqrt(6) + t (num[4] + ...
  // + num[7] sqrt(6))) / den, reduced (gcd 1, den > 0, every entry below 2^56); and the
  // general term map for everything else. A value the fast form can hold is always held in it,
  // so each value has exactly one representation and == compares representations.
  struct fast_form {
    std::array<std::int64_t, 8> num{};
    std::int64_t den = 1;
    /// Word by word, without branches or a call to memcmp (which std::array's == makes): the
    /// printing caches and the grid's grouping compare fast forms hundreds of thousands of times.
    friend bool operator==(const fast_form& a, const fast_form& b) {
      std::uint64_t differ = static_cast<std::uint64_t>(a.den ^ b.den);
      for (std::size_t k = 0; k < 8; ++k) differ |= static_cast<std::uint64_t>(a.num[k] ^ b.num[k]);
      return differ == 0;
    }
  };
  struct fast_form_hash {
    std::size_t operator()(const fast_form& f) const;
  };
  static const std::string& printed(const fast_form& f);
  static bool general_equal(const exact& a, const exact& b);  ///< == once the fast forms differ
  static bool to_fast(const std::map<radical, cln::cl_RA>& terms, fast_form& out);
  friend exact rational(long p, long q);
  void set_terms(std::map<radical, cln::cl_RA> terms);  ///< stores in the fast form when it can
  void add_term(std::map<radical, cln::cl_RA>& terms, const radical& r, const cln::cl_RA& coefficient) const;

  // One value in 72 bytes: the fast form (den > 0), or, with den = 0 (which no fast form has),
  // the general form: a pointer in num[0] to its term map, shared with a reference count
  // because a value never changes once built, so that copies (matrices copy entries all the
  // time) cost a pointer. Grids and tables hold tens of thousands of values, read over and
  // over by every core, so the value stays this small (no flag or second pointer beside it).
  struct general_block {
    std::atomic<long> references;
    std::map<radical, cln::cl_RA> terms;
  };
  bool fast() const { return fast_value_.den != 0; }
  general_block* block() const {
    general_block* b = nullptr;
    std::memcpy(&b, fast_value_.num.data(), sizeof b);
    return b;
  }
  /// The term map of a value in the general form (precondition: !fast()).
  const std::map<radical, cln::cl_RA>& general() const { return block()->terms; }
  void retain() const { block()->references.fetch_add(1, std::memory_order_relaxed); }
  /// Gives up this value's share of its term map, if any; the caller then overwrites fast_value_.
  void release() noexcept {
    if (fast()) return;
    general_block* b = block();
    if (b->references.fetch_sub(1, std::memory_order_acq_rel) == 1) delete b;
  }
  void set_general(std::map<radical, cln::cl_RA> terms);  ///< stores terms in the general form

  fast_form fast_value_;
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

/// cos and sin of half an angle given in degrees (half_of = 15 gives cos 7.5 degrees); the
/// angle must be a multiple of 15 degrees. Throws std::domain_error otherwise.
exact cos_half_degrees(int half_of);
exact sin_half_degrees(int half_of);

}  // namespace rotproof
