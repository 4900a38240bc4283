/// @file
/// Exact 3x3 matrix arithmetic.
#include "rotproof/exact_matrix.hpp"

namespace rotproof {
namespace {
bool structural_less_entry(const exact& a, const exact& b) { return representation_less(a, b); }
}  // namespace

exact_matrix identity_matrix() {
  exact_matrix m;
  for (int i = 0; i < 3; ++i) m[i][i] = 1;
  return m;
}

exact_matrix transpose(const exact_matrix& m) {
  exact_matrix t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = m[j][i];
  return t;
}

exact_matrix operator*(const exact_matrix& a, const exact_matrix& b) {
  exact_matrix p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p[i][j] += a[i][k] * b[k][j];
  return p;
}

exact determinant(const exact_matrix& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

bool is_identity(const exact_matrix& m) { return m == identity_matrix(); }

bool structural_less::operator()(const exact_matrix& a, const exact_matrix& b) const {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      if (structural_less_entry(a[i][j], b[i][j])) return true;
      if (structural_less_entry(b[i][j], a[i][j])) return false;
    }
  }
  return false;
}

std::string to_string(const exact_vector& v) {
  return "(" + v[0].to_string() + ", " + v[1].to_string() + ", " + v[2].to_string() + ")";
}

std::string to_string(const exact_matrix& m) {
  std::string out = "[";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    out += "[" + m[i][0].to_string() + ", " + m[i][1].to_string() + ", " + m[i][2].to_string() + "]";
  }
  return out + "]";
}

}  // namespace rotproof
