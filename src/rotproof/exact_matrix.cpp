/// @file
/// Exact 3x3 matrix arithmetic.
#include "rotproof/exact_matrix.hpp"

#include "rotproof/basis_product.hpp"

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

namespace {

// The entries as machine integers when every one is a small integer (see exact::small_integer).
bool small_integers(const exact_matrix& m, std::array<std::array<long, 3>, 3>& out) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!m[i][j].small_integer(out[i][j])) return false;
  return true;
}

}  // namespace

exact_matrix operator*(const exact_matrix& a, const exact_matrix& b) {
  // Quarter-turn matrices (the group tables multiply hundreds) are integer: on machine words
  // the product costs a twentieth. Entries below 2^27 give sums below 2^56, well inside long.
  std::array<std::array<long, 3>, 3> x{};
  std::array<std::array<long, 3>, 3> y{};
  if (small_integers(a, x) && small_integers(b, y)) {
    exact_matrix p;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) p[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j] + x[i][2] * y[2][j];
    return p;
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

namespace {

using plain = std::array<std::int64_t, 4>;  // a + b sqrt(2) + c sqrt(3) + d sqrt(6)

inline __attribute__((always_inline)) plain times(const plain& a, const plain& b) {
  return basis::multiply_plain<std::int64_t>(a.data(), b.data());
}

// The value as n / 2^exponent when it lies in Q(sqrt(2), sqrt(3)) over a power of two.
bool dyadic_plain(const exact& value, plain& n, int& exponent) {
  std::array<std::int64_t, 8> num{};
  if (!value.dyadic_parts(num, exponent) || !basis::no_nested_part(num)) return false;
  n = {num[0], num[1], num[2], num[3]};
  return true;
}

plain plus(const plain& a, const plain& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }
plain minus(const plain& a, const plain& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]}; }

}  // namespace

std::optional<bool> rotation_on_words(const exact_matrix& m) {
  // Every entry as n / 2^k over one common k (the largest of the entries' own exponents).
  std::array<std::array<plain, 3>, 3> n{};
  std::array<std::array<int, 3>, 3> exponent{};
  int k = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      if (!dyadic_plain(m[i][j], n[i][j], exponent[i][j])) return std::nullopt;
      k = std::max(k, exponent[i][j]);
    }
  if (k > 14) return std::nullopt;
  // Scaled numerators below 2^14: a Gram entry sums 3 products of weight at most 12 (below
  // 2^34), a cross-product component is a difference of two (below 2^33), and 2^(2k), 2^k n2_i
  // are at most 2^28. Nothing overflows 64 bits.
  constexpr std::int64_t limit = std::int64_t{1} << 14;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::int64_t& c : n[i][j]) {
        // Bounded before the shift, so that the shift itself cannot overflow.
        const std::int64_t bound = limit >> (k - exponent[i][j]);
        if (c >= bound || c <= -bound) return std::nullopt;
        c *= std::int64_t{1} << (k - exponent[i][j]);
      }
  // (R^T R)_ij = sum_r n_ri n_rj / 2^(2k): the upper triangle decides (R^T R is symmetric).
  const plain one{std::int64_t{1} << (2 * k), 0, 0, 0};
  const plain zero{0, 0, 0, 0};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i; j < 3; ++j) {
      const plain dot = plus(plus(times(n[0][i], n[0][j]), times(n[1][i], n[1][j])), times(n[2][i], n[2][j]));
      if (dot != (i == j ? one : zero)) return false;
    }
  // R is orthogonal now, so its rows satisfy r0 x r1 = det(R) r2, and r2 is a unit vector: det R
  // = 1 exactly when one component of r0 x r1 equals that of r2 where r2's is not 0 (two
  // products instead of the determinant's nine). In numerators: (n0 x n1)_i = 2^k det n2_i.
  for (std::size_t i = 0; i < 3; ++i) {
    if (n[2][i] == zero) continue;
    const std::size_t j = (i + 1) % 3, l = (i + 2) % 3;
    const plain cross = minus(times(n[0][j], n[1][l]), times(n[0][l], n[1][j]));
    plain scaled = n[2][i];
    for (std::int64_t& c : scaled) c *= std::int64_t{1} << k;  // below 2^28
    return cross == scaled;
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
