/// @file
/// Theorem twenty-four: the 64 grid matrices are exactly the 24 signed permutation matrices of
/// determinant +1 (the rotations of the cube), none missing.
#include "proof_support.hpp"

#include "rotproof/grid.hpp"

#include <algorithm>
#include <map>

namespace rotproof {
namespace {

// All 48 signed permutation matrices, keeping those of determinant +1 (24 of them).
std::vector<exact_matrix> cube_rotations() {
  std::vector<exact_matrix> out;
  std::array<int, 3> perm{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      exact_matrix m;
      for (int row = 0; row < 3; ++row) m[row][perm[row]] = (signs >> row & 1) ? -1 : 1;
      if (determinant(m) == exact(1)) out.push_back(m);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

}  // namespace

certificate prove_twenty_four(const proof_input& in) {
  certificate c;
  c.name = "twenty-four";
  c.statement = "the 64 grid combinations give exactly 24 distinct matrices, and these are exactly "
                "the 24 signed permutation matrices of determinant +1";
  c.method = "group the exact grid matrices by equality, enumerate the 48 signed permutation "
             "matrices, keep those of determinant +1, and compare the two sets";
  const std::vector<grid_point> grid = evaluate_grid(in.rotation, in.sym, 90);
  const std::vector<matrix_class> classes = distinct_matrices(grid);
  const std::vector<exact_matrix> cube = cube_rotations();
  c.steps.push_back({"distinct matrices among the 64 combinations", std::to_string(classes.size())});
  c.steps.push_back({"signed permutation matrices of determinant +1", std::to_string(cube.size())});

  std::map<std::string, bool> cube_keys;  // key -> reached by the grid
  for (const auto& m : cube) cube_keys.emplace(to_string(m), false);
  std::string extra;
  for (const auto& cls : classes) {
    auto it = cube_keys.find(to_string(*cls.matrix));
    if (it == cube_keys.end()) {
      if (extra.empty()) {
        extra = to_string(*cls.matrix) + " (reached by " + describe_angles(in.conv, cls.triples.front()) +
                ") is not a signed permutation matrix of determinant +1";
      }
    } else {
      it->second = true;
    }
  }
  std::string missing;
  int reached = 0;
  for (const auto& [key, hit] : cube_keys) {
    if (hit) ++reached;
    else if (missing.empty()) missing = key + " is reached by no grid combination";
  }
  c.steps.push_back({"cube rotations reached by the grid", std::to_string(reached) + " of 24"});
  c.steps.push_back({"grid matrices outside the cube rotations", extra.empty() ? "none" : extra});

  if (classes.size() == 24 && extra.empty() && missing.empty()) {
    c.outcome = verdict::proven;
  } else {
    c.outcome = verdict::refuted;
    c.counterexample = !extra.empty()   ? extra
                       : !missing.empty() ? missing
                                          : std::to_string(classes.size()) + " distinct matrices, not 24";
  }
  return c;
}

}  // namespace rotproof
