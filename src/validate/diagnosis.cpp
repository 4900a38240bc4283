/// @file
/// Hypotheses about a failing row, each tried on the reference and kept when it fits exactly.
#include "validate/diagnosis.hpp"

#include "validate/fast_rotation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace rotproof::validate {
namespace {

mat3 matrix_product_3(const mat3& a, const mat3& b) {
  mat3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
  return out;
}

bool fits(const mat3& a, const mat3& b, double tol) {
  for (std::size_t i = 0; i < 9; ++i)
    if (!(std::fabs(a[i] - b[i]) <= tol)) return false;
  return true;
}

bool fits_up_to_sign(const quat& a, const quat& b, double tol) {
  bool plus = true, minus = true;
  for (std::size_t i = 0; i < 4; ++i) {
    plus = plus && std::fabs(a[i] - b[i]) <= tol;
    minus = minus && std::fabs(a[i] + b[i]) <= tol;
  }
  return plus || minus;
}

bool is_rotation(const mat3& m, double tol) {
  return fits(matrix_product_3(transpose(m), m), {1, 0, 0, 0, 1, 0, 0, 0, 1}, tol) && std::fabs(determinant(m) - 1) <= tol;
}


std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

// The entry that depends on the middle angle only (+-sin of it for Tait-Bryan, +-cos for
// proper Euler), and its sign: found by evaluating at two different first and third angles.
struct pole_entry {
  std::size_t index = 0;
  double sign = 1;
};
pole_entry find_pole_entry(const fast_convention& fc, bool proper) {
  const double b = 0.2;
  const mat3 m1 = matrix_from_angles(fc, {0.3, b, 0.7});
  const mat3 m2 = matrix_from_angles(fc, {1.1, b, -0.4});
  const double target = proper ? std::cos(b) : std::sin(b);
  for (std::size_t i = 0; i < 9; ++i)
    if (std::fabs(m1[i] - m2[i]) < 1e-12 && std::fabs(std::fabs(m1[i]) - target) < 1e-12) return {i, m1[i] > 0 ? 1.0 : -1.0};
  return {};
}

}  // namespace

std::string diagnose(const row& r, const schema& s, const check_options& options) {
  const double tol = options.tolerance;
  const convention& conv = options.conv;
  std::vector<std::string> causes;
  mat3 m{};
  if (s.matrix_size != 0)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(3 * i + j)] = r.v[static_cast<std::size_t>(matrix_slot(i, j))];
  const quat q{r.v[slot_qw], r.v[slot_qw + 1], r.v[slot_qw + 2], r.v[slot_qw + 3]};
  const auto xyzw = [](const quat& p) { return quat{p[1], p[2], p[3], p[0]}; };

  // Validity: a reflection, a uniform scale.
  if (s.matrix_size != 0) {
    const double det = determinant(m);
    const bool orthogonal = fits(matrix_product_3(transpose(m), m), {1, 0, 0, 0, 1, 0, 0, 0, 1}, tol);
    if (orthogonal && std::fabs(det + 1) <= tol) {
      causes.push_back("a reflection: the matrix is orthogonal with determinant -1 (a rotation times a mirror)");
    } else if (std::fabs(det) > tol) {
      const double scale = std::cbrt(det);
      mat3 unscaled = m;
      for (double& e : unscaled) e /= scale;
      if (std::fabs(scale - 1) > tol && is_rotation(unscaled, tol))
        causes.push_back(fmt::format("a uniform scale: the matrix is {:.9g} times a rotation", scale));
    }
  }
  if (s.has_quaternion) {
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (norm > 0 && std::fabs(norm - 1) > tol) causes.push_back(fmt::format("a quaternion scaled by {:.9g} (not normalised)", norm));
  }

  const fast_convention fc = make_fast_convention(conv);
  if (s.has_angles) {
    const std::array<double, 3> a{r.v[0], r.v[1], r.v[2]};
    const auto radians = [&](bool degrees) {
      return degrees ? std::array<double, 3>{a[0] * degrees_to_radians, a[1] * degrees_to_radians, a[2] * degrees_to_radians}
                     : a;
    };
    const mat3 reference_m = matrix_from_angles(fc, radians(options.degrees));
    const quat reference_q = quaternion_from_angles(fc, radians(options.degrees));
    const bool matrix_bad = s.matrix_size != 0 && !fits(m, reference_m, tol);
    const bool quaternion_bad = s.has_quaternion && !fits_up_to_sign(q, reference_q, tol);

    // Every convention and unit: which one's reference is what the row holds?
    std::vector<std::string> others;
    for (const convention& base : all_conventions()) {
      for (bool passive : {false, true}) {
        for (bool degrees : {options.degrees, !options.degrees}) {
          convention c = base;
          c.passive = passive;
          const bool same_conv = c.id == conv.id && passive == conv.passive;
          if (same_conv && degrees == options.degrees) continue;
          const fast_convention f = make_fast_convention(c);
          const bool m_fits = !matrix_bad || fits(m, matrix_from_angles(f, radians(degrees)), tol);
          const bool q_fits = !quaternion_bad || fits_up_to_sign(q, quaternion_from_angles(f, radians(degrees)), tol);
          if (!m_fits || !q_fits) continue;
          const std::string unit_note = degrees == options.degrees ? ""
                                        : options.degrees ? ", with degrees read as radians"
                                                          : ", with radians read as degrees";
          const std::string what = matrix_bad ? "matrix" : "quaternion";
          if (same_conv) {
            causes.push_back(options.degrees ? "degrees read as radians: the " + what +
                                                   " is that of the angles taken in radians (if the file's angles are "
                                                   "radians, pass --angles rad)"
                                             : "radians read as degrees: the " + what +
                                                   " is that of the angles taken in degrees (if the file's angles are "
                                                   "degrees, leave out --angles rad)");
          } else if (c.id == conv.id && degrees == options.degrees) {
            causes.push_back(matrix_bad ? "the transposed matrix: active and passive mixed up (the row fits " + c.full_id() + ")"
                                        : "the conjugate quaternion: the opposite sign convention (active and passive, or "
                                          "Hamilton and JPL, mixed up; the row fits " + c.full_id() + ")");
          } else if (c.sequence == conv.sequence && c.kind != conv.kind && passive == conv.passive && degrees == options.degrees) {
            causes.push_back("the same axes in reversed order: " + conv.frame_string() + " read as " + c.frame_string() +
                             " (the row fits " + c.full_id() + ")");
          } else {
            others.push_back(c.full_id() + unit_note);
          }
        }
      }
    }
    // Another convention only when no nearer mistake explains the row: simple rotations (one
    // angle non-zero) fit many conventions, and the nearer cause is the likelier.
    if (!others.empty() && causes.empty()) {
      std::string list;
      for (std::size_t i = 0; i < others.size() && i < 4; ++i) list += (i ? ", " : "") + others[i];
      if (others.size() > 4) list += fmt::format(" and {} more", others.size() - 4);
      causes.push_back("another convention: the row fits " + list);
    }
    if (quaternion_bad && fits_up_to_sign(q, xyzw(reference_q), tol))
      causes.push_back("a quaternion in (x, y, z, w) order: the columns qw qx qy qz hold x, y, z, w");

    // A decoder that snaps to the pole with a tolerance: the angles sit exactly at the pole,
    // the matrix near it but not at it.
    if (matrix_bad) {
      const bool proper = conv.is_proper_euler();
      const double b = radians(options.degrees)[1];
      const double at_pole = proper ? std::fabs(std::sin(b)) : std::fabs(std::cos(b));
      const pole_entry pe = find_pole_entry(fc, proper);
      const double v = pe.sign * m[pe.index];  // sin (Tait-Bryan) or cos (proper) of the matrix's middle angle
      const double pole_value = proper ? std::cos(b) : std::sin(b);
      if (at_pole <= tol && std::fabs(v - pole_value) > tol && std::fabs(v) <= 1 && std::fabs(v) >= std::cos(0.2)) {
        const double true_middle = (proper ? std::acos(v) : std::asin(v)) / (options.degrees ? degrees_to_radians : 1.0);
        causes.push_back(fmt::format("angles snapped at a pole: {} is {:.17g} but the matrix has {} {:.9g} ({} {:.9g}); a "
                                     "decoder with a tolerance-based pole test",
                                     s.angle_names[1], a[1], s.angle_names[1], true_middle, proper ? "cos" : "sin", v));
      }
    }
  } else if (s.matrix_size != 0 && s.has_quaternion && is_rotation(m, tol)) {
    const quat from_m = quaternion_from_matrix(m);
    if (fits_up_to_sign(q, xyzw(from_m), tol))
      causes.push_back("a quaternion in (x, y, z, w) order: the columns qw qx qy qz hold x, y, z, w");
    else if (fits_up_to_sign(q, {from_m[0], -from_m[1], -from_m[2], -from_m[3]}, tol))
      causes.push_back("the conjugate quaternion: the opposite sign convention (active and passive, or Hamilton and JPL, "
                       "mixed up)");
    else if (fits(m, transpose(matrix_from_quaternion(q)), tol))
      causes.push_back("the transposed matrix: active and passive mixed up");
  }
  return join(causes);
}

}  // namespace rotproof::validate
