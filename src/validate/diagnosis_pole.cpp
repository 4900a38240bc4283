/// @file
/// Decoders at and near a singularity: the middle angle snapped to the pole, the third angle
/// forced to 0 by a pole test with a threshold, and the digits an asin or acos loses there.
#include "validate/diagnosis_context.hpp"
#include "validate/euler_decode.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rotproof::validate::detail {
namespace {

// The angles' matrices agree entry by entry within the tolerance.
bool same_matrix(const fast_convention& fc, const std::array<double, 3>& a, const std::array<double, 3>& b, double tol) {
  const mat3 ma = matrix_from_angles(fc, a), mb = matrix_from_angles(fc, b);
  for (std::size_t i = 0; i < 9; ++i)
    if (!(std::fabs(ma[i] - mb[i]) <= tol)) return false;
  return true;
}

}  // namespace

void pole_causes(const diagnosis_context& c) {
  const bool degrees = c.options.degrees;
  const double unit = degrees ? degrees_to_radians : 1.0;  // radians per angle unit
  const std::array<double, 3> a = radians_of(c.r, degrees);
  const mat3 m = matrix_of(c.r);
  const pole_entry pe = pole_entry_of(c.fc);
  const double v = pe.sign * m[pe.index];  // sin (Tait-Bryan) or cos (proper Euler) of the matrix's middle angle
  if (!(std::fabs(v) >= 0.99 && std::fabs(v) <= 1 + 1e-12)) return;
  const bool proper = c.options.conv.is_proper_euler();
  const double pole = proper ? (v > 0 ? 0.0 : M_PI) : (v > 0 ? M_PI / 2 : -M_PI / 2);
  const std::array<double, 3> regular = angles_from_matrix(c.fc, m);  // atan2: the middle keeps its digits
  const std::array<double, 3> forced = angles_from_matrix_third_zero(c.fc, m);
  // The matrix itself must be right: its own regular decode passes.
  row decoded = c.r;
  for (std::size_t i = 0; i < 3; ++i) decoded.v[i] = regular[i] / unit;
  if (!c.passes(decoded)) return;

  const auto& names = c.s.angle_names;
  const auto in_unit = [&](double radians) { return radians / unit; };
  const std::string u = degrees ? " degrees" : " rad";
  const std::string pole_text = proper ? (v > 0 ? "0" : (degrees ? "180" : "pi")) : (degrees ? (v > 0 ? "90" : "-90") : (v > 0 ? "pi/2" : "-pi/2"));
  const double matrix_distance = std::fabs(regular[1] - pole) / degrees_to_radians;  // in degrees, for the measure
  const std::string entry = fmt::format("m{}{}", pe.index / 3, pe.index % 3);
  const double tol = c.options.tolerance;
  const bool at_pole = std::fabs(a[1] - pole) <= 1e-15;

  // A pole test that declared m singular: the third angle 0 and the first from the entries
  // that hold first +- third there (judged with the matrix's own middle angle, so that a middle
  // angle that also lost digits is told apart).
  const bool forced_zero = c.r.v[2] == 0 && same_matrix(c.fc, {a[0], regular[1], 0.0}, {forced[0], regular[1], 0.0}, tol);
  const bool middle_kept = same_matrix(c.fc, a, {a[0], regular[1], a[2]}, tol);
  const double row_distance = std::fabs(a[1] - pole) / degrees_to_radians;
  // The middle angle within 1e-4 degrees of the pole and off by what asin or acos of an entry
  // next to +-1 loses: the row passes once its middle angle is the matrix's own. Tried first:
  // when that alone mends the row, a third angle of 0 (or a middle angle at the pole) did no harm.
  // The matrix's middle angle on either side of the pole: a decoder may put it beyond (90 + d
  // with the other angles turned by 180 is the same rotation as 90 - d).
  const auto mended = [&] {
    row fixed = c.r;
    for (double middle : {regular[1], 2 * pole - regular[1]}) {
      fixed.v[1] = middle / unit;
      if (c.passes(fixed)) return true;
    }
    return false;
  };
  if (row_distance <= 1e-4 && matrix_distance <= 1e-4 && mended()) {
    const mat3 rebuilt = matrix_from_angles(c.fc, a);
    double rebuild_error = 0;
    for (std::size_t i = 0; i < 9; ++i) rebuild_error = std::fmax(rebuild_error, std::fabs(rebuilt[i] - m[i]));
    const double needed = required_tolerance(c.r, c.s, c.fc, degrees);
    c.add(cause_kind::precision_lost_at_pole,
          fmt::format("precision lost next to the singularity: {} {:.17g}{} is {:.3g} degrees from the pole {}, the "
                      "matrix's {:.3g} (an asin or acos of an entry next to +-1 keeps about half the digits); the angles "
                      "rebuild the matrix only to {:.2g}; {}",
                      names[1], c.r.v[1], u, row_distance, pole_text, matrix_distance, rebuild_error,
                      passing_tolerance(needed, c.options.words)),
          row_distance);
    return;
  }
  if (forced_zero && at_pole) {
    c.add(cause_kind::pole_snapped,
          fmt::format("angles snapped at a pole: {} is {} but the matrix has {} {:.9g} ({:.3g} degrees from the pole, "
                      "|{}| = {:.17g}); a decoder with a tolerance-based pole test put it at the pole and {} at 0",
                      names[1], pole_text, names[1], in_unit(regular[1]), matrix_distance, entry, std::fabs(m[pe.index]),
                      names[2]),
          matrix_distance);
    return;
  }
  // Forcing the third angle to 0 costs something only when the matrix is not at the pole
  // within the tolerance; at the pole it is the canonical choice, and the error lies elsewhere.
  const bool forcing_matters = !same_matrix(c.fc, {forced[0], regular[1], 0.0}, regular, tol);
  if (forced_zero && forcing_matters) {
    // The pole test's threshold that explains the row: |entry| > 1 - 1e-k.
    const std::string threshold =
        std::fabs(v) < 1 ? fmt::format("|{}| = {:.17g} > 1 - 1e-{}: a pole test with that threshold treats the matrix as "
                                       "singular",
                                       entry, std::fabs(m[pe.index]), static_cast<int>(std::floor(-std::log10(1 - std::fabs(v)))))
                         : fmt::format("|{}| is 1 in double: a pole test of any threshold treats the matrix as singular", entry);
    std::string text = fmt::format("{} forced to 0 near the pole: the matrix is {:.3g} degrees from {}, where {} (the "
                                   "regular decode gives {} {:.9g})",
                                   names[2], matrix_distance, pole_text, threshold, names[2], in_unit(regular[2]));
    if (!middle_kept)
      text += fmt::format("; {} has also lost digits: {:.3g} degrees from the pole, the matrix's {:.3g}", names[1],
                          row_distance, matrix_distance);
    c.add(cause_kind::free_angle_forced_to_zero, std::move(text), matrix_distance);
    return;
  }
}

}  // namespace rotproof::validate::detail
