/// @file
/// Products of numerators on the fixed basis of Q(sqrt 2, sqrt 3, t), t = sqrt(2 + sqrt 2):
/// the multiplication table, written out once, for word_number (the only caller, which checks
/// beforehand that no sum overflows).
#pragma once

#include <array>
#include <cstddef>

namespace rotproof::basis {

/// The largest sum of the absolute weights of the products that make one output coefficient:
/// for the plain basis (1, sqrt 2, sqrt 3, sqrt 6), 1 + 2 + 3 + 6 = 12; for the nested basis
/// (that times (1, t)), 52 (see multiply_nested); for the rationals alone, 1. An output is
/// then below weight * max|a| * max|b| in magnitude.
template <std::size_t N>
constexpr int total_weight = N == 1 ? 1 : N == 4 ? 12 : 52;

/// (a0 + a1 sqrt 2 + a2 sqrt 3 + a3 sqrt 6)(b0 + ...): sqrt 2 sqrt 3 = sqrt 6,
/// sqrt 2 sqrt 6 = 2 sqrt 3, sqrt 3 sqrt 6 = 3 sqrt 2.
template <typename Word>
inline __attribute__((always_inline)) std::array<Word, 4> multiply_plain(const Word* a, const Word* b) {
  const Word a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
  const Word b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  return {a0 * b0 + 2 * a1 * b1 + 3 * a2 * b2 + 6 * a3 * b3, a0 * b1 + a1 * b0 + 3 * (a2 * b3 + a3 * b2),
          a0 * b2 + a2 * b0 + 2 * (a1 * b3 + a3 * b1), a0 * b3 + a3 * b0 + a1 * b2 + a2 * b1};
}

template <typename Word>
inline bool no_nested_part(const std::array<Word, 8>& num) {
  return num[4] == 0 && num[5] == 0 && num[6] == 0 && num[7] == 0;
}
template <typename Word>
inline bool no_plain_part(const std::array<Word, 8>& num) {
  return num[0] == 0 && num[1] == 0 && num[2] == 0 && num[3] == 0;
}

/// The product on the basis (1, sqrt 2, sqrt 3, sqrt 6) x (1, t). With x = p + q t and
/// y = r + s t (p, q, r, s plain): x y = p r + q s (2 + sqrt 2) + (p s + q r) t. Each output
/// coefficient sums products of an x and a y coefficient of weight at most 52 in all (12 for
/// p r, 40 for q s times (2 + sqrt 2)), and every partial sum is bounded by the same. Only the
/// parts present are multiplied: every cosine and sine of a multiple of 7.5 degrees, and every
/// product of them, is p alone or q t alone.
template <typename Word>
inline __attribute__((always_inline)) std::array<Word, 8> multiply_nested(const std::array<Word, 8>& a,
                                                                         const std::array<Word, 8>& b) {
  const bool a_has_t = !no_nested_part(a);
  const bool b_has_t = !no_nested_part(b);
  if (!a_has_t && !b_has_t) {  // every 15-degree grid value
    const std::array<Word, 4> pr = multiply_plain<Word>(a.data(), b.data());
    return {pr[0], pr[1], pr[2], pr[3], 0, 0, 0, 0};
  }
  const bool a_has_plain = !no_plain_part(a);
  const bool b_has_plain = !no_plain_part(b);
  std::array<Word, 8> num{};
  if (a_has_plain && b_has_plain) {
    const std::array<Word, 4> pr = multiply_plain<Word>(a.data(), b.data());
    for (std::size_t k = 0; k < 4; ++k) num[k] += pr[k];
  }
  if (a_has_t && b_has_t) {
    // times 2 + sqrt 2: sqrt 2 (h0, h1, h2, h3) = (2 h1, h0, 2 h3, h2)
    const std::array<Word, 4> h = multiply_plain<Word>(a.data() + 4, b.data() + 4);
    num[0] += 2 * h[0] + 2 * h[1];
    num[1] += 2 * h[1] + h[0];
    num[2] += 2 * h[2] + 2 * h[3];
    num[3] += 2 * h[3] + h[2];
  }
  if (a_has_plain && b_has_t) {
    const std::array<Word, 4> ps = multiply_plain<Word>(a.data(), b.data() + 4);
    for (std::size_t k = 0; k < 4; ++k) num[k + 4] += ps[k];
  }
  if (a_has_t && b_has_plain) {
    const std::array<Word, 4> qr = multiply_plain<Word>(a.data() + 4, b.data());
    for (std::size_t k = 0; k < 4; ++k) num[k + 4] += qr[k];
  }
  return num;
}

/// The product for the basis of N elements (1: the rationals, 4: plain, 8: nested).
template <std::size_t N, typename Word>
inline __attribute__((always_inline)) std::array<Word, N> multiply(const std::array<Word, N>& a,
                                                                  const std::array<Word, N>& b) {
  if constexpr (N == 1) {
    return {a[0] * b[0]};
  } else if constexpr (N == 4) {
    return multiply_plain<Word>(a.data(), b.data());
  } else {
    static_assert(N == 8, "the basis has 1, 4 or 8 elements");
    return multiply_nested<Word>(a, b);
  }
}

}  // namespace rotproof::basis
