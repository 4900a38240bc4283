/// @file
/// convert_rotation: every representation of one rotation, exact where known, and each
/// decimal correctly rounded (recomputed at twice the precision until the rounding is certain).
#include "validate/convert.hpp"

#include "rotproof/angles.hpp"
#include "rotproof/euler.hpp"
#include "validate/convert_closed_form.hpp"
#include "validate/convert_decimal.hpp"
#include "validate/convert_source.hpp"
#include "validate/precise.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/rational_ring.h>
#include <cln/real.h>

#include <fmt/format.h>

#include <cmath>
#include <mutex>
#include <sstream>

namespace rotproof::validate {

std::string exact_angle_text(long degrees, bool radians) {
  if (!radians) return std::to_string(degrees);
  const cln::cl_RA turns = cln::cl_RA(degrees) / 180;  // the multiple of pi
  if (cln::zerop(turns)) return "0";
  const cln::cl_I p = cln::numerator(turns), q = cln::denominator(turns);
  std::string out = cln::minusp(p) ? "-" : "";
  const cln::cl_I a = cln::abs(p);
  if (a != 1) out += fmt::format("{}*", cln::cl_I_to_long(a));
  out += "pi";
  if (q != 1) out += fmt::format("/{}", cln::cl_I_to_long(q));
  return out;
}

namespace {

// c * pi as a SymPy-readable string.
std::string pi_multiple_text(const exact& c) {
  if (c.is_zero()) return "0";
  if (c.is_rational()) {
    const cln::cl_RA r = c.rational_value();
    const cln::cl_I p = cln::numerator(r), q = cln::denominator(r);
    std::ostringstream out;
    if (p == -1) out << "-";
    else if (p != 1) out << p << "*";
    out << "pi";
    if (q != 1) out << "/" << q;
    return out.str();
  }
  return "(" + c.to_string() + ")*pi";
}

// One output number: exact (coefficient * pi^pi_power, when known) and the way to compute it.
struct slot {
  std::string exact_text;
  std::optional<exact> value;  // exact value, times pi when times_pi
  bool times_pi = false;
};

// The entry whose value +-1 marks the convention's singularity: the sine (Tait-Bryan) or cosine
// (proper Euler) of the middle angle, up to sign, in the matrix the decoder reads.
template <class M, class T>
T pole_entry(const M& active, const convention& c, T (*at)(const M&, int, int)) {
  const bool t = c.passive;
  const auto get = [&](int r, int col) { return t ? at(active, col, r) : at(active, r, col); };
  const std::array<axis, 3> seq = c.kind == frame::intrinsic ? c.sequence
                                                             : std::array<axis, 3>{c.sequence[2], c.sequence[1], c.sequence[0]};
  const int i = static_cast<int>(seq[0]), j = static_cast<int>(seq[1]), k = 3 - i - j;
  return c.is_proper_euler() ? get(i, i) : get(i, k);
}

exact exact_at(const exact_matrix& m, int r, int c) { return m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]; }
cln::cl_R real_at(const real_matrix& m, int r, int c) { return m[static_cast<std::size_t>(3 * r + c)]; }

int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }

// Numeric canonical decoding, the formulas of euler.hpp in CLN (angles in degrees). singular
// is decided by the caller; at a singularity the third angle is exactly 0 and the middle exact.

std::array<cln::cl_R, 3> decode_intrinsic(const real_matrix& m, const std::array<axis, 3>& seq, bool singular,
                                          const cln::cl_R& to_degrees) {
  const int i = static_cast<int>(seq[0]), j = static_cast<int>(seq[1]), k = 3 - i - j;
  const int e = parity(i, j);
  const auto at = [&](int r, int c) { return m[static_cast<std::size_t>(3 * r + c)]; };
  using hp = high_precision;
  if (seq[0] == seq[2]) {
    if (singular) {
      const cln::cl_R b = cln::plusp(at(i, i)) ? 0 : 180;
      return {hp::atan2(e * at(k, j), at(j, j)) * to_degrees, b, 0};
    }
    return {hp::atan2(at(j, i), -e * at(k, i)) * to_degrees,
            hp::atan2(hp::sqrt(at(i, j) * at(i, j) + at(i, k) * at(i, k)), at(i, i)) * to_degrees,
            hp::atan2(at(i, j), e * at(i, k)) * to_degrees};
  }
  if (singular) {
    const cln::cl_R b = cln::plusp(e * at(i, k)) ? 90 : -90;
    return {hp::atan2(e * at(k, j), at(j, j)) * to_degrees, b, 0};
  }
  return {hp::atan2(-e * at(j, k), at(k, k)) * to_degrees,
          hp::atan2(e * at(i, k), hp::sqrt(at(i, i) * at(i, i) + at(i, j) * at(i, j))) * to_degrees,
          hp::atan2(-e * at(i, j), at(i, i)) * to_degrees};
}

std::array<cln::cl_R, 3> decode(const real_matrix& active, const convention& c, bool singular, const cln::cl_R& to_degrees) {
  const real_matrix m = c.passive ? real_matrix{active[0], active[3], active[6], active[1], active[4], active[7], active[2],
                                                active[5], active[8]}
                                  : active;
  if (c.kind == frame::intrinsic) return decode_intrinsic(m, c.sequence, singular, to_degrees);
  const std::array<cln::cl_R, 3> r = decode_intrinsic(m, {c.sequence[2], c.sequence[1], c.sequence[0]}, singular, to_degrees);
  if (!singular) return {r[2], r[1], r[0]};
  // As euler.cpp: decode the transpose in the convention's own order, so that t3 is the zero one.
  const real_matrix t{m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
  const std::array<cln::cl_R, 3> y = decode_intrinsic(t, c.sequence, true, to_degrees);
  cln::cl_R first = -y[0];
  if (first <= -180 + cln::expt(cln::cl_RA(10), -20)) first = first + 360;  // (-180, 180]
  const cln::cl_R middle = y[1] == 180 ? cln::cl_R(180) : cln::cl_R(-y[1]);
  return {first, middle, 0};
}

// Whether the singular family is "first + third" (R depends on a + c) or "first - third",
// decided on exact lattice matrices: R(15, b, 30) = R(45, b, 0) or R(-15, b, 0).
bool family_is_sum(const convention& c, int middle) {
  return lattice_matrix(c, {15, middle, 30}) == lattice_matrix(c, {45, middle, 0});
}

struct conventions_list {
  std::vector<convention> items;  // each of the 24 active, then passive
  conventions_list() {
    for (const convention& c : all_conventions())
      for (const bool passive : {false, true}) {
        convention copy = c;
        copy.passive = passive;
        items.push_back(copy);
      }
  }
};
const std::vector<convention>& output_conventions() {
  static const conventions_list list;
  return list.items;
}

const convention* registry_entry(const convention& c) {
  for (const convention& r : all_conventions())
    if (r.id == c.id) return &r;
  return nullptr;
}

// The exact quaternion of an exact rotation matrix when its components lie in the field:
// Shepperd's choice of the largest square, kept only when that square is a rational square-root.
std::optional<quaternion> exact_quaternion_of(const exact_matrix& m) {
  const exact quarter = rational(1, 4);
  const std::array<exact, 4> squares{(exact(1) + m[0][0] + m[1][1] + m[2][2]) * quarter,
                                     (exact(1) + m[0][0] - m[1][1] - m[2][2]) * quarter,
                                     (exact(1) - m[0][0] + m[1][1] - m[2][2]) * quarter,
                                     (exact(1) - m[0][0] - m[1][1] + m[2][2]) * quarter};
  std::size_t big = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if ((squares[k] - squares[big]).sign() > 0) big = k;
  if (!squares[big].is_rational()) return std::nullopt;
  const exact root = exact::sqrt_of(squares[big].rational_value());
  const exact inv = (exact(4) * root).inverse();
  std::array<exact, 4> q;
  q[big] = root;
  const exact d21 = m[2][1] - m[1][2], d02 = m[0][2] - m[2][0], d10 = m[1][0] - m[0][1];
  const exact s01 = m[0][1] + m[1][0], s02 = m[0][2] + m[2][0], s12 = m[1][2] + m[2][1];
  switch (big) {
    case 0: q = {root, d21 * inv, d02 * inv, d10 * inv}; break;
    case 1: q = {d21 * inv, root, s01 * inv, s02 * inv}; break;
    case 2: q = {d02 * inv, s01 * inv, root, s12 * inv}; break;
    default: q = {d10 * inv, s02 * inv, s12 * inv, root}; break;
  }
  return canonical_sign(quaternion{q[0], q[1], q[2], q[3]});
}

// Slots: 0-8 matrix, 9-12 quaternion, 13-15 axis, 16 angle, 17-19 rotvec, then 3 per convention.
constexpr std::size_t matrix_at = 0, quaternion_at = 9, axis_at = 13, angle_at = 16, rotvec_at = 17, euler_at = 20;

// The choices numeric_values makes on values within its own error of 0: the quaternion's sign
// (by the first component that is not) and the axis at angle 0. Made that close, a choice may
// change at more digits, and so may every value that follows from it.
struct numeric_doubts {
  bool sign = false;
  bool axis = false;
};

std::vector<cln::cl_R> numeric_values(const rotation_source& source, const std::vector<convention>& list,
                                      const std::vector<bool>& singular, bool radians, long digits,
                                      numeric_doubts& doubts) {
  high_precision::format = cln::float_format(digits);
  const real_matrix m = source.numeric(digits);
  high_precision::format = cln::float_format(digits);
  using hp = high_precision;
  std::vector<cln::cl_R> v(euler_at + 3 * list.size(), cln::cl_R(0));
  for (std::size_t i = 0; i < 9; ++i) v[matrix_at + i] = m[i];
  // Quaternion: Shepperd, largest square first, then the canonical sign.
  const cln::cl_R tr = m[0] + m[4] + m[8];
  const std::array<cln::cl_R, 4> sq{(1 + tr) / 4, (1 + m[0] - m[4] - m[8]) / 4, (1 - m[0] + m[4] - m[8]) / 4,
                                    (1 - m[0] - m[4] + m[8]) / 4};
  std::size_t big = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (sq[k] > sq[big]) big = k;
  const cln::cl_R root = hp::sqrt(sq[big]);
  const cln::cl_R d21 = m[7] - m[5], d02 = m[2] - m[6], d10 = m[3] - m[1];
  const cln::cl_R s01 = m[1] + m[3], s02 = m[2] + m[6], s12 = m[5] + m[7];
  const cln::cl_R f = 4 * root;
  std::array<cln::cl_R, 4> q;
  switch (big) {
    case 0: q = {root, d21 / f, d02 / f, d10 / f}; break;
    case 1: q = {d21 / f, root, s01 / f, s02 / f}; break;
    case 2: q = {d02 / f, s01 / f, root, s12 / f}; break;
    default: q = {d10 / f, s02 / f, s12 / f, root}; break;
  }
  const cln::cl_R tiny = cln::expt(cln::cl_RA(10), 15 - digits);
  for (const cln::cl_R& c : q) {
    if (cln::abs(c) <= tiny) {
      doubts.sign = doubts.sign || !cln::zerop(c);
      continue;
    }
    if (cln::minusp(c))
      for (cln::cl_R& d : q) d = -d;
    break;
  }
  for (std::size_t i = 0; i < 4; ++i) v[quaternion_at + i] = q[i];
  // Axis-angle from the canonical quaternion: angle = 2 atan2(|v|, w) in [0, 180].
  const cln::cl_R to_unit = radians ? cln::cl_R(1) : cln::cl_R(180 / hp::pi());
  const cln::cl_R s = hp::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s <= tiny) {
    v[axis_at] = 1;
    doubts.axis = doubts.axis || !cln::zerop(s);
  } else {
    const cln::cl_R angle = 2 * hp::atan2(s, q[0]) * to_unit;
    v[angle_at] = angle;
    for (std::size_t i = 0; i < 3; ++i) {
      v[axis_at + i] = q[i + 1] / s;
      v[rotvec_at + i] = angle * q[i + 1] / s;
    }
  }
  const cln::cl_R to_degrees = 180 / hp::pi();
  const cln::cl_R from_degrees = radians ? hp::pi() / 180 : cln::cl_R(1);
  for (std::size_t n = 0; n < list.size(); ++n) {
    const std::array<cln::cl_R, 3> a = decode(m, list[n], singular[n], to_degrees);
    for (std::size_t i = 0; i < 3; ++i) v[euler_at + 3 * n + i] = a[i] * from_degrees;
  }
  return v;
}

// The exact rotation of the 15-degree lattice within 1e-12 of the numeric one, if any: each
// convention's angles rounded to multiples of 15 and rebuilt exactly (near one convention's
// singularity its angles are ill-conditioned, another's are not).
std::optional<std::pair<exact_matrix, double>> nearby_lattice_rotation(const rotation_source& source) {
  const real_matrix m = source.numeric(40);
  high_precision::format = cln::float_format(40);
  const cln::cl_R to_degrees = 180 / high_precision::pi();
  for (const convention& c : all_conventions()) {
    const bool singular = cln::abs(1 - cln::abs(pole_entry(m, c, &real_at))) < cln::expt(cln::cl_RA(10), -30);
    const std::array<cln::cl_R, 3> a = decode(m, c, singular, to_degrees);
    std::array<int, 3> rounded{};
    for (std::size_t i = 0; i < 3; ++i) rounded[i] = static_cast<int>(std::lround(cln::double_approx(a[i]) / 15.0)) * 15;
    const exact_matrix l = lattice_matrix(c, rounded);
    cln::cl_R distance = 0;
    for (std::size_t i = 0; i < 9; ++i) distance = cln::max(distance, cln::abs(to_real(l[i / 3][i % 3], 40) - m[i]));
    if (distance <= cln::cl_RA(1) / cln::expt_pos(cln::cl_I(10), 12)) return std::make_pair(l, cln::double_approx(distance));
  }
  return std::nullopt;
}

std::string describe(const exact_matrix& l) {
  const axis_angle aa = to_axis_angle(l);
  if (aa.angle_known && aa.angle_degrees == 0) return "the identity";
  std::string about;
  for (int i = 0; i < 3 && about.empty(); ++i) {
    const bool only = aa.root == exact(1) && aa.axis[static_cast<std::size_t>((i + 1) % 3)].is_zero() &&
                      aa.axis[static_cast<std::size_t>((i + 2) % 3)].is_zero();
    if (only) about = std::string(aa.axis[static_cast<std::size_t>(i)].sign() < 0 ? "-" : "") + "xyz"[i];
  }
  if (about.empty()) about = "(" + axis_component(aa, 0) + ", " + axis_component(aa, 1) + ", " + axis_component(aa, 2) + ")";
  const std::string angle = aa.angle_known ? std::to_string(aa.angle_degrees) : "acos(" + aa.cos_angle.to_string() + ")";
  return angle + " degrees about " + about;
}

conversion assemble(const rotation_source& source, const std::vector<convention>& list, bool radians,
                    bool decimals_wanted) {
  // Without an exact matrix the decimals are the only values: always computed then.
  const bool with_decimals = decimals_wanted || !source.matrix;
  conversion out;
  out.radians = radians;
  out.notes = source.notes;
  std::vector<slot> slots(euler_at + 3 * list.size());
  std::vector<bool> singular(list.size(), false);
  const auto set_exact = [&](std::size_t at, const exact& value) {
    slots[at].value = value;
    slots[at].exact_text = value.to_string();
  };
  // Angles from exact degrees: in radians they are multiples of pi.
  const auto set_degrees = [&](std::size_t at, const exact& degrees) {
    if (radians) {
      slots[at].value = degrees * rational(1, 180);
      slots[at].times_pi = true;
      slots[at].exact_text = pi_multiple_text(degrees * rational(1, 180));
    } else {
      set_exact(at, degrees);
    }
  };
  if (source.matrix) {
    const exact_matrix& m = *source.matrix;
    for (std::size_t i = 0; i < 9; ++i) set_exact(matrix_at + i, m[i / 3][i % 3]);
    std::vector<std::optional<std::array<int, 3>>> angles(list.size());
    for (std::size_t n = 0; n < list.size(); ++n) {
      const exact pole = pole_entry(m, list[n], &exact_at);
      singular[n] = pole == exact(1) || pole == exact(-1);
      // The decoder's formulas on the exact entries: lattice angles as numbers, the others in
      // closed form when it is short (a long one says less than its decimal). The round-trip
      // tests check the result against the canonical ranges independently of any decoder.
      const std::array<closed_angle, 3> forms = closed_form_angles(m, list[n], singular[n]);
      if (forms[0].degrees && forms[1].degrees && forms[2].degrees)
        angles[n] = std::array<int, 3>{*forms[0].degrees, *forms[1].degrees, *forms[2].degrees};
      for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t at = euler_at + 3 * n + i;
        if (forms[i].degrees) {
          set_degrees(at, exact(static_cast<long>(*forms[i].degrees)));
        } else if (forms[i].radians_form.size() <= 60) {
          slots[at].exact_text = radians ? forms[i].radians_form : "180*" + forms[i].radians_form + "/pi";
        }
      }
    }
    std::optional<quaternion> q = source.q;
    for (std::size_t n = 0; n < list.size() && !q; ++n)
      if (angles[n]) q = canonical_sign(from_euler(list[n], *angles[n]));
    if (!q) q = exact_quaternion_of(m);
    if (q) {
      const std::array<const exact*, 4> parts{&q->w, &q->x, &q->y, &q->z};
      for (std::size_t i = 0; i < 4; ++i) set_exact(quaternion_at + i, *parts[i]);
    }
    axis_angle aa = to_axis_angle(m);
    if (aa.root != exact(1) && aa.root.is_rational()) {
      // a * sqrt(r) with r rational is a value of the field: fold the root in.
      const exact root = exact::sqrt_of(aa.root.rational_value());
      for (exact& c : aa.axis) c *= root;
      aa.root = 1;
    }
    if (aa.root == exact(1)) {
      for (std::size_t i = 0; i < 3; ++i) set_exact(axis_at + i, aa.axis[i]);
    } else {
      for (std::size_t i = 0; i < 3; ++i) slots[axis_at + i].exact_text = axis_component(aa, static_cast<int>(i));
    }
    if (aa.angle_known) {
      set_degrees(angle_at, exact(static_cast<long>(aa.angle_degrees)));
      if (aa.root == exact(1))
        for (std::size_t i = 0; i < 3; ++i) set_degrees(rotvec_at + i, exact(static_cast<long>(aa.angle_degrees)) * aa.axis[i]);
    } else {
      slots[angle_at].exact_text = (radians ? "acos(" : "180*acos(") + aa.cos_angle.to_string() + (radians ? ")" : ")/pi");
    }
  } else {
    // Transcendental entries: singular only where the pole entry is 1 to all 60 digits.
    const real_matrix m = source.numeric(60);
    for (std::size_t n = 0; n < list.size(); ++n)
      singular[n] = cln::abs(1 - cln::abs(pole_entry(m, list[n], &real_at))) < cln::expt(cln::cl_RA(10), -50);
  }
  // Decimals: every slot from its exact value when known, else from the numeric rotation; the
  // ones whose rounding is not yet certain are recomputed at twice the digits.
  std::vector<std::optional<std::string>> decimals(slots.size());
  for (long digits = 40; with_decimals; digits *= 2) {
    const bool last = digits >= 640;
    numeric_doubts doubts;
    const std::vector<cln::cl_R> numeric = numeric_values(source, list, singular, radians, digits, doubts);
    const cln::cl_R bound = cln::expt(cln::cl_RA(10), 15 - digits);
    bool done = true;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      if (decimals[k]) continue;
      // A numeric value that follows from a doubtful choice waits for more digits.
      const bool after_sign = k >= quaternion_at && k < euler_at, after_axis = k >= axis_at && k < euler_at;
      if (!slots[k].value && !last && ((doubts.sign && after_sign) || (doubts.axis && after_axis))) {
        done = false;
        continue;
      }
      cln::cl_R x = numeric[k];
      cln::cl_R b = bound;
      if (slots[k].value) {
        x = to_real(*slots[k].value, digits);
        if (slots[k].times_pi) x = x * cln::pi(cln::float_format(digits));
        if (cln::instanceof(x, cln::cl_RA_ring)) b = 0;
      }
      decimals[k] = round_to_17_digits(x, b);
      // At 640 digits a value still within the bound of 0 is 0 (a zero the numeric path cannot
      // produce exactly); any other undecided one keeps the nearest rounding.
      if (!decimals[k] && last) decimals[k] = cln::abs(x) <= b ? std::string("0") : round_to_17_digits(x, 0);
      if (!decimals[k]) done = false;
    }
    if (done || last) break;
  }
  const auto value_at = [&](std::size_t k) {
    return converted_value{slots[k].exact_text, with_decimals ? decimals[k].value_or("0") : std::string()};
  };
  for (std::size_t i = 0; i < 9; ++i) out.matrix[i] = value_at(matrix_at + i);
  for (std::size_t i = 0; i < 4; ++i) out.quaternion[i] = value_at(quaternion_at + i);
  for (std::size_t i = 0; i < 3; ++i) {
    out.axis[i] = value_at(axis_at + i);
    out.rotvec[i] = value_at(rotvec_at + i);
  }
  out.angle = value_at(angle_at);
  for (std::size_t n = 0; n < list.size(); ++n) {
    converted_euler e;
    e.conv = registry_entry(list[n]);
    e.passive = list[n].passive;
    for (std::size_t i = 0; i < 3; ++i) e.angles[i] = value_at(euler_at + 3 * n + i);
    e.singular = singular[n];
    if (e.singular) {
      const std::string& b = e.angles[1].best();
      const int middle = list[n].is_proper_euler() ? (b == "0" ? 0 : 180) : (b.front() == '-' ? -90 : 90);
      const std::array<std::string, 3>& names = list[n].angle_names;
      e.family = "any (" + names[0] + ", " + exact_angle_text(middle, radians) + ", " + names[2] + ") with " + names[0] +
                 (family_is_sum(list[n], middle) ? " + " : " - ") + names[2] + " = " + e.angles[0].best();
    }
    out.conventions.push_back(std::move(e));
  }
  return out;
}

// The conventions to give angles for, in output order: all 48, or those asked for plus the
// input's own (whose singularity the conversion reports).
std::vector<convention> wanted_conventions(const convert_request& request) {
  if (!request.only_conventions) return output_conventions();
  std::vector<convention> list;
  const auto asked = [&](const convention& c) {
    if (request.from == convert_from::euler && c.id == request.conv.id && c.passive == request.conv.passive) return true;
    for (const convention& o : *request.only_conventions)
      if (o.id == c.id && o.passive == c.passive) return true;
    return false;
  };
  for (const convention& c : output_conventions())
    if (asked(c)) list.push_back(c);
  return list;
}

}  // namespace

conversion convert_rotation(const convert_request& request) {
  const rotation_source source = make_rotation_source(request);  // may run validate (which locks CLN itself)
  const std::vector<convention> list = wanted_conventions(request);
  const std::lock_guard<std::mutex> lock(cln_mutex());
  conversion out = assemble(source, list, request.radians, request.decimals);
  if (request.from == convert_from::euler) {
    for (const converted_euler& e : out.conventions)
      if (e.conv->id == request.conv.id && e.passive == request.conv.passive) out.input_singular = e.singular;
  }
  if (!source.matrix && request.decimals && request.find_lattice) {
    if (const auto near = nearby_lattice_rotation(source)) {
      rotation_source lattice;
      lattice.matrix = near->first;
      const exact_matrix l = near->first;
      lattice.numeric = [l](long digits) {
        real_matrix r;
        for (std::size_t i = 0; i < 9; ++i) r[i] = to_real(l[i / 3][i % 3], digits);
        return r;
      };
      out.lattice = std::make_shared<const conversion>(assemble(lattice, list, request.radians, request.decimals));
      out.lattice_description = describe(l);
      out.notes.push_back(fmt::format("this is {}, rounded: the input is within {:.2g} (largest matrix entry difference) of "
                                      "that exact rotation of the 15-degree lattice, whose exact values follow",
                                      out.lattice_description, near->second));
    }
  }
  return out;
}

}  // namespace rotproof::validate
