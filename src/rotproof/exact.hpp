/// @file
/// Exact real numbers: rational combinations of sqrt(n) (square-free n) and of
/// sqrt(n)*sqrt(2 + sqrt(2)); a field with a complete zero test and one canonical printed form,
/// used for every reported value.
#pragma once

#include "rotproof/word_number.hpp"

#include <cln/rational.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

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

namespace detail {

// The fast form for Q(sqrt(2), sqrt(3), t) with small integers: (num[0] + num[1] sqrt(2) +
// num[2] sqrt(3) + num[3] sqrt(6) + t (num[4] + ... + num[7] sqrt(6))) / den, reduced (gcd 1,
// den > 0, every part within exact::fast_bits), the form of exact for values it can hold.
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

/// An immutable term map shared by reference count: one pointer wide (std::shared_ptr is
/// two), so that exact stays 80 bytes; matrices copy their entries all the time. The count is
/// atomic because copies of one value may be dropped on different threads.
class shared_terms {
 public:
  using map = std::map<radical, cln::cl_RA>;
  shared_terms() = default;
  explicit shared_terms(map terms) : block_(new block{{1}, std::move(terms)}) {}
  shared_terms(const shared_terms& other) noexcept : block_(other.block_) { retain(); }
  shared_terms(shared_terms&& other) noexcept : block_(other.block_) { other.block_ = nullptr; }
  shared_terms& operator=(const shared_terms& other) noexcept {
    other.retain();  // first, so that self-assignment keeps the block
    release();
    block_ = other.block_;
    return *this;
  }
  shared_terms& operator=(shared_terms&& other) noexcept {
    if (this != &other) {
      release();
      block_ = other.block_;
      other.block_ = nullptr;
    }
    return *this;
  }
  ~shared_terms() { release(); }

  bool empty_handle() const { return block_ == nullptr; }
  const map& terms() const { return block_->terms; }
  bool same_block(const shared_terms& other) const { return block_ == other.block_; }

 private:
  struct block {
    std::atomic<long> references;
    map terms;
  };
  void retain() const {
    if (block_ != nullptr) block_->references.fetch_add(1, std::memory_order_relaxed);
  }
  // Inline to the null test: nearly every exact is a fast form, destroyed by the million.
  void release() noexcept {
    if (block_ != nullptr) drop();
  }
  void drop() noexcept;  ///< gives up this handle's share of a block (exact_representation.cpp)
  block* block_ = nullptr;
};

}  // namespace detail

/// An element of M(t), M the multi-quadratic field Q(sqrt(2), sqrt(3), sqrt(5), ...) and
/// t = sqrt(2 + sqrt(2)), so that cos and sin of every multiple of 7.5 degrees are exact.
/// Square roots of distinct square-free integers are linearly independent over Q, and t is not
/// in M (Q(t) is cyclic of degree 4) while t^2 is, so {sqrt(n), sqrt(n) t} is a basis: the
/// representation (basis element -> non-zero rational coefficient) is unique and two values
/// are equal exactly when their term maps are equal. That is the complete zero test GiNaC lacks.
class exact {
 public:
  exact() = default;
  // Copies and moves are member-wise: a moved-from value keeps a zero fast form and no term
  // map, which is 0.
  // NOLINTNEXTLINE(google-explicit-constructor): integers read naturally in formulas
  exact(long value) {
    if (words::bit_length(words::magnitude(value)) <= fast_bits) {
      fast_.num[0] = value;
    } else {
      set_large_integer(value);
    }
  }
  explicit exact(const cln::cl_RA& value);

  /// sqrt(r) for a rational r >= 0; throws std::domain_error for r < 0.
  static exact sqrt_of(const cln::cl_RA& r);

  bool is_zero() const {
    if (const fast_form* f = fast()) {
      std::int64_t any = 0;
      for (const std::int64_t n : f->num) any |= n;
      return any == 0;
    }
    return general().empty();
  }
  /// True when the value is rational (no radical term).
  bool is_rational() const;
  /// True when the value is held in the fast form (Q(sqrt 2, sqrt 3, t) with small integers):
  /// such a value owns no reference-counted CLN number, so threads may share its copies.
  bool in_fast_form() const { return general_.empty_handle(); }
  /// The value as a rational; precondition: is_rational().
  cln::cl_RA rational_value() const;
  /// The value on machine words, on the basis of N elements (word_number.hpp): overflowed
  /// unless it is in the fast form with no part outside that basis (N = 1: rational; N = 4: no
  /// t; N = 8: any fast form).
  template <std::size_t N>
  word_number<N> words() const;
  /// The value of w (precondition: w.fits(), else std::logic_error), reduced, held in
  /// whichever form fits.
  template <std::size_t N, typename Word>
  static exact from_words(const word_number<N, Word>& w);
  /// The value num / den on the fast form's basis (den > 0, else std::domain_error; reduced
  /// here, held in whichever form fits).
  static exact from_parts(const std::array<std::int64_t, 8>& num, std::int64_t den);
  /// -1, 0 or +1, decided exactly (the value is known to be non-zero before any rounding).
  int sign() const;
  double to_double() const;

  /// The canonical form: terms by increasing radicand, plain before nested, over one common
  /// denominator, e.g. "0", "-1", "1/2", "sqrt(2)/2", "-sqrt(3)/3", "(sqrt(2) + sqrt(6))/4",
  /// "sqrt(2 + sqrt(2))/2". SymPy and Maxima both parse it.
  std::string to_string() const;
  /// Appends to_string() to out.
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

  /// Equal values have one representation (see fast_), so this compares representations.
  friend bool operator==(const exact& a, const exact& b) {
    if (!a.general_.empty_handle() || !b.general_.empty_handle()) return general_equal(a, b);
    return a.fast_ == b.fast_;
  }
  /// A total order on representations (not on values): for maps and sorting, never for math.
  friend bool representation_less(const exact& a, const exact& b);
  /// A hash of the representation: equal values hash alike (each has one representation).
  std::size_t representation_hash() const;
  friend bool operator!=(const exact& a, const exact& b) { return !(a == b); }

  /// The fast form's limit: every numerator and the denominator have at most this many bits.
  /// So the product of two fast forms always fits the wide word (2 * 56 + 6 <= 126 bits, see
  /// word_number), and the fast arithmetic never needs CLN.
  static constexpr int fast_bits = 56;
  static_assert(2 * fast_bits + word_number<8>::product_bits + 1 <= word_number<8, int128>::capacity,
                "fast forms multiply and add on the wide word");

 private:
  using fast_form = detail::fast_form;
  /// The general form: the term map, shared (a value never changes once built, so copies cost
  /// a reference count).
  using general_form = detail::shared_terms;

  /// Whether parts of these bit lengths fit the fast form, for a value made from CLN numbers
  /// (to_fast). A value made on words is held to the same limit by reduce_into(..., fast_bits)
  /// (from_wide_words): both test "bit length at most fast_bits", so that a value the fast
  /// form can hold is always held in it, however it was made.
  static bool fits_fast_form(int num_bits, int den_bits) { return num_bits <= fast_bits && den_bits <= fast_bits; }
  static exact from_wide_words(const word_number<8, std::int64_t>& w);
  static exact from_wide_words(const word_number<8, int128>& w);
  static bool general_equal(const exact& a, const exact& b);  ///< == of two general forms
  /// Appends the canonical string of a fast form to out (exact_printing.cpp caches them).
  static void append_fast(const fast_form& f, std::string& out);
  static bool to_fast(const std::map<radical, cln::cl_RA>& terms, fast_form& out);
  friend exact rational(long p, long q);
  void set_terms(std::map<radical, cln::cl_RA> terms);  ///< stores in the fast form when it can
  void set_large_integer(long value);                   ///< an integer beyond fast_bits
  const fast_form* fast() const { return general_.empty_handle() ? &fast_ : nullptr; }
  /// Holds f (reduced, within fast_bits).
  void set_fast(const fast_form& f) {
    general_ = general_form();
    fast_ = f;
  }
  /// Holds terms in the general form (precondition: the fast form cannot hold them).
  void set_general(std::map<radical, cln::cl_RA> terms);
  /// The term map of a value in the general form (precondition: !in_fast_form()).
  const std::map<radical, cln::cl_RA>& general() const { return general_.terms(); }

  // Two members and no union, so that copying, moving and destroying stay the compiler's
  // plain member-wise code. Exactly one representation per value: a value the fast form can
  // hold (fits_fast_form) is held in fast_ with general_ empty; every other value in general_,
  // with fast_ left 0 (so that a moved-from value, whose general_ is empty, is 0).
  fast_form fast_;
  general_form general_;
};

template <std::size_t N>
word_number<N> exact::words() const {
  const fast_form* f = fast();
  if (f == nullptr) return word_number<N>::overflowed();
  typename word_number<N>::numerators num{};
  for (std::size_t k = 0; k < 8; ++k) {
    if (k < N) {
      num[k] = f->num[k];
    } else if (f->num[k] != 0) {
      return word_number<N>::overflowed();
    }
  }
  return word_number<N>(num, f->den);
}

template <std::size_t N, typename Word>
exact exact::from_words(const word_number<N, Word>& w) {
  if (!w.fits()) throw std::logic_error("exact::from_words(): the words overflowed");
  if constexpr (N == 1 && std::is_same_v<Word, std::int64_t>) {
    // An integer (every entry of a quarter-turn product) is already in lowest terms.
    if (w.den() == 1) return exact(static_cast<long>(w.num()[0]));
  }
  if constexpr (N == 8) {
    return from_wide_words(w);
  } else {
    typename word_number<8, Word>::numerators num{};
    for (std::size_t k = 0; k < N; ++k) num[k] = w.num()[k];
    return from_wide_words(word_number<8, Word>(num, w.den()));
  }
}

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
