/// @file
/// Products of numerators on the fixed basis of Q(sqrt 2, sqrt 3, t), t = sqrt(2 + sqrt 2),
/// written out once for every machine-word arithmetic here (exact's fast form, the grid sums,
/// the word-sized checks of matrices, quaternions and axis-angle pairs).
#pragma once

#include <array>
#include <cstdint>

namespace rotproof::basis {

/// (a0 + a1 sqrt 2 + a2 sqrt 3 + a3 sqrt 6)(b0 + ...): sqrt 2 sqrt 3 = sqrt 6,
/// sqrt 2 sqrt 6 = 2 sqrt 3, sqrt 3 sqrt 6 = 3 sqrt 2. Each output sums products of weight at
/// most 12 in all. Acc is the accumulator (64 or 128 bits, as the caller's bounds allow).
template <typename Acc>
inline __attribute__((always_inline)) std::array<Acc, 4> multiply_plain(const std::int64_t* a, const std::int64_t* b) {
  const Acc a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
  const Acc b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  return {a0 * b0 + 2 * a1 * b1 + 3 * a2 * b2 + 6 * a3 * b3, a0 * b1 + a1 * b0 + 3 * (a2 * b3 + a3 * b2),
          a0 * b2 + a2 * b0 + 2 * (a1 * b3 + a3 * b1), a0 * b3 + a3 * b0 + a1 * b2 + a2 * b1};
}

inline bool no_nested_part(const std::array<std::int64_t, 8>& num) { return (num[4] | num[5] | num[6] | num[7]) == 0; }
inline bool no_plain_part(const std::array<std::int64_t, 8>& num) { return (num[0] | num[1] | num[2] | num[3]) == 0; }

/// The product on the basis (1, sqrt 2, sqrt 3, sqrt 6) x (1, t). With x = p + q t and
/// y = r + s t (p, q, r, s plain): x y = p r + q s (2 + sqrt 2) + (p s + q r) t. Each output
/// coefficient sums products of an x and a y coefficient of weight at most 52 in all. Only the
/// parts present are multiplied: every cosine and sine of a multiple of 7.5 degrees, and every
/// product of them, is p alone or q t alone.
template <typename Acc>
inline __attribute__((always_inline)) std::array<Acc, 8> multiply_nested(const std::array<std::int64_t, 8>& a,
                                                                        const std::array<std::int64_t, 8>& b) {
  const bool a_has_t = !no_nested_part(a);
  const bool b_has_t = !no_nested_part(b);
  if (!a_has_t && !b_has_t) {  // every 15-degree grid value
    const std::array<Acc, 4> pr = multiply_plain<Acc>(a.data(), b.data());
    return {pr[0], pr[1], pr[2], pr[3], 0, 0, 0, 0};
  }
  const bool a_has_plain = !no_plain_part(a);
  const bool b_has_plain = !no_plain_part(b);
  std::array<Acc, 8> num{};
  if (a_has_plain && b_has_plain) {
    const std::array<Acc, 4> pr = multiply_plain<Acc>(a.data(), b.data());
    for (std::size_t k = 0; k < 4; ++k) num[k] += pr[k];
  }
  if (a_has_t && b_has_t) {
    // times 2 + sqrt 2: sqrt 2 (h0, h1, h2, h3) = (2 h1, h0, 2 h3, h2)
    const std::array<Acc, 4> h = multiply_plain<Acc>(a.data() + 4, b.data() + 4);
    num[0] += 2 * h[0] + 2 * h[1];
    num[1] += 2 * h[1] + h[0];
    num[2] += 2 * h[2] + 2 * h[3];
    num[3] += 2 * h[3] + h[2];
  }
  if (a_has_plain && b_has_t) {
    const std::array<Acc, 4> ps = multiply_plain<Acc>(a.data(), b.data() + 4);
    for (std::size_t k = 0; k < 4; ++k) num[k + 4] += ps[k];
  }
  if (a_has_t && b_has_plain) {
    const std::array<Acc, 4> qr = multiply_plain<Acc>(a.data() + 4, b.data());
    for (std::size_t k = 0; k < 4; ++k) num[k + 4] += qr[k];
  }
  return num;
}

}  // namespace rotproof::basis
