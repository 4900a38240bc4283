/// @file
/// The writers' random angle triples: splitmix64, the same on every compiler and library.
#pragma once

#include <array>
#include <cstdint>

namespace rotproof_test {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// heading and bank in [-180, 180), attitude in [-90, 90), degrees.
inline std::array<double, 3> next_angles(std::uint64_t& state) {
  std::array<double, 3> a{};
  for (int i = 0; i < 3; ++i) {
    const double u = static_cast<double>(splitmix64(state) >> 11) * 0x1p-53;
    a[static_cast<std::size_t>(i)] = i == 1 ? -90 + 180 * u : -180 + 360 * u;
  }
  return a;
}

}  // namespace rotproof_test
