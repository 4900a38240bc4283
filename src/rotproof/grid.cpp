/// @file
/// Grid enumeration, exact evaluation, and grouping of equal matrices.
#include "rotproof/grid.hpp"

#include "rotproof/polynomial_matrix.hpp"

#include <algorithm>
#include <mutex>
#include <unordered_map>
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

std::shared_ptr<const std::vector<grid_point>> shared_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step) {
  static std::mutex guard;
  static std::vector<GiNaC::ex> last_key;
  static int last_step = 0;
  static std::shared_ptr<const std::vector<grid_point>> last;
  std::vector<GiNaC::ex> key = expression_key(m, sym);
  const std::lock_guard<std::mutex> lock(guard);
  const bool same = last && last_step == step && key.size() == last_key.size() &&
                    std::equal(key.begin(), key.end(), last_key.begin(),
                               [](const GiNaC::ex& a, const GiNaC::ex& b) { return a.is_equal(b); });
  if (!same) {
    last = std::make_shared<const std::vector<grid_point>>(evaluate_grid(m, sym, step));
    last_key = std::move(key);
    last_step = step;
  }
  return last;
}

std::vector<matrix_class> distinct_matrices(const std::vector<grid_point>& points) {
  // Equal exact values have equal representations, so hashing and comparing representations
  // identifies them. The set holds indices into points (no matrix copies); the classes come out
  // in order of first appearance, whatever the hash.
  const auto hash = [&points](std::size_t i) { return structural_hash()(points[i].matrix); };
  const auto equal = [&points](std::size_t i, std::size_t j) { return points[i].matrix == points[j].matrix; };
  std::unordered_map<std::size_t, std::size_t, decltype(hash), decltype(equal)> seen(points.size(), hash, equal);
  std::vector<matrix_class> classes;
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto [it, inserted] = seen.emplace(i, classes.size());
    if (inserted) classes.push_back({points[i].matrix, {}});
    classes[it->second].triples.push_back(points[i].degrees);
  }
  for (auto& c : classes) std::sort(c.triples.begin(), c.triples.end());
  return classes;
}

}  // namespace rotproof
