/// @file
/// One batch row: the fast double-double conversion with an error bound on every value, and
/// the exact conversion for the rows the bounds cannot decide.
#include "validate/batch_convert.hpp"

#include "validate/convert.hpp"
#include "validate/double_double_decimal.hpp"
#include "validate/double_double_trig.hpp"
#include "validate/euler_decode.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/rotation_math.hpp"

#include <cln/rational.h>
#include <cln/real.h>

#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace rotproof::validate {
namespace {

using dd = double_double;
using dd_quaternion = std::array<dd, 4>;
using dd_matrix = std::array<dd, 9>;

// The error allowed for one double-double step (sin, cos, a product of a few terms). The real
// errors are near 1e-31; the margin costs nothing, since a 17-digit decimal's rounding unit
// is 1e-17 of the value and a bound this small almost never reaches its half.
constexpr double step_error = 1e-29;

// A value and the bound on its distance from the exact one.
struct bounded {
  dd value;
  double error;
};

// The angle in radians, reduced to a few turns at most (exactly for degrees: fmod is exact).
std::optional<bounded> radians_of(double angle, bool radians) {
  const dd_constants& k = dd_constant();
  if (!radians) return bounded{dd(std::fmod(angle, 360.0)) * k.radians_per_degree, step_error};
  if (!(std::fabs(angle) <= 1e6)) return std::nullopt;
  const double turns = std::nearbyint(angle / (2 * k.pi.hi));
  return bounded{dd(angle) - scaled(k.pi, 2) * dd(turns), step_error * (1 + std::fabs(turns))};
}

dd_quaternion quaternion_of(const fast_convention& fc, const std::array<dd, 3>& radians) {
  std::array<dd_quaternion, 3> e{};
  for (std::size_t i = 0; i < 3; ++i) {
    const dd_sin_cos half = sin_cos(scaled(radians[i], 0.5));
    e[i][0] = half.cos;
    e[i][static_cast<std::size_t>(fc.axes[i]) + 1] = half.sin;
  }
  dd_quaternion q = compose(fc.intrinsic ? frame::intrinsic : frame::extrinsic, e[0], e[1], e[2],
                            [](const dd_quaternion& a, const dd_quaternion& b) { return quaternion_product(a, b); });
  if (fc.passive) q = {q[0], -q[1], -q[2], -q[3]};
  return q;
}

// A rotation's quaternion (any sign) and the bound on each component's error.
struct bounded_quaternion {
  dd_quaternion q;
  double error;
};

std::optional<bounded_quaternion> quaternion_of_angles(const convention& conv, const row& r, bool in_radians) {
  std::array<dd, 3> radians;
  double input_error = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<bounded> b = radians_of(r.v[i], in_radians);
    if (!b) return std::nullopt;
    radians[i] = b->value;
    input_error = std::max(input_error, b->error);
  }
  // Each component is a sum of four products of three sines and cosines of the half angles.
  return bounded_quaternion{quaternion_of(make_fast_convention(conv), radians), 16 * (input_error / 2 + step_error)};
}

// q / |q|, for a quaternion clearly within the tolerance of a unit one (the exact path decides
// the others, and refuses the ones beyond it).
std::optional<bounded_quaternion> unit_quaternion(const row& r, double tolerance) {
  const dd_quaternion q{dd(r.v[slot_qw]), dd(r.v[slot_qw + 1]), dd(r.v[slot_qw + 2]), dd(r.v[slot_qw + 3])};
  const dd norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  // In double-double: a tolerance below double's rounding (even 0) is judged as the exact path
  // judges it. The margin leaves every close call to that path.
  if (!(std::fabs(to_double(norm2 - dd(1))) + 1e-30 <= tolerance / 4)) return std::nullopt;
  const dd length = sqrt(norm2);
  return bounded_quaternion{{q[0] / length, q[1] / length, q[2] / length, q[3] / length}, step_error};
}

// Entry k (row-major) of the cofactor matrix of x.
dd cofactor(const dd_matrix& x, int k) {
  const auto at = [&](int r, int c) -> const dd& { return x[static_cast<std::size_t>(3 * r + c)]; };
  const int r = k / 3, c = k % 3;
  const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
  return at(r1, c1) * at(r2, c2) - at(r1, c2) * at(r2, c1);
}

dd_matrix transpose_of_inverse(const dd_matrix& x) {
  // The cofactor matrix over the determinant: X^-T.
  dd_matrix cof;
  for (int k = 0; k < 9; ++k) cof[static_cast<std::size_t>(k)] = cofactor(x, k);
  const dd det = x[0] * cof[0] + x[1] * cof[1] + x[2] * cof[2];
  for (dd& v : cof) v = v / det;
  return cof;
}

// The nearest rotation (the orthogonal polar factor, as convert's exact path takes it) of a
// matrix clearly within the tolerance of one, as a quaternion.
std::optional<bounded_quaternion> quaternion_of_matrix(const row& r, double tolerance) {
  dd_matrix x;
  for (std::size_t i = 0; i < 9; ++i)
    x[i] = r.v[static_cast<std::size_t>(matrix_slot(static_cast<int>(i / 3), static_cast<int>(i % 3)))];
  // The Gram matrix and the determinant in double-double, as for the quaternion above.
  const auto at = [&](int row_index, int column) -> const dd& { return x[static_cast<std::size_t>(3 * row_index + column)]; };
  double off = std::fabs(to_double(x[0] * cofactor(x, 0) + x[1] * cofactor(x, 1) +
                                   x[2] * cofactor(x, 2) - dd(1)));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      dd g = at(0, i) * at(0, j) + at(1, i) * at(1, j) + at(2, i) * at(2, j);
      if (i == j) g = g - dd(1);
      off = std::max(off, std::fabs(to_double(g)));
    }
  if (!(off + 1e-30 <= tolerance / 4)) return std::nullopt;
  // Newton's X <- (X + X^-T) / 2 squares the distance to the polar factor each step: from 1e-9,
  // three steps reach double-double's precision; one more after the step falls below 1e-20.
  bool converged = false;
  for (int iteration = 0; iteration < 8 && !converged; ++iteration) {
    const dd_matrix inverse_t = transpose_of_inverse(x);
    double change = 0;
    for (std::size_t i = 0; i < 9; ++i) {
      const dd next = scaled(x[i] + inverse_t[i], 0.5);
      change = std::max(change, std::fabs(to_double(next - x[i])));
      x[i] = next;
    }
    if (change < 1e-20) {
      const dd_matrix last = transpose_of_inverse(x);
      for (std::size_t i = 0; i < 9; ++i) x[i] = scaled(x[i] + last[i], 0.5);
      converged = true;
    }
  }
  if (!converged) return std::nullopt;
  // Shepperd: the largest of 4 w^2, 4 x^2, 4 y^2, 4 z^2 first (at least 1), the others from it.
  const dd trace = x[0] + x[4] + x[8];
  const std::array<dd, 4> four_squares{dd(1) + trace, dd(1) + x[0] - x[4] - x[8], dd(1) - x[0] + x[4] - x[8],
                                       dd(1) - x[0] - x[4] + x[8]};
  std::size_t big = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (four_squares[k].hi > four_squares[big].hi) big = k;
  const dd root = scaled(sqrt(four_squares[big]), 0.5);  // the largest component
  const dd quarter = dd(0.25) / root;
  const dd d21 = (x[7] - x[5]) * quarter, d02 = (x[2] - x[6]) * quarter, d10 = (x[3] - x[1]) * quarter;
  const dd s01 = (x[1] + x[3]) * quarter, s02 = (x[2] + x[6]) * quarter, s12 = (x[5] + x[7]) * quarter;
  dd_quaternion q;
  switch (big) {
    case 0: q = {root, d21, d02, d10}; break;
    case 1: q = {d21, root, s01, s02}; break;
    case 2: q = {d02, s01, root, s12}; break;
    default: q = {d10, s02, s12, root}; break;
  }
  return bounded_quaternion{q, 100 * step_error};
}

// The canonical angles of a convention (first and third in (-pi, pi], middle in [-pi/2, pi/2]
// or [0, pi]), by the same atan2 formulas as angles_from_matrix, each with its bound; nullopt
// next to a singularity or to the range's end at pi, where only the exact path can decide.
std::optional<std::array<bounded, 3>> angles_of(const fast_convention& fc, const dd_matrix& m, double matrix_error) {
  const euler_sequence s = euler_sequence_of(fc);
  const auto e = [&](int r, int c) -> const dd& {
    return fc.passive ? m[static_cast<std::size_t>(3 * c + r)] : m[static_cast<std::size_t>(3 * r + c)];
  };
  const dd p(s.parity);
  // The first and third angles are atan2 of two entries whose length is `across` (cos or sin of
  // the middle): their errors grow as 1 / across.
  dd a, b, c, across;
  if (!s.proper) {
    across = sqrt(e(s.i, s.i) * e(s.i, s.i) + e(s.i, s.j) * e(s.i, s.j));
    if (!(across.hi > 1e6 * matrix_error)) return std::nullopt;
    b = atan2(p * e(s.i, s.k), across);
    a = atan2(-p * e(s.j, s.k), e(s.k, s.k));
    c = atan2(-p * e(s.i, s.j), e(s.i, s.i));
  } else {
    across = sqrt(e(s.i, s.j) * e(s.i, s.j) + e(s.i, s.l) * e(s.i, s.l));
    if (!(across.hi > 1e6 * matrix_error)) return std::nullopt;
    b = atan2(across, e(s.i, s.i));
    a = atan2(e(s.j, s.i), -p * e(s.l, s.i));
    c = atan2(e(s.i, s.j), p * e(s.i, s.l));
  }
  const double outer_error = 4 * matrix_error / across.hi + step_error;
  const double pi = dd_constant().pi.hi;
  for (const dd* outer : {&a, &c})
    if (pi - std::fabs(outer->hi) <= 2 * outer_error) return std::nullopt;  // +-pi: only +pi is canonical
  const bounded first{a, outer_error}, middle{b, 4 * matrix_error + step_error}, third{c, outer_error};
  return s.reversed ? std::array<bounded, 3>{third, middle, first} : std::array<bounded, 3>{first, middle, third};
}

// Collects certified decimals; any undecided value spoils the row.
struct decimal_row {
  std::vector<std::string>& out;
  bool ok = true;
  void add(const dd& v, double error) {
    if (!ok) return;
    std::optional<std::string> text = certified_17_digits(v, error);
    if (text) out.push_back(std::move(*text));
    else ok = false;
  }
  void add_angle(const bounded& radians, bool in_radians) {
    if (in_radians) add(radians.value, radians.error);
    else add(radians.value * dd_constant().degrees_per_radian, 57.3 * radians.error + step_error);
  }
};

// The exact value of a double, for the exact path.
parsed_number exact_of(double x) { return parsed_number{exact(cln::rational(cln::cl_R(cln::cl_DF(x)))), 0}; }

const converted_euler& find_convention(const conversion& c, const convention& conv) {
  for (const converted_euler& e : c.conventions)
    if (e.conv->id == conv.id && e.passive == conv.passive) return e;
  throw std::logic_error("convert: no convention " + conv.full_id());
}

}  // namespace

namespace {

// The first name that appears twice, or nullptr.
const std::string* repeated(const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) return &names[i];
  return nullptr;
}

std::vector<std::string> columns_of(const batch_request& request, bool prefix_euler) {
  std::vector<std::string> columns;
  for (const batch_target& t : request.targets) {
    using kind = batch_target::kind;
    switch (t.part) {
      case kind::matrix:
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) columns.push_back("m" + std::to_string(r) + std::to_string(c));
        break;
      case kind::quaternion: columns.insert(columns.end(), {"qw", "qx", "qy", "qz"}); break;
      case kind::quaternion_xyzw: columns.insert(columns.end(), {"qx", "qy", "qz", "qw"}); break;
      case kind::axis_angle: columns.insert(columns.end(), {"axis_x", "axis_y", "axis_z", "angle"}); break;
      case kind::rotvec: columns.insert(columns.end(), {"rotvec_x", "rotvec_y", "rotvec_z"}); break;
      case kind::euler:
        for (const std::string& name : t.conv.angle_names) columns.push_back(prefix_euler ? t.spelling + "." + name : name);
        break;
    }
  }
  return columns;
}

}  // namespace

std::vector<std::string> batch_columns(const batch_request& request) {
  std::vector<std::string> columns = columns_of(request, false);
  if (repeated(columns) != nullptr) columns = columns_of(request, true);
  if (const std::string* name = repeated(columns))
    throw std::invalid_argument("two outputs would both write a column '" + *name + "' (a part asked for twice?)");
  return columns;
}

batch_converter::batch_converter(batch_request request) : request_(std::move(request)) {
  (void)dd_constant();  // the tables, built once before the worker threads start
}

void batch_converter::convert(const row& r, std::vector<std::string>& out) const {
  const std::size_t start = out.size();
  if (convert_fast(r, out)) return;
  out.resize(start);
  ++exact_rows_;
  convert_exact(r, out);
}

bool batch_converter::convert_fast(const row& r, std::vector<std::string>& out) const {
  const bool in_radians = request_.radians;
  std::optional<bounded_quaternion> input;
  switch (request_.from) {
    case convert_from::quaternion: input = unit_quaternion(r, request_.tolerance); break;
    case convert_from::matrix: input = quaternion_of_matrix(r, request_.tolerance); break;
    default: input = quaternion_of_angles(request_.conv, r, in_radians); break;
  }
  if (!input) return false;
  dd_quaternion q = input->q;
  const double q_error = input->error;
  if (!(std::fabs(q[0].hi) > 1e6 * q_error)) return false;  // w = 0: the sign rule needs the exact path
  if (q[0].hi < 0) q = {-q[0], -q[1], -q[2], -q[3]};
  const dd_matrix m = generic_matrix_from_quaternion(q);
  const double m_error = 12 * q_error;

  decimal_row row{out};
  for (const batch_target& t : request_.targets) {
    using kind = batch_target::kind;
    switch (t.part) {
      case kind::matrix:
        for (const dd& v : m) row.add(v, m_error);
        break;
      case kind::quaternion:
        for (const dd& v : q) row.add(v, q_error);
        break;
      case kind::quaternion_xyzw:
        for (std::size_t i : {1, 2, 3, 0}) row.add(q[i], q_error);
        break;
      case kind::axis_angle:
      case kind::rotvec: {
        const dd length = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (!(length.hi > 1e6 * q_error)) return false;  // angle 0: the axis is a convention
        const bounded angle{scaled(atan2(length, q[0]), 2), 8 * q_error + step_error};
        const double axis_error = 3 * q_error / length.hi + step_error;
        const dd unit = in_radians ? dd(1) : dd_constant().degrees_per_radian;
        const double unit_size = in_radians ? 1 : 57.3;
        for (std::size_t i = 1; i <= 3; ++i) {
          const dd axis = q[i] / length;
          if (t.part == kind::axis_angle) row.add(axis, axis_error);
          else row.add(axis * angle.value * unit, unit_size * (axis_error * 3.2 + angle.error) + step_error);
        }
        if (t.part == kind::axis_angle) row.add_angle(angle, in_radians);
        break;
      }
      case kind::euler: {
        const std::optional<std::array<bounded, 3>> a = angles_of(make_fast_convention(t.conv), m, m_error);
        if (!a) return false;
        for (const bounded& b : *a) row.add_angle(b, in_radians);
        break;
      }
    }
    if (!row.ok) return false;
  }
  return row.ok;
}

void batch_converter::convert_exact(const row& r, std::vector<std::string>& out) const {
  // CLN is not thread-safe; convert_rotation holds cln_mutex() only around its own core (and
  // runs validate, which takes it too), so the batch workers take turns here, request and
  // result included, and never meet another CLN user (the constants were made before them).
  const std::lock_guard<std::mutex> turn(exact_turn_);
  convert_request request;
  request.find_lattice = false;
  request.from = request_.from;
  request.conv = request_.conv;
  request.radians = request_.radians;
  request.tolerance = request_.tolerance;
  switch (request_.from) {
    case convert_from::quaternion:
      for (int i = 0; i < 4; ++i) request.values.push_back(exact_of(r.v[static_cast<std::size_t>(slot_qw + i)]));
      break;
    case convert_from::matrix:
      for (int i = 0; i < 9; ++i) request.values.push_back(exact_of(r.v[static_cast<std::size_t>(matrix_slot(i / 3, i % 3))]));
      break;
    default:
      for (std::size_t i = 0; i < 3; ++i) request.values.push_back(exact_of(r.v[i]));
      break;
  }
  request.only_conventions.emplace();
  for (const batch_target& t : request_.targets)
    if (t.part == batch_target::kind::euler) request.only_conventions->push_back(t.conv);
  const conversion c = convert_rotation(request);
  for (const batch_target& t : request_.targets) {
    using kind = batch_target::kind;
    switch (t.part) {
      case kind::matrix:
        for (const converted_value& v : c.matrix) out.push_back(v.decimal);
        break;
      case kind::quaternion:
        for (const converted_value& v : c.quaternion) out.push_back(v.decimal);
        break;
      case kind::quaternion_xyzw:
        for (std::size_t i : {1, 2, 3, 0}) out.push_back(c.quaternion[i].decimal);
        break;
      case kind::axis_angle:
        for (const converted_value& v : c.axis) out.push_back(v.decimal);
        out.push_back(c.angle.decimal);
        break;
      case kind::rotvec:
        for (const converted_value& v : c.rotvec) out.push_back(v.decimal);
        break;
      case kind::euler:
        for (const converted_value& v : find_convention(c, t.conv).angles) out.push_back(v.decimal);
        break;
    }
  }
}

}  // namespace rotproof::validate
