/// @file
/// Stress angle triples: near and at the poles, half turns, signed permutations, near identity.
#include "validate/stress_vectors.hpp"

#include "validate/euler_decode.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rotproof::validate {
namespace {

// A triple decoded from a matrix (degrees), snapped to the 15-degree lattice when it lies
// within rounding of it, so that lattice rows get exact references.
std::array<double, 3> decoded_degrees(const fast_convention& fc, const mat3& m) {
  std::array<double, 3> a = angles_from_matrix(fc, m);
  for (double& x : a) {
    x /= degrees_to_radians;
    const double snapped = 15 * std::round(x / 15);
    if (std::fabs(x - snapped) < 1e-9) x = snapped == -180 ? 180 : snapped + 0.0;  // (-180, 180], no -0
  }
  return a;
}

// The half turn about the axis n: (2 n n^T - |n|^2 I) / |n|^2, one division per entry so that
// integer axes give exact entries (a half turn about a face diagonal is a signed permutation).
mat3 half_turn(const std::array<double, 3>& n) {
  const double norm2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  mat3 m{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m[3 * r + c] = (2 * n[r] * n[c] - (r == c ? norm2 : 0)) / norm2;
  return m;
}

}  // namespace

std::vector<stress_case> stress_cases(const convention& conv) {
  const fast_convention fc = make_fast_convention(conv);
  const bool proper = conv.is_proper_euler();
  std::vector<stress_case> out;
  // (pole, the inward direction): Tait-Bryan +-90, proper Euler 0 and 180.
  const std::array<std::array<double, 2>, 2> poles =
      proper ? std::array<std::array<double, 2>, 2>{{{0, 1}, {180, -1}}} : std::array<std::array<double, 2>, 2>{{{90, -1}, {-90, 1}}};
  // On the 15-degree lattice, so that the pole rows get exact references (entries exactly 0).
  const std::array<std::array<double, 2>, 3> outer{{{30, 45}, {-120, 75}, {150, -165}}};
  for (int k = 1; k <= 9; ++k) {
    const double distance = std::pow(10.0, -k);
    for (const auto& [pole, inward] : poles)
      for (const auto& [first, third] : outer)
        out.push_back({fmt::format("near-pole-1e-{}", k), {first, pole + inward * distance, third}});
  }
  for (const auto& [pole, inward] : poles) {
    for (const auto& [first, third] : outer) out.push_back({"pole", {first, pole, third}});
    out.push_back({"pole", {45, pole, 0}});
  }
  // Half turns (quaternion w = 0): about the axes, the face diagonals, and a few skew axes.
  const std::array<std::array<double, 3>, 13> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 0}, {1, 0, 1},
                                                    {1, 0, -1}, {0, 1, 1}, {0, 1, -1}, {1, 1, 1}, {1, 2, 3},
                                                    {-2, 1, 0.5}, {0.6, 0.8, 0}}};
  for (const auto& n : axes) out.push_back({"half-turn", decoded_degrees(fc, half_turn(n))});
  // The 24 signed permutation matrices with determinant +1, in a fixed order.
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      mat3 m{};
      for (std::size_t r = 0; r < 3; ++r) m[3 * r + static_cast<std::size_t>(p[r])] = (signs >> r) & 1 ? -1 : 1;
      if (determinant(m) > 0) out.push_back({"signed-permutation", decoded_degrees(fc, m)});
    }
  for (int k : {3, 6, 9}) {
    const double d = std::pow(10.0, -k);
    const std::string family = fmt::format("near-identity-1e-{}", k);
    // Proper Euler's middle angle lives in [0, 180]: tiny rotations keep it non-negative.
    const double mid = proper ? d : -d;
    for (const std::array<double, 3>& a : {std::array<double, 3>{d, 0, 0}, {0, d, 0}, {0, 0, d}, {d, mid, d}})
      out.push_back({family, a});
  }
  return out;
}

}  // namespace rotproof::validate
