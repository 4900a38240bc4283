/// @file
/// Internal to exact's files: the term map of the general form, the fast form's basis as
/// radicals, and the few term-map operations more than one of those files needs.
#pragma once

#include "rotproof/exact.hpp"

#include <cln/rational.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>

namespace rotproof::exact_terms {

using term_map = std::map<radical, cln::cl_RA>;

/// The fast form's basis: index r + 4 n stands for sqrt(radicands[r]) * t^n.
constexpr std::array<unsigned long, 4> radicands{1, 2, 3, 6};

/// The basis element of the fast form's index k.
inline radical radical_of(std::size_t k) { return radical{radicands[k % 4], k >= 4}; }

/// The fast form's index of a radical, or -1 when the fast form has none for it.
inline int index_of(const radical& r) {
  for (std::size_t i = 0; i < 4; ++i)
    if (radicands[i] == r.radicand) return static_cast<int>(i + (r.nested ? 4 : 0));
  return -1;
}

/// terms[r] += coefficient, no zero coefficient kept.
inline void add_into(term_map& terms, const radical& r, const cln::cl_RA& coefficient) {
  if (cln::zerop(coefficient)) return;
  auto [it, inserted] = terms.emplace(r, coefficient);
  if (inserted) return;
  it->second = it->second + coefficient;
  if (cln::zerop(it->second)) terms.erase(it);
}

/// The basis element's value in double precision.
inline double basis_value(const radical& r) {
  static const double t = std::sqrt(2.0 + std::sqrt(2.0));
  return std::sqrt(static_cast<double>(r.radicand)) * (r.nested ? t : 1.0);
}

/// A hash of a fast form's words: each word times its own odd constant, summed (independent
/// products rather than one long chain of them), then the high bits folded down: cheap, and
/// grid values differ in many words.
inline std::size_t hash_words(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  constexpr std::array<std::uint64_t, 9> k{0x9E3779B97F4A7C15ULL, 0xC2B2AE3D27D4EB4FULL, 0x165667B19E3779F9ULL,
                                           0xD6E8FEB86659FD93ULL, 0xFF51AFD7ED558CCDULL, 0xC4CEB9FE1A85EC53ULL,
                                           0x94D049BB133111EBULL, 0xBF58476D1CE4E5B9ULL, 0x2545F4914F6CDD1DULL};
  std::uint64_t h = static_cast<std::uint64_t>(den) * k[8];
  for (std::size_t i = 0; i < 8; ++i) h += static_cast<std::uint64_t>(num[i]) * k[i];
  h ^= h >> 31;
  h *= 0x9E3779B97F4A7C15ULL;
  h ^= h >> 29;
  return static_cast<std::size_t>(h);
}

}  // namespace rotproof::exact_terms
