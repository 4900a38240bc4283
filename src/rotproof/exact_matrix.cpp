/// @file
/// Exact 3x3 matrix arithmetic.
#include "rotproof/exact_matrix.hpp"

#include "rotproof/word_number.hpp"

#include <algorithm>
#include <cstdint>

namespace rotproof {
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
  // Rational matrices (every quarter-turn one: the group tables multiply hundreds) on words,
  // each entry made exact once; any other, or one whose words overflow, in exact arithmetic.
  std::array<std::array<word_number<1>, 3>, 3> x;
  std::array<std::array<word_number<1>, 3>, 3> y;
  bool on_words = true;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      x[i][j] = a[i][j].words<1>();
      y[i][j] = b[i][j].words<1>();
      on_words = on_words && x[i][j].fits() && y[i][j].fits();
    }
  if (on_words) {
    std::array<std::array<word_number<1>, 3>, 3> w;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        w[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j] + x[i][2] * y[2][j];
        on_words = on_words && w[i][j].fits();
      }
    if (on_words) {
      exact_matrix p;
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) p[i][j] = exact::from_words(w[i][j]);
      return p;
    }
  }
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

std::optional<bool> rotation_on_words(const exact_matrix& m) {
  std::array<std::array<word_number<4>, 3>, 3> n;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      n[i][j] = m[i][j].words<4>();
      if (!n[i][j].fits()) return std::nullopt;
    }
  // (R^T R)_ij = sum_r n_ri n_rj: the upper triangle decides (R^T R is symmetric).
  const word_number<4> one = word_number<4>::integer(1);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i; j < 3; ++j) {
      const word_number<4> dot = n[0][i] * n[0][j] + n[1][i] * n[1][j] + n[2][i] * n[2][j];
      const word_number<4> off = i == j ? dot - one : dot;
      if (!off.fits()) return std::nullopt;
      if (!off.is_zero()) return false;
    }
  // R is orthogonal now, so its rows satisfy r0 x r1 = det(R) r2, and r2 is a unit vector: det R
  // = 1 exactly when one component of r0 x r1 equals that of r2 where r2's is not 0 (two
  // products instead of the determinant's nine).
  for (std::size_t i = 0; i < 3; ++i) {
    if (n[2][i].is_zero()) continue;
    const std::size_t j = (i + 1) % 3, l = (i + 2) % 3;
    const word_number<4> off = n[0][j] * n[1][l] - n[0][l] * n[1][j] - n[2][i];
    if (!off.fits()) return std::nullopt;
    return off.is_zero();
  }
  return false;  // unreachable: a row of an orthogonal matrix is not zero
}

bool structural_less::operator()(const exact_matrix& a, const exact_matrix& b) const {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      // Most compared entries are equal (equality is the cheaper test), so one order test
      // decides at the first that differs.
      if (!(a[i][j] == b[i][j])) return representation_less(a[i][j], b[i][j]);
    }
  }
  return false;
}

std::size_t structural_hash::operator()(const exact_matrix& m) const {
  std::size_t h = 0;
  for (const auto& row : m)
    for (const exact& e : row) h = h * 31 + e.representation_hash();
  return h;
}

std::string to_string(const exact_vector& v) {
  std::string out = "(";
  for (std::size_t i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    v[i].append_to(out);
  }
  return out + ")";
}

void append_to(std::string& out, const exact_matrix& m) {
  // In place: certificates print every grid matrix (13,824 at step 15).
  out += '[';
  for (std::size_t i = 0; i < 3; ++i) {
    out += i > 0 ? ", [" : "[";
    for (std::size_t j = 0; j < 3; ++j) {
      if (j > 0) out += ", ";
      m[i][j].append_to(out);
    }
    out += ']';
  }
  out += ']';
}

std::string to_string(const exact_matrix& m) {
  std::string out;
  out.reserve(160);
  append_to(out, m);
  return out;
}

}  // namespace rotproof
