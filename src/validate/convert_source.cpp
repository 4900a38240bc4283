/// @file
/// From the parsed input to the rotation: exact when it can be, refused when it is none.
#include "validate/convert_source.hpp"

#include "validate/arrays.hpp"
#include "validate/convert_decimal.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/rotation_math.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/rational.h>
#include <cln/rational_ring.h>
#include <cln/real.h>

#include <fmt/format.h>

#include <cmath>

namespace rotproof::validate {

cln::float_format_t high_precision::format = cln::float_format(40);

cln::cl_R high_precision::sin(const cln::cl_R& x) { return cln::zerop(x) ? cln::cl_R(0) : cln::cl_R(cln::sin(cln::cl_float(x, format))); }
cln::cl_R high_precision::cos(const cln::cl_R& x) { return cln::zerop(x) ? cln::cl_R(1) : cln::cl_R(cln::cos(cln::cl_float(x, format))); }
cln::cl_R high_precision::pi() { return cln::pi(format); }
cln::cl_R high_precision::sqrt(const cln::cl_R& x) {
  if (cln::instanceof(x, cln::cl_RA_ring)) {
    cln::cl_RA root;
    if (cln::sqrtp(cln::rational(x), &root)) return root;
  }
  if (cln::zerop(x)) return 0;
  return cln::sqrt(cln::cl_float(x, format));
}
cln::cl_R high_precision::atan2(const cln::cl_R& y, const cln::cl_R& x) {
  // Exact axes stay exact: atan2(0, x > 0) is the exact 0 the decoders' zero angles need.
  if (cln::zerop(y) && cln::instanceof(y, cln::cl_RA_ring) && cln::plusp(x)) return 0;
  return cln::atan(cln::cl_float(x, format), cln::cl_float(y, format));  // CLN: atan(x, y) = atan2(y, x)
}

std::optional<int> lattice_degrees(const parsed_number& angle, bool radians) {
  if (angle.coefficient.is_zero()) return 0;
  if (!angle.coefficient.is_rational() || angle.pi_power != (radians ? 1 : 0)) return std::nullopt;
  const cln::cl_RA degrees = radians ? angle.coefficient.rational_value() * 180 : angle.coefficient.rational_value();
  if (cln::denominator(degrees) != 1 || cln::abs(degrees) > 10000000) return std::nullopt;
  const long d = cln::cl_I_to_long(cln::numerator(degrees));
  if (d % 15 != 0) return std::nullopt;
  return static_cast<int>(d);
}

cln::cl_R radians_of(const parsed_number& angle, bool radians, long digits) {
  const cln::cl_R c = to_real(angle.coefficient, digits);
  if (angle.pi_power == 1) return c * cln::pi(cln::float_format(digits));
  return radians ? c : c * cln::pi(cln::float_format(digits)) / 180;
}

cln::cl_R turn_radians_of(const parsed_number& angle, bool radians, long digits) {
  // sin and cos read their argument at `digits` significant digits: a large angle would keep
  // too few after its point. Whole turns come off first: exactly for rational degrees and
  // rational multiples of pi, else with as many more digits as the angle has before its point.
  const bool times_pi = angle.pi_power == 1;
  if (angle.coefficient.is_rational() && (times_pi || !radians)) {
    const cln::cl_RA c = angle.coefficient.rational_value();
    const cln::cl_RA turn = times_pi ? 2 : 360;
    const cln::cl_RA reduced = c - turn * cln::floor1(c / turn);
    if (cln::zerop(reduced)) return 0;
    const cln::cl_R pi = cln::pi(cln::float_format(digits));
    return times_pi ? reduced * pi : reduced * pi / 180;
  }
  const double magnitude = std::fabs(angle.coefficient.to_double());
  if (!(magnitude > 1e3)) return radians_of(angle, radians, digits);
  const long wider = digits + static_cast<long>(std::ceil(std::log10(magnitude))) + 2;
  const cln::cl_R x = radians_of(angle, radians, wider);
  const cln::cl_R two_pi = 2 * cln::pi(cln::float_format(wider));
  return x - two_pi * cln::floor1(x / two_pi);
}

exact_matrix lattice_matrix(const convention& conv, const std::array<int, 3>& degrees) {
  std::array<exact_matrix, 3> e;
  for (std::size_t i = 0; i < 3; ++i) {
    const exact c = cos_degrees(degrees[i]), s = sin_degrees(degrees[i]);
    switch (conv.sequence[i]) {
      case axis::x: e[i] = exact_matrix{{{1, 0, 0}, {0, c, -s}, {0, s, c}}}; break;
      case axis::y: e[i] = exact_matrix{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}}; break;
      case axis::z: e[i] = exact_matrix{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}; break;
    }
  }
  const exact_matrix m = compose(conv.kind, e[0], e[1], e[2], [](const exact_matrix& a, const exact_matrix& b) { return a * b; });
  return conv.passive ? transpose(m) : m;
}

namespace {

real_matrix to_reals(const exact_matrix& m, long digits) {
  real_matrix out;
  for (std::size_t i = 0; i < 9; ++i) out[i] = to_real(m[i / 3][i % 3], digits);
  return out;
}

std::string short_number(double x) { return fmt::format("{:.3g}", x); }

// validate's own checks on the input as doubles (one row, nothing else to compare): the verdict
// on whether it is a rotation within the tolerance, with the causes validate would name.
void refuse_unless_rotation(const double* matrix, const double* quat_wxyz, double tolerance, const std::string& what) {
  rotation_arrays arrays;
  arrays.rows = 1;
  arrays.matrices = matrix;
  arrays.quaternions = quat_wxyz;
  check_options options;
  options.conv = heading_attitude_bank();
  options.tolerance = tolerance;
  const array_validation result = validate_arrays(arrays, options, 1);
  if (result.ok()) return;
  std::string reason = what + " is not a rotation within the tolerance " + short_number(tolerance) + ":";
  for (const row_outcome& row : result.reported) {
    for (const failure& f : row.failures)
      reason += fmt::format("\n  {} {}: expected {}, found {:.17g}, error {} (allowed {})", check_name(f.kind), f.item,
                            f.expected_exact.empty() ? fmt::format("{:.17g}", f.expected) : f.expected_exact, f.found,
                            short_number(f.error), short_number(f.allowed));
    for (const cause& c : row.causes) reason += "\n  likely cause: " + c.text;
  }
  reason += "\n  (refused, not projected onto a rotation: a rounded print within --tolerance is accepted)";
  throw convert_refusal(reason);
}

double to_double(const parsed_number& v) { return v.coefficient.to_double(); }

// The orthogonal polar factor of a matrix near a rotation: Newton's X <- (X + X^-T) / 2
// converges quadratically from within the tolerance, to the nearest orthogonal matrix.
real_matrix polar_factor(real_matrix x, long digits) {
  for (int iteration = 0; iteration < 60; ++iteration) {
    const real_matrix& a = x;
    const cln::cl_R det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                          a[2] * (a[3] * a[7] - a[4] * a[6]);
    // X^-T = cofactor matrix / det.
    const real_matrix cof{a[4] * a[8] - a[5] * a[7], a[5] * a[6] - a[3] * a[8], a[3] * a[7] - a[4] * a[6],
                          a[2] * a[7] - a[1] * a[8], a[0] * a[8] - a[2] * a[6], a[1] * a[6] - a[0] * a[7],
                          a[1] * a[5] - a[2] * a[4], a[2] * a[3] - a[0] * a[5], a[0] * a[4] - a[1] * a[3]};
    real_matrix next;
    cln::cl_R change = 0;
    for (std::size_t i = 0; i < 9; ++i) {
      next[i] = (a[i] + cof[i] / det) / 2;
      change = cln::max(change, cln::abs(next[i] - a[i]));
    }
    x = next;
    if (change < cln::expt(cln::cl_RA(10), -digits - 5)) break;
  }
  return x;
}

real_matrix rodrigues(const std::array<cln::cl_R, 3>& n, const cln::cl_R& theta) {
  const cln::cl_R c = high_precision::cos(theta), s = high_precision::sin(theta), t = 1 - c;
  return {c + t * n[0] * n[0],        t * n[0] * n[1] - s * n[2], t * n[0] * n[2] + s * n[1],
          t * n[0] * n[1] + s * n[2], c + t * n[1] * n[1],        t * n[1] * n[2] - s * n[0],
          t * n[0] * n[2] - s * n[1], t * n[1] * n[2] + s * n[0], c + t * n[2] * n[2]};
}

// Exact axis-angle: axis a (any length with |a|^2 rational), angle a multiple of 15 degrees.
bool exact_axis_angle(const std::array<exact, 3>& a, int degrees, rotation_source& out) {
  const exact length2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  if (!length2.is_rational()) return false;
  const exact inverse_length = exact::sqrt_of(length2.rational_value()).inverse();
  const exact_vector n{a[0] * inverse_length, a[1] * inverse_length, a[2] * inverse_length};
  const exact c = cos_degrees(degrees), s = sin_degrees(degrees), t = exact(1) - c;
  // R = c I + s K(n) + (1 - c) n n^T.
  exact_matrix m{{{c + t * n[0] * n[0], t * n[0] * n[1] - s * n[2], t * n[0] * n[2] + s * n[1]},
                  {t * n[0] * n[1] + s * n[2], c + t * n[1] * n[1], t * n[1] * n[2] - s * n[0]},
                  {t * n[0] * n[2] - s * n[1], t * n[1] * n[2] + s * n[0], c + t * n[2] * n[2]}}};
  const exact ch = cos_half_degrees(degrees), sh = sin_half_degrees(degrees);
  out.q = canonical_sign(quaternion{ch, sh * n[0], sh * n[1], sh * n[2]});
  out.matrix = m;
  out.numeric = [m](long digits) { return to_reals(m, digits); };
  return true;
}

void numeric_axis_angle(const std::array<parsed_number, 3>& a, const parsed_number* angle, bool radians,
                        rotation_source& out) {
  // angle == nullptr: a rotation vector, whose length is the angle.
  out.numeric = [a, angle_copy = angle ? std::optional<parsed_number>(*angle) : std::nullopt, radians](long digits) {
    high_precision::format = cln::float_format(digits);
    std::array<cln::cl_R, 3> v;
    for (std::size_t i = 0; i < 3; ++i) v[i] = angle_copy ? to_real(a[i].coefficient, digits) : radians_of(a[i], radians, digits);
    const cln::cl_R length = high_precision::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (cln::zerop(length)) return real_matrix{1, 0, 0, 0, 1, 0, 0, 0, 1};
    const std::array<cln::cl_R, 3> n{v[0] / length, v[1] / length, v[2] / length};
    return rodrigues(n, angle_copy ? turn_radians_of(*angle_copy, radians, digits) : length);
  };
}

rotation_source from_euler_angles(const convert_request& request) {
  rotation_source out;
  std::array<int, 3> degrees{};
  bool lattice = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<int> d = lattice_degrees(request.values[i], request.radians);
    if (!d) lattice = false;
    degrees[i] = d.value_or(0);
  }
  if (lattice) {
    const exact_matrix m = lattice_matrix(request.conv, degrees);
    out.matrix = m;
    out.q = canonical_sign(from_euler(request.conv, degrees));
    out.numeric = [m](long digits) { return to_reals(m, digits); };
    return out;
  }
  const fast_convention fc = make_fast_convention(request.conv);
  const std::vector<parsed_number> values = request.values;
  const bool radians = request.radians;
  out.numeric = [fc, values, radians](long digits) {
    high_precision::format = cln::float_format(digits);
    std::array<cln::cl_R, 3> r;
    for (std::size_t i = 0; i < 3; ++i) r[i] = turn_radians_of(values[i], radians, digits);
    return generic_matrix_from_angles<cln::cl_R, high_precision>(fc.axes, fc.intrinsic, fc.passive, r);
  };
  return out;
}

rotation_source from_matrix(const convert_request& request) {
  rotation_source out;
  exact_matrix m;
  std::array<double, 9> doubles{};
  for (std::size_t i = 0; i < 9; ++i) {
    m[i / 3][i % 3] = request.values[i].coefficient;
    doubles[i] = to_double(request.values[i]);
  }
  if (is_identity(transpose(m) * m) && determinant(m) == exact(1)) {
    out.matrix = m;
    out.numeric = [m](long digits) { return to_reals(m, digits); };
    return out;
  }
  refuse_unless_rotation(doubles.data(), nullptr, request.tolerance, "the matrix");
  // Within the tolerance but not exactly orthogonal (a rounded print): say how far, then use
  // the nearest rotation, so that every representation below is of one true rotation.
  const exact_matrix gram = transpose(m) * m;
  double off = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) off = std::max(off, std::fabs((gram[i][j] - exact(i == j ? 1 : 0)).to_double()));
  const double det_off = (determinant(m) - exact(1)).to_double();
  out.notes.push_back(fmt::format("the matrix is not exactly a rotation (largest |M^T M - I| entry {}, det M - 1 = {}), "
                                  "within the tolerance {}: converted is its nearest rotation (the orthogonal polar factor)",
                                  short_number(off), short_number(det_off), short_number(request.tolerance)));
  out.numeric = [m](long digits) { return polar_factor(to_reals(m, digits + 10), digits + 10); };
  return out;
}

rotation_source from_quaternion(const convert_request& request) {
  rotation_source out;
  const quaternion q{request.values[0].coefficient, request.values[1].coefficient, request.values[2].coefficient,
                     request.values[3].coefficient};
  if (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z == exact(1)) {
    const exact_matrix m = to_matrix(q);
    out.matrix = m;
    out.q = canonical_sign(q);
    out.numeric = [m](long digits) { return to_reals(m, digits); };
    return out;
  }
  const std::array<double, 4> doubles{q.w.to_double(), q.x.to_double(), q.y.to_double(), q.z.to_double()};
  refuse_unless_rotation(nullptr, doubles.data(), request.tolerance, "the quaternion");
  const double norm2 = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - exact(1)).to_double();
  out.notes.push_back(fmt::format("the quaternion is not exactly a unit one (|q|^2 - 1 = {}), within the tolerance {}: "
                                  "converted is q / |q|",
                                  short_number(norm2), short_number(request.tolerance)));
  out.numeric = [q](long digits) {
    high_precision::format = cln::float_format(digits + 10);
    std::array<cln::cl_R, 4> r{to_real(q.w, digits + 10), to_real(q.x, digits + 10), to_real(q.y, digits + 10),
                               to_real(q.z, digits + 10)};
    const cln::cl_R length = high_precision::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    for (cln::cl_R& c : r) c = c / length;
    return generic_matrix_from_quaternion(r);
  };
  return out;
}

rotation_source from_axis_angle(const convert_request& request) {
  rotation_source out;
  const std::array<parsed_number, 3> a{request.values[0], request.values[1], request.values[2]};
  if (a[0].coefficient.is_zero() && a[1].coefficient.is_zero() && a[2].coefficient.is_zero())
    throw convert_refusal("the axis is (0, 0, 0): an axis-angle pair needs a non-zero axis");
  const exact length2 = a[0].coefficient * a[0].coefficient + a[1].coefficient * a[1].coefficient +
                        a[2].coefficient * a[2].coefficient;
  if (length2 != exact(1)) out.notes.push_back("the axis is not a unit vector: it was normalised (the direction is what counts)");
  const std::optional<int> degrees = lattice_degrees(request.values[3], request.radians);
  if (degrees && exact_axis_angle({a[0].coefficient, a[1].coefficient, a[2].coefficient}, *degrees, out)) return out;
  numeric_axis_angle(a, &request.values[3], request.radians, out);
  return out;
}

rotation_source from_rotation_vector(const convert_request& request) {
  rotation_source out;
  const std::array<parsed_number, 3> v{request.values[0], request.values[1], request.values[2]};
  // Exact when the vector is a rational-length multiple of pi (radians) or of a degree, and its
  // length a multiple of 15 degrees: then it is an exact axis-angle pair.
  const int wanted_pi = request.radians ? 1 : 0;
  bool symbolic = true;
  for (const parsed_number& c : v) symbolic = symbolic && (c.coefficient.is_zero() || c.pi_power == wanted_pi);
  if (symbolic) {
    const exact length2 = v[0].coefficient * v[0].coefficient + v[1].coefficient * v[1].coefficient +
                          v[2].coefficient * v[2].coefficient;
    if (length2.is_zero()) {
      const exact_matrix m = identity_matrix();
      out.matrix = m;
      out.q = quaternion{1, 0, 0, 0};
      out.numeric = [m](long digits) { return to_reals(m, digits); };
      return out;
    }
    if (length2.is_rational()) {
      const exact length = exact::sqrt_of(length2.rational_value());
      const parsed_number angle{request.radians ? length : length, wanted_pi};
      const std::optional<int> degrees = lattice_degrees(angle, request.radians);
      if (degrees && exact_axis_angle({v[0].coefficient, v[1].coefficient, v[2].coefficient}, *degrees, out)) return out;
    }
  }
  numeric_axis_angle(v, nullptr, request.radians, out);
  return out;
}

}  // namespace

rotation_source make_rotation_source(const convert_request& request) {
  static const std::array<std::size_t, 5> counts{3, 9, 4, 4, 3};
  if (request.values.size() != counts[static_cast<std::size_t>(request.from)])
    throw std::invalid_argument("convert_rotation(): wrong number of values");
  switch (request.from) {
    case convert_from::euler: return from_euler_angles(request);
    case convert_from::matrix: return from_matrix(request);
    case convert_from::quaternion: return from_quaternion(request);
    case convert_from::axis_angle: return from_axis_angle(request);
    case convert_from::rotvec: return from_rotation_vector(request);
  }
  throw std::invalid_argument("convert_rotation(): unknown input kind");
}

}  // namespace rotproof::validate
