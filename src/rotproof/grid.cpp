/// @file
/// Grid enumeration, exact evaluation, and grouping of equal matrices.
#include "rotproof/grid.hpp"

#include "rotproof/polynomial_matrix.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace rotproof {

std::vector<std::array<int, 3>> grid_triples(int step) {
  if (step <= 0 || step % 15 != 0 || 360 % step != 0) {
    throw std::invalid_argument("grid_triples(): step " + std::to_string(step) +
                                " must be a multiple of 15 that divides 360");
  }
  std::vector<std::array<int, 3>> triples;
  for (int a = 0; a < 360; a += step)
    for (int b = 0; b < 360; b += step)
      for (int c = 0; c < 360; c += step) triples.push_back({a, b, c});
  return triples;
}

std::vector<grid_point> evaluate_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step) {
  const std::vector<std::array<int, 3>> triples = grid_triples(step);
  std::vector<exact_matrix> matrices = polynomial_matrix(m, sym).on_grid(step);
  std::vector<grid_point> points;
  points.reserve(triples.size());
  for (std::size_t i = 0; i < triples.size(); ++i) points.push_back({triples[i], std::move(matrices[i])});
  return points;
}

std::vector<matrix_class> distinct_matrices(const std::vector<grid_point>& points) {
  // Equal exact values have equal representations, so a structural order identifies them.
  std::map<exact_matrix, std::size_t, structural_less> seen;
  std::vector<matrix_class> classes;
  for (const auto& p : points) {
    auto [it, inserted] = seen.emplace(p.matrix, classes.size());
    if (inserted) classes.push_back({p.matrix, {}});
    classes[it->second].triples.push_back(p.degrees);
  }
  for (auto& c : classes) std::sort(c.triples.begin(), c.triples.end());
  return classes;
}

}  // namespace rotproof
