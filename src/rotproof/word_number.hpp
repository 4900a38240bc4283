/// @file
/// Checked arithmetic on machine words for values of Q(sqrt 2, sqrt 3, t), t = sqrt(2 + sqrt 2):
/// the one place that decides whether a sum or a product fits a word. exact's fast form, the
/// encodings, rotation_on_words and on_grid all compute with it.
#pragma once

#include "rotproof/basis_product.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace rotproof {

__extension__ typedef __int128 int128;  ///< the wide word, for products of two fast forms
__extension__ typedef unsigned __int128 uint128;

namespace words {

/// |n| as an unsigned word of the same width (defined for the most negative value too).
template <typename Word>
constexpr auto magnitude(Word n) {
  using U = std::conditional_t<sizeof(Word) == 16, uint128, std::uint64_t>;
  return n < 0 ? U{0} - static_cast<U>(n) : static_cast<U>(n);
}

/// The number of bits of u (0 for 0).
template <typename U>
constexpr int bit_length(U u) {
  if constexpr (sizeof(U) == 16) {
    const auto high = static_cast<std::uint64_t>(u >> 64);
    return high != 0 ? 128 - __builtin_clzll(high) : bit_length(static_cast<std::uint64_t>(u));
  } else {
    return u == 0 ? 0 : 64 - __builtin_clzll(static_cast<std::uint64_t>(u));
  }
}

/// The bit length of the largest magnitude in num.
template <typename Word, std::size_t N>
constexpr int bit_length(const std::array<Word, N>& num) {
  decltype(magnitude(Word{})) bits = 0;
  for (const Word n : num) bits |= magnitude(n);  // OR: the same bit length as the maximum
  return bit_length(bits);
}

/// The number of trailing zero bits of u != 0.
template <typename U>
constexpr int trailing_zeros(U u) {
  if constexpr (sizeof(U) == 16) {
    const auto low = static_cast<std::uint64_t>(u);
    return low != 0 ? __builtin_ctzll(low) : 64 + __builtin_ctzll(static_cast<std::uint64_t>(u >> 64));
  } else {
    return __builtin_ctzll(static_cast<std::uint64_t>(u));
  }
}

/// gcd of two non-negative words, binary: no division, so powers of two (the grid's
/// denominators) cost a few shifts.
template <typename U>
constexpr U gcd(U a, U b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = trailing_zeros(a | b);
  a >>= trailing_zeros(a);
  do {
    b >>= trailing_zeros(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

}  // namespace words

/// (num[0] e_0 + ... + num[N-1] e_{N-1}) / den on machine words, den > 0; the basis e is (1)
/// for N = 1, (1, sqrt 2, sqrt 3, sqrt 6) for N = 4, and that times (1, t) for N = 8.
///
/// Each value carries upper bounds on the bit length of its numerators and of its denominator,
/// exact when it is made from numbers and derived per operation from the operands' bounds
/// before anything is computed. When a result's bound passes `capacity`, the result is not
/// computed but marked overflowed, and so is everything made from it: no operation can
/// overflow, and a caller asks fits() once, at the end of a whole computation.
template <std::size_t N, typename Word = std::int64_t>
class word_number {
  static_assert(N == 1 || N == 4 || N == 8, "the basis has 1, 4 or 8 elements");
  static_assert(std::is_same_v<Word, std::int64_t> || std::is_same_v<Word, int128>, "64 or 128 bits");

 public:
  using numerators = std::array<Word, N>;
  /// The largest bit length a numerator or the denominator may have: one below the word's
  /// value bits, so that a sum or a difference of two values within it is still a word.
  static constexpr int capacity = 8 * static_cast<int>(sizeof(Word)) - 2;
  /// A product's numerators are below total_weight * 2^(a bits + b bits): this many bits more.
  static constexpr int product_bits = N == 1 ? 0 : N == 4 ? 4 : 6;
  static_assert(basis::total_weight<N> <= (1 << product_bits), "product_bits covers the weights");

  /// Zero.
  word_number() = default;
  /// num / den; overflowed when den is not positive or a part passes capacity.
  word_number(const numerators& num, Word den) : num_(num), den_(den) {
    bits_ = words::bit_length(num_);
    den_bits_ = words::bit_length(words::magnitude(den_));
    fits_ = den_ > 0 && bits_ <= capacity && den_bits_ <= capacity;
  }
  /// An integer.
  static word_number integer(Word n) {
    numerators num{};
    num[0] = n;
    return word_number(num, 1);
  }

  /// False once any operation that made this value could have overflowed.
  bool fits() const { return fits_; }
  /// The numerators and the denominator (meaningful when fits()).
  const numerators& num() const { return num_; }
  Word den() const { return den_; }
  /// Zero, as a value (precondition: fits()).
  bool is_zero() const {
    return std::all_of(num_.begin(), num_.end(), [](Word n) { return n == 0; });
  }

  word_number operator-() const {
    word_number r = *this;
    for (Word& n : r.num_) n = -n;  // magnitudes below 2^capacity: no overflow
    return r;
  }

  // Inlined: the grid's sums and the encodings' checks are chains of these on small values,
  // where a call per operation would cost more than the operation.
  friend inline __attribute__((always_inline)) word_number operator+(const word_number& a, const word_number& b) {
    return sum<false>(a, b);
  }
  friend inline __attribute__((always_inline)) word_number operator-(const word_number& a, const word_number& b) {
    return sum<true>(a, b);
  }

  friend inline __attribute__((always_inline)) word_number operator*(const word_number& a, const word_number& b) {
    word_number p = overflowed();
    p.bits_ = a.bits_ + b.bits_ + product_bits;
    p.den_bits_ = a.den_bits_ + b.den_bits_;
    if (!a.fits_ || !b.fits_ || p.bits_ > capacity || p.den_bits_ > capacity) return p;
    p.num_ = basis::multiply<N, Word>(a.num_, b.num_);
    p.den_ = a.den_ * b.den_;
    p.fits_ = true;
    return p;
  }

  /// 2 a: one factor 2 less in the denominator, or the numerators doubled when it is odd.
  word_number twice() const {
    word_number r = *this;
    if (!fits_) return r;
    if ((den_ & 1) == 0) {
      r.den_ = den_ / 2;
      r.den_bits_ = words::bit_length(words::magnitude(r.den_));
      return r;
    }
    r.bits_ = bits_ + 1;
    r.fits_ = r.bits_ <= capacity;
    if (r.fits_)
      for (Word& n : r.num_) n *= 2;
    return r;
  }

  /// The value in lowest terms written to num / den (64-bit words), true when every part
  /// then has at most max_bits bits (and at most 62); false, with num and den unspecified,
  /// otherwise. Precondition: fits(). For a caller that keeps the parts in a form of its own.
  bool reduce_into(std::array<std::int64_t, N>& num, std::int64_t& den, int max_bits) const {
    max_bits = std::min(max_bits, 62);
    int n_bits = 0;
    int d_bits = 0;
    if constexpr (std::is_same_v<Word, std::int64_t>) {
      reduce_into(num, den, n_bits, d_bits);  // straight into the caller's words
      return n_bits <= max_bits && d_bits <= max_bits;
    } else {
      numerators n;
      Word d;
      reduce_into(n, d, n_bits, d_bits);
      if (n_bits > max_bits || d_bits > max_bits) return false;
      for (std::size_t k = 0; k < N; ++k) num[k] = static_cast<std::int64_t>(n[k]);
      den = static_cast<std::int64_t>(d);
      return true;
    }
  }

  /// The same value on the wider word (the bounds carry over).
  word_number<N, int128> widened() const {
    if (!fits_) return word_number<N, int128>::overflowed();
    typename word_number<N, int128>::numerators wide{};
    for (std::size_t k = 0; k < N; ++k) wide[k] = num_[k];
    return word_number<N, int128>(wide, den_);
  }

  /// A value that does not fit (what an overflowing operation gives).
  static word_number overflowed() {
    word_number r;
    r.fits_ = false;
    return r;
  }

 private:
  // a + b, or a - b: over one denominator when they share it, else over den_a den_b / g.
  template <bool subtract>
  static inline __attribute__((always_inline)) word_number sum(const word_number& a, const word_number& b) {
    word_number s = overflowed();
    if (!a.fits_ || !b.fits_) return s;
    if (a.den_ == b.den_) {
      s.bits_ = std::max(a.bits_, b.bits_) + 1;
      s.den_bits_ = a.den_bits_;
      if (s.bits_ > capacity) return s;
      for (std::size_t k = 0; k < N; ++k) s.num_[k] = subtract ? a.num_[k] - b.num_[k] : a.num_[k] + b.num_[k];
      s.den_ = a.den_;
      s.fits_ = true;
      return s;
    }
    // a/da + b/db = (a (db/g) + b (da/g)) / (da db / g)
    using U = decltype(words::magnitude(Word{}));
    const auto da = static_cast<U>(a.den_);
    const auto db = static_cast<U>(b.den_);
    Word fa;
    Word fb;
    int fa_bits;
    int fb_bits;
    if ((da & (da - 1)) == 0 && (db & (db - 1)) == 0) {
      // Two powers of two (the grid's denominators): the smaller is the gcd, and the
      // factors are powers of two, found without a division.
      const int shift = words::trailing_zeros(db) - words::trailing_zeros(da);
      fa = Word{1} << (shift > 0 ? shift : 0);
      fb = Word{1} << (shift < 0 ? -shift : 0);
      fa_bits = (shift > 0 ? shift : 0) + 1;
      fb_bits = (shift < 0 ? -shift : 0) + 1;
    } else {
      const auto g = static_cast<Word>(words::gcd(da, db));
      fa = b.den_ / g;
      fb = a.den_ / g;
      fa_bits = words::bit_length(static_cast<U>(fa));
      fb_bits = words::bit_length(static_cast<U>(fb));
    }
    s.bits_ = std::max(a.bits_ + fa_bits, b.bits_ + fb_bits) + 1;
    s.den_bits_ = a.den_bits_ + fa_bits;
    if (s.bits_ > capacity || s.den_bits_ > capacity) return s;
    for (std::size_t k = 0; k < N; ++k)
      s.num_[k] = subtract ? a.num_[k] * fa - b.num_[k] * fb : a.num_[k] * fa + b.num_[k] * fb;
    s.den_ = a.den_ * fa;
    s.fits_ = true;
    return s;
  }

  // Lowest terms into out_num / out_den with their exact bit lengths.
  void reduce_into(numerators& out_num, Word& out_den, int& out_bits, int& out_den_bits) const {
    using U = decltype(words::magnitude(Word{}));
    U all = 0;  // the OR of the magnitudes: zero when all are, and their lowest common bit
    for (const Word n : num_) all |= words::magnitude(n);
    if (all == 0) {
      out_num = numerators{};
      out_den = 1;
      out_bits = 0;
      out_den_bits = 1;
      return;
    }
    const auto den = static_cast<U>(den_);
    if ((den & (den - 1)) == 0) {
      // A power of two (every cosine of the grid): the gcd is the lowest bit set in any part,
      // and dividing by it is an exact shift, so it keeps the sign.
      const int shift = words::trailing_zeros(all | den);
      out_den = den_ >> shift;
      for (std::size_t k = 0; k < N; ++k) out_num[k] = num_[k] >> shift;
      out_bits = words::bit_length(all >> shift);
    } else {
      U g = den;
      for (const Word n : num_)
        if (n != 0 && g != 1) g = words::gcd(g, words::magnitude(n));
      const auto d = static_cast<Word>(g);
      out_den = den_ / d;
      for (std::size_t k = 0; k < N; ++k) out_num[k] = num_[k] / d;
      out_bits = words::bit_length(out_num);  // exact: the fast form's fit test reads it
    }
    out_den_bits = words::bit_length(static_cast<U>(out_den));
  }

  template <std::size_t, typename>
  friend class word_number;

  numerators num_{};
  Word den_ = 1;
  int bits_ = 0;      ///< every |num_[k]| < 2^bits_
  int den_bits_ = 1;  ///< den_ < 2^den_bits_
  bool fits_ = true;
};

}  // namespace rotproof
