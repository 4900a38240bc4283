/// @file
/// The hypotheses about a failing row, tried nearest first: validity mistakes (reflection,
/// scale, normalisation), then mix-ups of convention, order, units and component order.
#include "validate/diagnosis.hpp"

#include "validate/diagnosis_context.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rotproof::validate {

bool detail::diagnosis_context::disagreeing_fit(const fast_convention& f, bool deg) const {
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
    if (c.passes(c.r, flipped, c.options.degrees)) {
      if (s.matrix_size != 0) c.add(cause_kind::transposed_matrix, transposed_text + " (the row fits " + other.full_id() + ")");
      else c.add(cause_kind::conjugate_quaternion, conjugate_text + "; the row fits " + other.full_id() + ")");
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
  const std::string what = s.matrix_size != 0 ? "matrix" : "quaternion";
  if (c.disagreeing_fit(c.fc, !degrees)) {
    if (degrees)
      c.add(cause_kind::degrees_as_radians, "degrees read as radians: the " + what +
                                                " is that of the angles taken in radians (if the file's angles are radians, "
                                                "pass --angles rad)");
    else
      c.add(cause_kind::radians_as_degrees, "radians read as degrees: the " + what +
                                                " is that of the angles taken in degrees (if the file's angles are degrees, "
                                                "leave out --angles rad)");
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
  for (const convention& base : all_conventions()) {
    for (bool passive : {false, true}) {
      for (bool deg : {degrees, !degrees}) {
        convention other = base;
        other.passive = passive;
        if (other.id == conv.id) continue;  // this convention's frame flip and units: tried above
        if (other.sequence == conv.sequence && passive == conv.passive && deg == degrees) continue;  // reversed order
        if (!c.disagreeing_fit(make_fast_convention(other), deg)) continue;
        others.push_back(other.full_id() + (deg == degrees ? "" : degrees ? ", with degrees read as radians"
                                                                           : ", with radians read as degrees"));
      }
    }
  }
  if (others.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < others.size() && i < 4; ++i) list += (i ? ", " : "") + others[i];
  if (others.size() > 4) list += fmt::format(" and {} more", others.size() - 4);
  c.add(cause_kind::another_convention, "another convention: the row fits " + list);
}

}  // namespace

std::vector<cause> diagnose(const row& r, const schema& s, const check_options& options,
                            const std::vector<failure>& failures) {
  bool validity = false, consistency = false;
  for (const failure& f : failures) {
    if (!is_numeric(f.kind)) continue;
    (is_validity(f.kind) ? validity : consistency) = true;
  }
  std::vector<cause> causes;
  if (!validity && !consistency) return causes;
  diagnosis_context c{r, s, options, make_fast_convention(options.conv), causes, {}};
  for (const failure& f : failures) {
    if (f.kind == check_kind::matrix_vs_angles) c.off_angles[0] = true;
    if (f.kind == check_kind::quaternion_vs_angles) c.off_angles[1] = true;
    if (f.kind == check_kind::axis_angle_vs_angles) c.off_angles[2] = true;
  }
  detail::rounding_causes(c);
  if (!causes.empty()) return causes;  // tiny errors everywhere: nothing else can explain them
  if (validity) validity_causes(c);
  if (consistency) consistency_causes(c);
  return causes;
}

}  // namespace rotproof::validate
