/// @file
/// Classification, composition table and conjugacy classes of finite rotation groups.
#include "rotproof/group.hpp"

#include <map>
#include <set>

namespace rotproof {
namespace {

// Equal exact values have equal representations, so the structural order finds a matrix.
using matrix_index = std::map<exact_matrix, int, structural_less>;

matrix_index index_by_key(const std::vector<exact_matrix>& m) {
  matrix_index index;
  for (std::size_t i = 0; i < m.size(); ++i) index.emplace(m[i], static_cast<int>(i));
  return index;
}

}  // namespace

rotation_kind classify(const axis_angle& rotation) {
  int non_zero = 0;
  for (const exact& c : rotation.axis) non_zero += c.is_zero() ? 0 : 1;
  if (!rotation.angle_known || !(rotation.root == exact(1))) return {"other", "other"};
  const int angle = rotation.angle_degrees;
  if (angle == 0) return {"identity", "none"};
  if (non_zero == 1 && angle == 180) return {"face half-turn", "face"};
  if (non_zero == 1 && angle == 90) return {"face quarter-turn", "face"};
  if (non_zero == 2 && angle == 180) return {"edge half-turn", "edge"};
  if (non_zero == 3 && angle == 120) return {"vertex third-turn", "vertex"};
  return {"other", "other"};
}

std::vector<std::vector<int>> composition_table(const std::vector<exact_matrix>& m) {
  const matrix_index index = index_by_key(m);
  std::vector<std::vector<int>> table(m.size(), std::vector<int>(m.size(), 0));
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = 0; j < m.size(); ++j) {
      const auto it = index.find(m[i] * m[j]);
      table[i][j] = it == index.end() ? 0 : it->second + 1;
    }
  }
  return table;
}

std::vector<std::vector<int>> conjugacy_classes(const std::vector<exact_matrix>& m) {
  const matrix_index index = index_by_key(m);
  std::vector<int> class_of(m.size(), -1);
  std::vector<std::vector<int>> classes;
  for (std::size_t g = 0; g < m.size(); ++g) {
    if (class_of[g] >= 0) continue;
    std::set<int> members;
    // For rotations the inverse is the transpose: h g h^-1 = h g h^T.
    for (const exact_matrix& h : m) {
      const auto it = index.find(h * m[g] * transpose(h));
      if (it != index.end()) members.insert(it->second);
    }
    const int id = static_cast<int>(classes.size());
    for (const int k : members) class_of[static_cast<std::size_t>(k)] = id;
    classes.emplace_back(members.begin(), members.end());
  }
  return classes;
}

}  // namespace rotproof
