/// @file
/// The hypotheses about a failing row, tried nearest first: validity mistakes (reflection,
/// scale, normalisation), then mix-ups of convention, order, units and component order.
#include "validate/diagnosis.hpp"

#include "validate/diagnosis_context.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rotproof::validate {

void detail::diagnosis_context::screen_readings() {
  if (!s.has_angles || s.matrix_size == 0) return;
  screened = true;
  const mat3 m = matrix_of(r);
  // A little above the tolerance: the screen must never drop a reading the full check keeps.
  const double near = options.tolerance * 1.01 + 1e-12;
  for (bool deg : {false, true}) {
    const std::array<double, 3> a = radians_of(r, deg);
    std::array<std::array<mat3, 3>, 3> e;  // e[k][axis]: angle k about axis
    for (std::size_t k = 0; k < 3; ++k) {
      const double co = std::cos(a[k]), si = std::sin(a[k]);
      for (int ax = 0; ax < 3; ++ax) e[k][static_cast<std::size_t>(ax)] = elementary_matrix<double>(ax, co, si);
    }
    // Intrinsic (i, j, k): R = (E0[i] E1[j]) E2[k]; extrinsic: R = (E2[k] E1[j]) E0[i]. The
    // product in brackets serves both choices of the remaining axis; the entries of R are formed
    // only as the comparison needs them, since most readings differ at the first.
    for (bool intrinsic : {false, true})
      for (int outer = 0; outer < 3; ++outer)
        for (int j = 0; j < 3; ++j) {
          if (j == outer) continue;
          const mat3 ab = intrinsic ? matrix_product(e[0][static_cast<std::size_t>(outer)], e[1][static_cast<std::size_t>(j)])
                                    : matrix_product(e[2][static_cast<std::size_t>(outer)], e[1][static_cast<std::size_t>(j)]);
          for (int last = 0; last < 3; ++last) {
            if (last == j) continue;
            const mat3& c3 = e[intrinsic ? 2 : 0][static_cast<std::size_t>(last)];
            const auto entry = [&](std::size_t rr, std::size_t cc) {
              return ab[3 * rr] * c3[cc] + ab[3 * rr + 1] * c3[3 + cc] + ab[3 * rr + 2] * c3[6 + cc];
            };
            const std::array<int, 3> axes = intrinsic ? std::array<int, 3>{outer, j, last} : std::array<int, 3>{last, j, outer};
            for (bool passive : {false, true}) {
              bool close = true;
              for (std::size_t x = 0; x < 9 && close; ++x) {
                const double value = passive ? entry(x % 3, x / 3) : entry(x / 3, x % 3);
                close = std::fabs(value - m[x]) <= near;
              }
              if (close) near_readings.push_back(reading_index(fast_convention{axes, intrinsic, passive}, deg));
            }
          }
        }
  }
}

bool detail::diagnosis_context::disagreeing_fit(const fast_convention& f, bool deg) const {
  if (off_angles[0] && !may_fit(f, deg)) return false;  // the matrix is read with f in either case
  if (!passes(r, f, deg)) {
    // Those that agreed are checked as read now: give them the values f would expect, so that
    // only the disagreeing ones are tried against f.
    if (off_angles[0] == (s.matrix_size != 0) && off_angles[1] == s.has_quaternion && off_angles[2] == s.has_axis_angle)
      return false;  // every representation disagreed: nothing to keep
    row x = r;
    const std::array<double, 3> a = radians_of(r, deg);
    if (s.matrix_size != 0 && !off_angles[0]) set_matrix(x, matrix_from_angles(f, a));
    if (s.has_quaternion && !off_angles[1]) set_quaternion(x, quaternion_from_angles(f, a));
    if (s.has_axis_angle && !off_angles[2]) {
      const quat q = quaternion_from_angles(f, a);
      const double half = std::atan2(std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), q[0]);
      const double sine = std::sin(half);
      if (sine == 0) return false;
      for (std::size_t i = 0; i < 3; ++i) x.v[slot_axis_x + i] = q[i + 1] / sine;
      x.v[slot_axis_angle] = 2 * half / (deg ? degrees_to_radians : 1.0);
    }
    return passes(x, f, deg);
  }
  return true;
}

namespace {

using detail::diagnosis_context;

bool is_validity(check_kind k) {
  return k == check_kind::matrix_orthogonal || k == check_kind::matrix_determinant || k == check_kind::matrix_bottom_row ||
         k == check_kind::quaternion_norm || k == check_kind::axis_norm;
}
bool is_numeric(check_kind k) { return k != check_kind::canonical_range && k != check_kind::free_angle; }

const char* axis_letter(int i) { return i == 0 ? "x" : i == 1 ? "y" : "z"; }

void validity_causes(const diagnosis_context& c) {
  const schema& s = c.s;
  if (s.matrix_size != 0) {
    const mat3 m = detail::matrix_of(c.r);
    row x = c.r;
    const double det = determinant(m);
    if (det < 0) {
      // A mirror: alone, any sign flip makes it a rotation; beside another representation,
      // only the mirror that gives the same rotation explains the row.
      mat3 negated = m;
      for (double& e : negated) e = -e;
      detail::set_matrix(x, negated);
      if (s.representations() == 1) {
        if (c.passes(x))
          c.add(cause_kind::reflection, "a reflection: the matrix is orthogonal with determinant -1 (a rotation times a mirror)");
      } else {
        if (c.passes(x)) c.add(cause_kind::reflection, "a reflection: the matrix is the rotation with every sign flipped (-R)");
        for (int k = 0; k < 3; ++k)
          for (bool column : {true, false}) {
            mat3 mirrored = m;
            for (int i = 0; i < 3; ++i) mirrored[static_cast<std::size_t>(column ? 3 * i + k : 3 * k + i)] *= -1;
            detail::set_matrix(x, mirrored);
            if (c.passes(x))
              c.add(cause_kind::reflection, fmt::format("a reflection: the matrix is the rotation with its {} {} negated (a "
                                                        "mirrored axis: left- and right-handed frames mixed up)",
                                                        column ? "column" : "row", axis_letter(k)));
          }
      }
    } else if (det > 0) {
      const double scale = std::cbrt(det);
      mat3 unscaled = m;
      for (double& e : unscaled) e /= scale;
      detail::set_matrix(x, unscaled);
      if (c.passes(x)) c.add(cause_kind::uniform_scale, fmt::format("a uniform scale: the matrix is {:.9g} times a rotation", scale), scale);
    }
  }
  if (s.has_quaternion) {
    const quat q = detail::quaternion_of(c.r);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (norm > 0) {
      row x = c.r;
      detail::set_quaternion(x, {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm});
      if (c.passes(x))
        c.add(cause_kind::quaternion_not_normalised, fmt::format("a quaternion scaled by {:.9g} (not normalised)", norm), norm);
    }
  }
  if (s.has_axis_angle) {
    const double* a = &c.r.v[slot_axis_x];
    const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (norm > 0) {
      row x = c.r;
      for (std::size_t i = 0; i < 3; ++i) x.v[slot_axis_x + i] /= norm;
      if (c.passes(x)) c.add(cause_kind::axis_not_normalised, fmt::format("an axis of length {:.9g} (not normalised)", norm), norm);
    }
  }
}

void consistency_causes(const diagnosis_context& c) {
  const schema& s = c.s;
  const convention& conv = c.options.conv;
  const std::size_t before = c.causes.size();
  const std::string transposed_text = "the transposed matrix: active and passive mixed up";
  const std::string conjugate_text =
      "the conjugate quaternion: the opposite sign convention (active and passive, or Hamilton and JPL, mixed up";
  if (s.has_angles) {
    // Active and passive mixed up: every representation of the row is that of the other frame.
    fast_convention flipped = c.fc;
    flipped.passive = !flipped.passive;
    convention other = conv;
    other.passive = !other.passive;
    if (c.reads_as(flipped, c.options.degrees)) {
      if (s.matrix_size != 0) c.add(cause_kind::transposed_matrix, transposed_text + " (the row fits " + other.full_id() + ")");
      else if (s.has_quaternion) c.add(cause_kind::conjugate_quaternion, conjugate_text + "; the row fits " + other.full_id() + ")");
      else c.add(cause_kind::inverse_rotation, "the inverse rotation: active and passive mixed up (the axis-angle fits " +
                                                   other.full_id() + ")");
    }
  }
  // One representation transposed or conjugated while the others are right.
  if (s.matrix_size != 0 && s.representations() > 1) {
    row x = c.r;
    detail::set_matrix(x, transpose(detail::matrix_of(c.r)));
    if (c.passes(x) && c.causes.size() == before) c.add(cause_kind::transposed_matrix, transposed_text);
  }
  if (s.has_quaternion && s.representations() > 1) {
    const quat q = detail::quaternion_of(c.r);
    row x = c.r;
    detail::set_quaternion(x, {q[0], -q[1], -q[2], -q[3]});
    if (c.passes(x) && c.causes.size() == before) c.add(cause_kind::conjugate_quaternion, conjugate_text + ")");
    // The columns qw qx qy qz hold x, y, z, w.
    detail::set_quaternion(x, {q[3], q[0], q[1], q[2]});
    if (c.passes(x))
      c.add(cause_kind::quaternion_xyzw, "a quaternion in (x, y, z, w) order: the columns qw qx qy qz hold x, y, z, w");
  }
  if (!s.has_angles) return;
  const bool degrees = c.options.degrees;
  const std::string what = c.off_angles[0] ? "matrix" : c.off_angles[1] ? "quaternion" : "axis-angle";
  if (c.disagreeing_fit(c.fc, !degrees)) {
    if (degrees)
      c.add(cause_kind::degrees_as_radians, "degrees read as radians: the " + what +
                                                " is that of the angles taken in radians (" + c.options.words.if_radians + ")");
    else
      c.add(cause_kind::radians_as_degrees, "radians read as degrees: the " + what +
                                                " is that of the angles taken in degrees (" + c.options.words.if_degrees + ")");
  }
  fast_convention reversed = c.fc;
  reversed.intrinsic = !reversed.intrinsic;
  if (c.disagreeing_fit(reversed, degrees)) {
    convention other = conv;
    other.kind = conv.kind == frame::intrinsic ? frame::extrinsic : frame::intrinsic;
    const convention& named = find_convention(other.frame_string() + "-" + conv.sequence_string(), conv.passive);
    c.add(cause_kind::reversed_order, "the same axes in reversed order: " + conv.frame_string() + " read as " +
                                          other.frame_string() + " (the row fits " + named.full_id() + ")");
  }
  if (s.matrix_size != 0) detail::pole_causes(c);
  if (c.causes.size() != before) return;
  // Another convention only when no nearer mistake explains the row: simple rotations (one
  // angle non-zero) fit many conventions, and the nearer cause is the likelier.
  std::vector<std::string> others;
  // Every other convention, active or passive, in either unit, in the order `rotproof
  // conventions` lists them; with a matrix, only the readings that passed the screen.
  struct reading {
    std::size_t index;  // into all_conventions()
    bool passive, deg;
  };
  static const std::vector<fast_convention> fast_all = [] {
    std::vector<fast_convention> out;
    for (const convention& base : all_conventions()) out.push_back(make_fast_convention(base));
    return out;
  }();
  std::vector<reading> candidates;
  if (c.screened && c.off_angles[0]) {
    // Only the screen's survivors (usually one or two), put back into the list's order.
    static const std::array<std::size_t, 54> index_of_sequence = [] {  // (9 a0 + 3 a1 + a2) * 2 + intrinsic
      std::array<std::size_t, 54> out{};
      for (std::size_t i = 0; i < fast_all.size(); ++i) {
        const fast_convention& f = fast_all[i];
        out[static_cast<std::size_t>(9 * f.axes[0] + 3 * f.axes[1] + f.axes[2]) * 2 + (f.intrinsic ? 1 : 0)] = i;
      }
      return out;
    }();
    for (std::size_t n : c.near_readings)  // reading_index = ((sequence * 2 + intrinsic) * 2 + passive) * 2 + deg
      candidates.push_back({index_of_sequence[n / 4], (n / 2) % 2 == 1, n % 2 == 1});
    std::sort(candidates.begin(), candidates.end(), [&](const reading& a, const reading& b) {
      return std::make_tuple(a.index, a.passive, a.deg != degrees) < std::make_tuple(b.index, b.passive, b.deg != degrees);
    });
  } else {
    for (std::size_t index = 0; index < fast_all.size(); ++index)
      for (bool passive : {false, true})
        for (bool deg : {degrees, !degrees}) candidates.push_back({index, passive, deg});
  }
  for (const reading& k : candidates) {
    const convention& base = all_conventions()[k.index];
    if (base.sequence == conv.sequence && base.kind == conv.kind) continue;  // this convention: tried above
    if (base.sequence == conv.sequence && k.passive == conv.passive && k.deg == degrees) continue;  // reversed order
    fast_convention f = fast_all[k.index];
    f.passive = k.passive;
    if (!c.disagreeing_fit(f, k.deg)) continue;
    convention other = base;
    other.passive = k.passive;
    others.push_back(other.full_id() + (k.deg == degrees ? "" : degrees ? ", with degrees read as radians"
                                                                       : ", with radians read as degrees"));
  }
  if (others.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < others.size() && i < 4; ++i) list += (i ? ", " : "") + others[i];
  if (others.size() > 4) list += fmt::format(" and {} more", others.size() - 4);
  c.add(cause_kind::another_convention, "another convention: the row fits " + list);
}

}  // namespace

std::vector<cause> diagnose(const row& r, const schema& s, const check_options& options,
                            const std::vector<failure>& failures, const std::array<double, 13>& allowed) {
  bool validity = false, consistency = false;
  for (const failure& f : failures) {
    if (!is_numeric(f.kind)) continue;
    (is_validity(f.kind) ? validity : consistency) = true;
  }
  std::vector<cause> causes;
  if (!validity && !consistency) return causes;
  double largest = 0;
  for (const failure& f : failures)
    if (is_numeric(f.kind)) largest = std::fmax(largest, f.error);
  diagnosis_context c(r, s, options, causes);
  c.allowed = allowed;
  for (const failure& f : failures) {
    if (f.kind == check_kind::matrix_vs_angles) c.off_angles[0] = true;
    if (f.kind == check_kind::quaternion_vs_angles) c.off_angles[1] = true;
    if (f.kind == check_kind::axis_angle_vs_angles) c.off_angles[2] = true;
  }
  if (consistency) c.screen_readings();
  if (largest <= 1e-3) detail::rounding_causes(c);  // rounding leaves errors no larger
  if (!causes.empty()) return causes;  // tiny errors everywhere: nothing else can explain them
  if (validity) validity_causes(c);
  if (consistency) consistency_causes(c);
  return causes;
}

}  // namespace rotproof::validate
