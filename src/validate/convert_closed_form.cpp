/// @file
/// The decoder's formulas on exact entries, each angle kept as the lattice value or its formula.
#include "validate/convert_closed_form.hpp"

#include "rotproof/angles.hpp"

#include <cmath>

namespace rotproof::validate {
namespace {

int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }

// Whether an angle (degrees, from doubles of exact values: error far below 1e-9) can be a
// multiple of 15 at all. Only the answer "no" is taken from it: a failing lattice search costs
// 24 exact products, and most angles of a lattice rotation in another convention are off it.
bool near_lattice(double degrees) { return std::fabs(degrees / 15.0 - std::round(degrees / 15.0)) < 1e-7; }

constexpr double degrees_per_radian = 57.295779513082320876798;

closed_angle atan2_of(const exact& y, const exact& x) {
  if (near_lattice(std::atan2(y.to_double(), x.to_double()) * degrees_per_radian))
    if (const std::optional<int> d = atan2_degrees(y, x)) return {d, ""};
  return {std::nullopt, "atan2(" + y.to_string() + ", " + x.to_string() + ")"};
}

closed_angle asin_of(const exact& s) {
  if (near_lattice(std::asin(std::fmax(-1.0, std::fmin(1.0, s.to_double()))) * degrees_per_radian))
    if (const std::optional<int> d = asin_degrees(s)) return {d, ""};
  return {std::nullopt, "asin(" + s.to_string() + ")"};
}

closed_angle acos_of(const exact& c) {
  if (near_lattice(std::acos(std::fmax(-1.0, std::fmin(1.0, c.to_double()))) * degrees_per_radian))
    if (const std::optional<int> d = acos_degrees(c)) return {d, ""};
  return {std::nullopt, "acos(" + c.to_string() + ")"};
}

// R = R_i(a) R_j(b) R_k(c) (k = i for proper Euler); c = 0 when singular. first_negated: the
// first angle's sign flipped (atan2(-y, x); the caller knows it is not 180).
std::array<closed_angle, 3> decode_intrinsic(const exact_matrix& m, const std::array<axis, 3>& seq, bool singular,
                                             bool first_negated = false) {
  const int i = static_cast<int>(seq[0]), j = static_cast<int>(seq[1]), k = 3 - i - j;
  const exact e = parity(i, j);
  const auto at = [&](int r, int c) { return m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]; };
  const exact sign = first_negated ? -1 : 1;
  if (seq[0] == seq[2]) {
    if (singular) return {atan2_of(sign * e * at(k, j), at(j, j)), acos_of(at(i, i)), closed_angle{0, ""}};
    return {atan2_of(at(j, i), -e * at(k, i)), acos_of(at(i, i)), atan2_of(at(i, j), e * at(i, k))};
  }
  if (singular) return {atan2_of(sign * e * at(k, j), at(j, j)), asin_of(e * at(i, k)), closed_angle{0, ""}};
  return {atan2_of(-e * at(j, k), at(k, k)), asin_of(e * at(i, k)), atan2_of(-e * at(i, j), at(i, i))};
}

}  // namespace

std::array<closed_angle, 3> closed_form_angles(const exact_matrix& active, const convention& c, bool singular) {
  const exact_matrix m = c.passive ? transpose(active) : active;
  if (c.kind == frame::intrinsic) return decode_intrinsic(m, c.sequence, singular);
  if (!singular) {
    const std::array<closed_angle, 3> r = decode_intrinsic(m, {c.sequence[2], c.sequence[1], c.sequence[0]}, false);
    return {r[2], r[1], r[0]};
  }
  // As euler.cpp: the transpose decoded in the convention's own order, its first angle negated
  // (off the lattice it is not 180, so -x stays in (-180, 180)), the middle negated unless 180.
  std::array<closed_angle, 3> t = decode_intrinsic(transpose(m), c.sequence, true, true);
  if (t[0].degrees) t[0].degrees = wrap_degrees(*t[0].degrees);  // lattice: to_canonical_angles covers it
  if (t[1].degrees && *t[1].degrees != 180) t[1].degrees = -*t[1].degrees;
  return t;
}

}  // namespace rotproof::validate
