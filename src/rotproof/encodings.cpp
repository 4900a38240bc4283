/// @file
/// Quaternion and axis-angle construction, canonical signs, and conversion to matrices.
#include "rotproof/encodings.hpp"

#include "rotproof/angles.hpp"
#include "rotproof/word_number.hpp"
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <optional>
#include <string>
#include <stdexcept>

namespace rotproof {

quaternion canonical_sign(const quaternion& q) {
  for (const exact* c : {&q.w, &q.x, &q.y, &q.z}) {
    if (c->is_zero()) continue;
    if (c->sign() > 0) return q;
    return quaternion{-q.w, -q.x, -q.y, -q.z};
  }
  return q;
}

namespace {

// x on machine words (word_number.hpp): overflowed unless x is in the fast form, with no t for
// N = 4. Every check below then runs on words and falls back to exact arithmetic only when a
// word overflowed.
template <std::size_t N>
word_number<N> word_of(const exact& x) {
  return x.words<N>();
}

template <std::size_t N>
word_number<N> twice(const word_number<N>& a) {
  return a.twice();
}

// a == b as values, or nullopt when either did not fit.
template <std::size_t N>
std::optional<bool> same_value(const word_number<N>& a, const word_number<N>& b) {
  const word_number<N> d = a - b;
  if (!d.fits()) return std::nullopt;
  return d.is_zero();
}

// (w, x, y, z) times the elementary quaternion (c, s e) about one axis, written out for exact
// values and for machine words alike: the product of (w, v) and (c, s e) is (c w - s v.e,
// c v + s w e + s v x e), so 8 products instead of the 16 of a general product (which would
// multiply by the two zero components too).
template <typename V>
std::array<V, 4> times_elementary(const std::array<V, 4>& q, axis about, const V& c, const V& s) {
  const V cw = c * q[0], cx = c * q[1], cy = c * q[2], cz = c * q[3];
  const V sw = s * q[0], sx = s * q[1], sy = s * q[2], sz = s * q[3];
  switch (about) {
    case axis::x: return {cw - sx, cx + sw, cy + sz, cz - sy};  // v x e_x = (0, z, -y)
    case axis::y: return {cw - sy, cx - sz, cy + sw, cz + sx};  // v x e_y = (-z, 0, x)
    case axis::z: return {cw - sz, cx + sy, cy - sx, cz + sw};  // v x e_z = (y, -x, 0)
  }
  throw std::invalid_argument("times_elementary(): unknown axis");
}

// The product on machine words when q, c and s lie in Q(sqrt 2, sqrt 3, t) over a power of two
// (every half-angle quaternion of the 15-degree lattice), each component made exact once at the
// end instead of normalised after each of the 12 operations; in exact arithmetic otherwise.
quaternion times_elementary(const quaternion& q, axis about, const exact& c, const exact& s) {
  using word = word_number<8>;
  const std::array<word, 4> out = times_elementary<word>(
      {word_of<8>(q.w), word_of<8>(q.x), word_of<8>(q.y), word_of<8>(q.z)}, about, word_of<8>(c), word_of<8>(s));
  if (std::all_of(out.begin(), out.end(), [](const word& v) { return v.fits(); })) {
    std::array<exact, 4> parts;
    for (std::size_t k = 0; k < 4; ++k) parts[k] = exact::from_words(out[k]);
    return quaternion{parts[0], parts[1], parts[2], parts[3]};
  }
  const std::array<exact, 4> p = times_elementary<exact>({q.w, q.x, q.y, q.z}, about, c, s);
  return quaternion{p[0], p[1], p[2], p[3]};
}

// The elementary quaternion about one axis on its own.
quaternion elementary_quaternion(axis about, const exact& c, const exact& s) {
  quaternion q{c, 0, 0, 0};
  if (about == axis::x) q.x = s;
  if (about == axis::y) q.y = s;
  if (about == axis::z) q.z = s;
  return q;
}

// Same composition order as the matrices (see rotation_matrix): intrinsic q1 q2 q3,
// extrinsic q3 q2 q1, each q the half-angle quaternion of one elementary rotation.
std::array<std::size_t, 3> composition_order(const convention& conv) {
  return conv.kind == frame::intrinsic ? std::array<std::size_t, 3>{0, 1, 2} : std::array<std::size_t, 3>{2, 1, 0};
}

// The product of the first two elementary quaternions in composition order.
quaternion first_two(const convention& conv, const std::array<int, 3>& degrees) {
  const std::array<std::size_t, 3> order = composition_order(conv);
  const quaternion first = elementary_quaternion(conv.sequence[order[0]], cos_half_degrees(degrees[order[0]]),
                                                 sin_half_degrees(degrees[order[0]]));
  return times_elementary(first, conv.sequence[order[1]], cos_half_degrees(degrees[order[1]]),
                          sin_half_degrees(degrees[order[1]]));
}

// first_two(conv, degrees) times the last elementary quaternion; conjugated when passive
// (the inverse rotation).
quaternion finish(const convention& conv, const quaternion& first_two, const std::array<int, 3>& degrees) {
  const std::size_t last = composition_order(conv)[2];
  const quaternion active = times_elementary(first_two, conv.sequence[last], cos_half_degrees(degrees[last]),
                                             sin_half_degrees(degrees[last]));
  return conv.passive ? quaternion{active.w, -active.x, -active.y, -active.z} : active;
}

}  // namespace

quaternion from_euler(const convention& conv, const std::array<int, 3>& degrees) {
  return finish(conv, first_two(conv, degrees), degrees);
}

void from_euler_each(const convention& conv, const std::vector<std::array<int, 3>>& triples,
                     const std::function<quaternion&(std::size_t)>& slot) {
  const std::array<std::size_t, 3> order = composition_order(conv);
  // One representative triple per pair of first-composed angles, and each triple's pair.
  std::map<std::array<int, 2>, std::size_t> pair_index;
  std::vector<std::size_t> representative;
  std::vector<std::size_t> pair_of(triples.size());
  for (std::size_t i = 0; i < triples.size(); ++i) {
    const auto [it, inserted] = pair_index.emplace(std::array<int, 2>{triples[i][order[0]], triples[i][order[1]]}, representative.size());
    if (inserted) representative.push_back(i);
    pair_of[i] = it->second;
  }
  std::vector<quaternion> prefix(representative.size());
  parallel_for(prefix.size(), 16, [&](std::size_t p) { prefix[p] = first_two(conv, triples[representative[p]]); });
  parallel_for(triples.size(), 64, [&](std::size_t i) { slot(i) = finish(conv, prefix[pair_of[i]], triples[i]); });
}

exact_matrix to_matrix(const quaternion& q) {
  // The nine products once each (the usual formula names each twice).
  const exact xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const exact xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const exact wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const exact two = 2;
  exact_matrix m;
  m[0][0] = exact(1) - two * (yy + zz);
  m[0][1] = two * (xy - wz);
  m[0][2] = two * (xz + wy);
  m[1][0] = two * (xy + wz);
  m[1][1] = exact(1) - two * (xx + zz);
  m[1][2] = two * (yz - wx);
  m[2][0] = two * (xz - wy);
  m[2][1] = two * (yz + wx);
  m[2][2] = exact(1) - two * (xx + yy);
  return m;
}

void append_axis_component(std::string& out, const axis_angle& aa, int i) {
  const exact& c = aa.axis[static_cast<std::size_t>(i)];
  if (aa.root == exact(1) || c.is_zero()) {
    c.append_to(out);
    return;
  }
  out += '(';
  c.append_to(out);
  out += ")*sqrt(";
  aa.root.append_to(out);
  out += ')';
}

namespace {

// The factor sigma of K(axis) in Rodrigues' formula as to_matrix uses it, R = I + sigma K(a) +
// (1 - cos t) r K(a)^2 for the axis n = a sqrt(r): sin(t) sqrt(r). That is 0 for a half turn,
// sin(t) on the lattice (r = 1), sqrt(1 - cos^2 t) off it when that is rational (r = 1), and r
// otherwise (then sqrt(r) = sin t). nullopt when r = 1 and sin^2 t is irrational (no such pair).
std::optional<exact> rodrigues_sine(const axis_angle& aa) {
  if (aa.cos_angle == exact(-1)) return exact(0);
  if (aa.root != exact(1)) return aa.root;
  if (aa.angle_known) return sin_degrees(aa.angle_degrees);  // >= 0 on [0, 180]
  const exact s2 = exact(1) - aa.cos_angle * aa.cos_angle;
  if (!s2.is_rational()) return std::nullopt;
  return exact::sqrt_of(s2.rational_value());
}

}  // namespace

std::optional<bool> unit_and_rebuilds_on_words(const axis_angle& aa, const exact_matrix& m) {
  // A zero root, or a "known" angle off the lattice (to_matrix would throw), is left to exact
  // arithmetic, which spells out what is wrong.
  if (aa.root.is_zero() || (aa.angle_known && aa.angle_degrees % 15 != 0)) return std::nullopt;
  const std::optional<exact> sine = rodrigues_sine(aa);
  if (!sine) return std::nullopt;
  // to_matrix's entries m_ij = sigma K(a)_ij + (1 - c) r a_i a_j, m_ii = 1 - (1 - c) r (a_j^2 +
  // a_k^2) and the length r |a|^2 = 1, multiplied by mu^2 r (any mu != 0), read with b = mu r a,
  // R = mu^2 r and S = mu sigma: R m_ij - S K(b)_ij = (1 - c) b_i b_j, R (m_ii - 1) = -(1 - c)
  // (b_j^2 + b_k^2), |b|^2 = R. mu is chosen so that b lies in the fast form over a power of two:
  // 1 for a root (r a clears the large odd denominators of an off-lattice axis) or a zero sine,
  // sigma when r = 1 (sin(t) a is half the antisymmetric part of m: no sqrt(3)/3 as at 60
  // degrees, and no sqrt(21)/7 as off the lattice, where sigma itself is sqrt(15)/8).
  const exact& r = aa.root;
  const exact& sigma = *sine;
  const bool by_sine = r == exact(1) && !sigma.is_zero();
  const exact& mu_r = by_sine ? sigma : r;  // mu r
  const exact_vector b{mu_r * aa.axis[0], mu_r * aa.axis[1], mu_r * aa.axis[2]};
  const exact sigma_squared = by_sine ? sigma * sigma : exact();
  const exact& big_r = by_sine ? sigma_squared : r;
  const exact& big_s = by_sine ? sigma_squared : sigma;
  using word = word_number<4>;
  const word rw = word_of<4>(big_r);
  const word one_minus_c = word_of<4>(exact(1) - aa.cos_angle);
  const word one = word_of<4>(exact(1));
  const word s = word_of<4>(big_s);
  const std::array<word, 3> bw{word_of<4>(b[0]), word_of<4>(b[1]), word_of<4>(b[2])};
  // Each product once: the squares serve the length and the diagonal, and the pair (i, j),
  // (j, i) shares b_i b_j and S K(b)_ij (K(b)_ji = -K(b)_ij).
  const std::array<word, 3> square{bw[0] * bw[0], bw[1] * bw[1], bw[2] * bw[2]};
  std::optional<bool> same = same_value(square[0] + square[1] + square[2], rw);
  const word zero;
  for (std::size_t i = 0; i < 3 && same == true; ++i) {
    const std::size_t p = (i + 1) % 3, q = (i + 2) % 3;
    same = same_value(rw * (word_of<4>(m[i][i]) - one), zero - one_minus_c * (square[p] + square[q]));
  }
  // K(b)_ij for i < j: K(b)_01 = -b_2, K(b)_02 = b_1, K(b)_12 = -b_0.
  constexpr std::array<std::array<std::size_t, 2>, 3> pairs{{{0, 1}, {0, 2}, {1, 2}}};
  const std::array<word, 3> k_upper{zero - bw[2], bw[1], zero - bw[0]};
  for (std::size_t n = 0; n < 3 && same == true; ++n) {
    const std::size_t i = pairs[n][0], j = pairs[n][1];
    const word product = one_minus_c * (bw[i] * bw[j]);
    const word sk = s * k_upper[n];
    same = same_value(rw * word_of<4>(m[i][j]) - sk, product);
    if (same == true) same = same_value(rw * word_of<4>(m[j][i]) + sk, product);
  }
  return same;
}

std::optional<bool> unit_and_rebuilds_on_words(const quaternion& q, const exact_matrix& m) {
  using word = word_number<8>;
  const word w = word_of<8>(q.w), x = word_of<8>(q.x), y = word_of<8>(q.y), z = word_of<8>(q.z);
  const word one = word_of<8>(exact(1));
  const std::optional<bool> unit = same_value(w * w + x * x + y * y + z * z, one);
  if (!unit) return std::nullopt;
  if (!*unit) return false;
  // The entries of to_matrix(quaternion), in the same formula.
  const word xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z;
  const word wx = w * x, wy = w * y, wz = w * z;
  const std::array<std::array<word, 3>, 3> r{{{one - twice(yy + zz), twice(xy - wz), twice(xz + wy)},
                                              {twice(xy + wz), one - twice(xx + zz), twice(yz - wx)},
                                              {twice(xz - wy), twice(yz + wx), one - twice(xx + yy)}}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const std::optional<bool> same = same_value(r[i][j], word_of<8>(m[i][j]));
      if (!same) return std::nullopt;
      if (!*same) return false;
    }
  return true;
}

std::string axis_component(const axis_angle& aa, int i) {
  std::string out;
  append_axis_component(out, aa, i);
  return out;
}

exact_matrix to_matrix(const axis_angle& aa) {
  // Rodrigues with the axis n = a sqrt(r): R = I + sin(t) sqrt(r) K(a) + (1 - cos(t)) r K(a)^2.
  // With r = 1, sin(t) = sqrt(1 - cos^2 t) is rational there; otherwise sqrt(r) = sin(t)
  // (or t = 180 and sin(t) = 0), so every coefficient stays in the field.
  const exact& x = aa.axis[0];
  const exact& y = aa.axis[1];
  const exact& z = aa.axis[2];
  const exact_matrix k{{{0, -z, y}, {z, 0, -x}, {-y, x, 0}}};
  const exact one_minus_c = exact(1) - aa.cos_angle;
  const std::optional<exact> sine = rodrigues_sine(aa);
  if (!sine) throw std::invalid_argument("to_matrix(axis_angle): sin^2 is irrational but root is 1");
  const exact& s_root = *sine;
  // K(a)^2 = a a^T - |a|^2 I for every a, so with w = (1 - cos t) r the entries are
  // 1 - w (a_j^2 + a_k^2) on the diagonal and w a_i a_j + sin(t) sqrt(r) K_ij off it: the same
  // matrix as I + ... + w K^2 from a third of the products.
  const exact w = one_minus_c * aa.root;
  const exact_vector a{x, y, z};
  const exact_vector square{x * x, y * y, z * z};
  exact_matrix r;
  for (std::size_t i = 0; i < 3; ++i) {
    r[i][i] = exact(1) - w * (square[(i + 1) % 3] + square[(i + 2) % 3]);
    for (std::size_t j = i + 1; j < 3; ++j) {
      const exact wa = w * (a[i] * a[j]);
      r[i][j] = wa + s_root * k[i][j];
      r[j][i] = wa + s_root * k[j][i];
    }
  }
  return r;
}

namespace {

// sqrt(d) as an exact number when d is rational (then the root folds into the axis).
bool fold_root(const exact& d, exact& root_value) {
  if (!d.is_rational()) return false;
  root_value = exact::sqrt_of(d.rational_value());
  return true;
}

// 1 / (2 sin(degrees)) for a multiple of 15 degrees strictly between 0 and 180, from a table
// made once (an inverse costs a few field products; the step-15 table needs one per orientation).
const exact& half_inverse_sine(int degrees) {
  static const std::array<exact, 13> table = [] {
    std::array<exact, 13> t{};
    for (int k = 1; k < 12; ++k) t[static_cast<std::size_t>(k)] = (exact(2) * sin_degrees(15 * k)).inverse();
    return t;
  }();
  if (degrees <= 0 || degrees >= 180 || degrees % 15 != 0)
    throw std::invalid_argument("half_inverse_sine(): " + std::to_string(degrees) + " is not strictly between 0 and 180");
  return table[static_cast<std::size_t>(degrees / 15)];
}

void make_first_nonzero_positive(exact_vector& v) {
  for (const exact& c : v) {
    if (c.is_zero()) continue;
    if (c.sign() < 0)
      for (exact& d : v) d = -d;
    return;
  }
}

// What the angle's cosine alone decides: the lattice angle, if any, and off the lattice the
// root of the axis and the factor 1 / (2 sin t) (folded into the axis when sin t is rational),
// or 1 / (2 sin^2 t) with root sin^2 t. A table has thousands of axes and a few hundred angles:
// kept per thread (searches and inverses are most of the work), up to a bound so that a long
// validate run cannot grow it without end.
struct cosine_facts {
  std::optional<int> angle;
  exact root = 1;
  exact scale;  ///< v times this is the axis, v the antisymmetric part of R as a vector
};

cosine_facts facts_of(const exact& c) {
  cosine_facts f;
  f.angle = acos_degrees(c);
  if (c == exact(1) || c == exact(-1)) return f;  // no sine to divide by
  if (f.angle) {
    // sin(angle) is exact in the field for every multiple of 15 degrees, so the unit axis is
    // too (even where sin^2 is irrational, as at 15 and 75 degrees).
    f.scale = half_inverse_sine(*f.angle);
    return f;
  }
  const exact s2 = exact(1) - c * c;
  exact s;
  if (fold_root(s2, s)) {
    f.scale = (exact(2) * s).inverse();
  } else {
    f.root = s2;  // n = v / (2 sqrt(s2)) = (v / (2 s2)) sqrt(s2)
    f.scale = (exact(2) * s2).inverse();
  }
  return f;
}

// The facts of c, from a per-thread cache when c has been seen: returned by value, so that
// nothing the caller holds depends on the cache's later state.
cosine_facts cached_facts_of(const exact& c) {
  struct hash {
    std::size_t operator()(const exact& x) const { return x.representation_hash(); }
  };
  constexpr std::size_t bound = 4096;
  thread_local std::unordered_map<exact, cosine_facts, hash> cache;
  const auto found = cache.find(c);
  if (found != cache.end()) return found->second;
  cosine_facts facts = facts_of(c);
  // The root is copied into the axis-angle pair, which other threads read: only a root in the
  // fast form (no reference-counted CLN number) may be shared that way, so any other is made
  // afresh for each pair (no such root arises on the lattice).
  if (!facts.root.in_fast_form() || !c.in_fast_form()) return facts;
  if (cache.size() >= bound) cache.clear();
  return cache.emplace(c, std::move(facts)).first->second;
}

}  // namespace

axis_angle to_axis_angle(const exact_matrix& m) {
  const exact trace = m[0][0] + m[1][1] + m[2][2];
  axis_angle aa;
  aa.cos_angle = (trace - exact(1)) * rational(1, 2);  // trace = 1 + 2 cos(angle)
  const cosine_facts facts = cached_facts_of(aa.cos_angle);
  aa.angle_known = facts.angle.has_value();
  aa.angle_degrees = facts.angle.value_or(0);
  if (aa.cos_angle == exact(1)) {
    aa.axis = {1, 0, 0};  // any axis; (1, 0, 0) by convention
    return aa;
  }
  if (aa.cos_angle == exact(-1)) {
    // R = 2 n n^T - I: n_i^2 = (R_ii + 1) / 2 and n_i n_j = R_ij / 2; start from the largest
    // diagonal entry so that n_i is not zero.
    int i = 0;
    for (int k = 1; k < 3; ++k)
      if ((m[k][k] - m[i][i]).sign() > 0) i = k;
    const exact d = (m[i][i] + exact(1)) * rational(1, 2);
    exact ni;
    if (fold_root(d, ni)) {
      for (int j = 0; j < 3; ++j) aa.axis[j] = j == i ? ni : m[i][j] * (exact(2) * ni).inverse();
    } else {
      // n = a sqrt(d) with a_i = 1 and a_j = R_ij / (2 d).
      aa.root = d;
      for (int j = 0; j < 3; ++j) aa.axis[j] = j == i ? exact(1) : m[i][j] * (exact(2) * d).inverse();
    }
    make_first_nonzero_positive(aa.axis);
    return aa;
  }
  // The antisymmetric part of R is sin(angle) K: v = 2 sin(angle) n.
  const exact_vector v{m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]};
  aa.root = facts.root;
  aa.axis = {v[0] * facts.scale, v[1] * facts.scale, v[2] * facts.scale};
  return aa;
}

}  // namespace rotproof
