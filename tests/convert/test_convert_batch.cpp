/// @file
/// The batch converter's fast path (double-double with error bounds) against the exact path
/// (convert_rotation in CLN), value for value, and its certified decimals against CLN's.
#include "rotproof/convention.hpp"
#include "validate/batch_convert.hpp"
#include "validate/convert.hpp"
#include "validate/convert_decimal.hpp"
#include "validate/double_double_decimal.hpp"
#include "validate/double_double_trig.hpp"
#include "validate/fast_rotation.hpp"

#include <catch2/catch.hpp>

#include <cln/rational.h>
#include <cln/real.h>

#include <random>
#include <string>
#include <vector>

using namespace rotproof;
using namespace rotproof::validate;

namespace {

convention named(const std::string& spelling, bool passive = false) { return find_convention(spelling, passive); }

batch_request every_target(const convention& from, const convention& to, bool radians) {
  batch_request r;
  r.conv = from;
  r.radians = radians;
  using kind = batch_target::kind;
  r.targets = {{kind::quaternion, {}, {}}, {kind::matrix, {}, {}}, {kind::axis_angle, {}, {}}, {kind::rotvec, {}, {}},
               {kind::euler, to, to.id}};
  return r;
}

row angles_row(double a, double b, double c) {
  row r;
  r.v[0] = a;
  r.v[1] = b;
  r.v[2] = c;
  return r;
}

// What the exact path gives for the row, in batch_columns' order (convert_rotation directly).
std::vector<std::string> exact_fields(const batch_request& request, const row& r) {
  convert_request c;
  c.conv = request.conv;
  c.radians = request.radians;
  for (int i = 0; i < 3; ++i) c.values.push_back({exact(cln::rational(cln::cl_R(cln::cl_DF(r.v[static_cast<std::size_t>(i)])))), 0});
  c.only_conventions = std::vector<convention>{request.targets.back().conv};
  const conversion out = convert_rotation(c);
  std::vector<std::string> fields;
  for (const converted_value& v : out.quaternion) fields.push_back(v.decimal);
  for (const converted_value& v : out.matrix) fields.push_back(v.decimal);
  for (const converted_value& v : out.axis) fields.push_back(v.decimal);
  fields.push_back(out.angle.decimal);
  for (const converted_value& v : out.rotvec) fields.push_back(v.decimal);
  for (const converted_euler& e : out.conventions)
    if (e.conv->id == request.targets.back().conv.id && e.passive == request.targets.back().conv.passive)
      for (const converted_value& v : e.angles) fields.push_back(v.decimal);
  return fields;
}

}  // namespace

TEST_CASE("batch: the fast path's decimals are the exact path's, for random rows of several conventions") {
  std::mt19937_64 random(20261217);
  std::uniform_real_distribution<double> angle(-180, 180);
  const std::vector<std::pair<convention, convention>> pairs{
      {named("YZX"), named("ZYX")},
      {named("intrinsic-XYZ", true), named("extrinsic-ZXZ")},
      {named("extrinsic-YXY"), named("intrinsic-XZY", true)},
      {named("ZXZ"), named("xyz")}};
  for (const bool radians : {false, true}) {
    for (const auto& [from, to] : pairs) {
      const batch_converter converter(every_target(from, to, radians));
      const batch_request request = every_target(from, to, radians);
      for (int n = 0; n < 25; ++n) {
        const double scale = radians ? 3.141592653589793 / 180 : 1;
        const row r = angles_row(angle(random) * scale, angle(random) * scale / 2, angle(random) * scale);
        std::vector<std::string> fast;
        converter.convert(r, fast);
        INFO(from.full_id() << " -> " << to.full_id() << " " << r.v[0] << ", " << r.v[1] << ", " << r.v[2]);
        CHECK(fast == exact_fields(request, r));
      }
      CHECK(converter.exact_rows() == 0);  // no random row needs the exact path
    }
  }
}

TEST_CASE("batch: rows the bounds cannot decide take the exact path and agree with it") {
  const batch_request request = every_target(named("YZX"), named("ZYX"), false);
  const batch_converter converter(request);
  // The identity (exact zeros), a gimbal lock of the output (ZYX pitch 90), a half turn (w = 0),
  // and an angle of exactly 180 (the end of the canonical range).
  for (const row& r : {angles_row(0, 0, 0), angles_row(90, 0, 0), angles_row(0, 180, 0), angles_row(30, 45, 180),
                       angles_row(0.5, 0.25, -0.125)}) {
    std::vector<std::string> fields;
    converter.convert(r, fields);
    CHECK(fields == exact_fields(request, r));
  }
  CHECK(converter.exact_rows() == 4);  // all but the last row
}

TEST_CASE("batch: certified decimals are CLN's correctly rounded ones, and undecided at a rounding boundary") {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int n = 0; n < 2000; ++n) {
    const double_double v = double_double(unit(random)) * double_double(unit(random)) +
                            double_double(unit(random) * 1e-17) * double_double(unit(random));
    const cln::cl_R exact_v = cln::rational(cln::cl_R(cln::cl_DF(v.hi))) + cln::rational(cln::cl_R(cln::cl_DF(v.lo)));
    const std::optional<std::string> fast = certified_17_digits(v, 1e-29);
    REQUIRE(fast);
    CHECK(*fast == round_to_17_digits(exact_v, 0).value());
  }
  // 0.5 + 5e-18 is (to 1e-34) the half between 0.5 and 0.50000000000000001: undecided.
  CHECK_FALSE(certified_17_digits(double_double(1.5), 1.0));            // the bound reaches zero
  CHECK_FALSE(certified_17_digits(double_double(0.5, 5e-18), 1e-29));
  CHECK_FALSE(certified_17_digits(double_double(1e-30), 1e-29));        // below its own bound
  CHECK(*certified_17_digits(double_double(0.5, 4e-18), 1e-29) == "0.5");
  CHECK(*certified_17_digits(double_double(0.5, 6e-18), 1e-29) == "0.50000000000000001");
}

TEST_CASE("batch: double-double sine, cosine and atan2 agree with CLN to 1e-30") {
  const cln::float_format_t format = cln::float_format(50);
  for (double x = -7; x <= 7; x += 0.37) {
    const dd_sin_cos sc = sin_cos(double_double(x, x * 1e-17));
    const cln::cl_R exact_x = cln::cl_float(cln::rational(cln::cl_R(cln::cl_DF(x))) + cln::rational(cln::cl_R(cln::cl_DF(x * 1e-17))), format);
    const auto value = [](const double_double& d) { return cln::rational(cln::cl_R(cln::cl_DF(d.hi))) + cln::rational(cln::cl_R(cln::cl_DF(d.lo))); };
    CHECK(cln::abs(value(sc.sin) - cln::sin(exact_x)) < cln::cl_float(1e-30, format));
    CHECK(cln::abs(value(sc.cos) - cln::cos(exact_x)) < cln::cl_float(1e-30, format));
    const double_double back = atan2(sc.sin, sc.cos);
    const cln::cl_R wrapped = exact_x - 2 * cln::pi(format) * cln::round1(exact_x / (2 * cln::pi(format)));
    CHECK(cln::abs(value(back) - wrapped) < cln::cl_float(1e-30, format));
  }
}

namespace {

// What the exact path gives for a quaternion or matrix row (convert_rotation directly).
std::vector<std::string> exact_fields_of(convert_from from, const std::vector<double>& values, const convention& to) {
  convert_request c;
  c.from = from;
  for (const double v : values) c.values.push_back({exact(cln::rational(cln::cl_R(cln::cl_DF(v)))), 0});
  c.only_conventions = std::vector<convention>{to};
  const conversion out = convert_rotation(c);
  std::vector<std::string> fields;
  for (const converted_value& v : out.quaternion) fields.push_back(v.decimal);
  for (const converted_value& v : out.matrix) fields.push_back(v.decimal);
  for (const converted_euler& e : out.conventions)
    if (e.conv->id == to.id && e.passive == to.passive)
      for (const converted_value& v : e.angles) fields.push_back(v.decimal);
  return fields;
}

}  // namespace

TEST_CASE("batch: quaternion and matrix rows (doubles, not exactly unit or orthogonal) agree with the exact path") {
  using kind = batch_target::kind;
  std::mt19937_64 random(18);
  std::normal_distribution<double> normal(0, 1);
  const convention to = named("ZXY", true);
  for (const convert_from from : {convert_from::quaternion, convert_from::matrix}) {
    batch_request request;
    request.from = from;
    request.targets = {{kind::quaternion, {}, {}}, {kind::matrix, {}, {}}, {kind::euler, to, to.id}};
    const batch_converter converter(request);
    for (int n = 0; n < 20; ++n) {
      // A random rotation's quaternion or matrix, rounded to doubles as a library writes it.
      std::array<double, 4> q{normal(random), normal(random), normal(random), normal(random)};
      const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (double& c : q) c /= length;
      row r;
      std::vector<double> values;
      if (from == convert_from::quaternion) {
        values.assign(q.begin(), q.end());
        for (int i = 0; i < 4; ++i) r.v[static_cast<std::size_t>(slot_qw + i)] = q[static_cast<std::size_t>(i)];
      } else {
        const mat3 m = matrix_from_quaternion(q);
        values.assign(m.begin(), m.end());
        for (int i = 0; i < 9; ++i) r.v[static_cast<std::size_t>(matrix_slot(i / 3, i % 3))] = m[static_cast<std::size_t>(i)];
      }
      std::vector<std::string> fast;
      converter.convert(r, fast);
      CHECK(fast == exact_fields_of(from, values, to));
    }
    CHECK(converter.exact_rows() == 0);
    // Beyond the tolerance: refused with the exact path's reason.
    row scaled_row;
    for (int i = 0; i < 4; ++i) scaled_row.v[static_cast<std::size_t>(slot_qw + i)] = 0.6;
    for (int i = 0; i < 3; ++i) scaled_row.v[static_cast<std::size_t>(matrix_slot(i, i))] = 1.2;
    std::vector<std::string> fields;
    CHECK_THROWS_AS(converter.convert(scaled_row, fields), convert_refusal);
  }
}

TEST_CASE("batch: close calls the review found: tolerance 0, signs and axes of tiny components, huge angles") {
  using kind = batch_target::kind;
  batch_request q_request;
  q_request.from = convert_from::quaternion;
  q_request.targets = {{kind::quaternion, {}, {}}, {kind::axis_angle, {}, {}}};
  const auto quaternion_row = [](double w, double x, double y, double z) {
    row r;
    r.v[slot_qw] = w;
    r.v[slot_qw + 1] = x;
    r.v[slot_qw + 2] = y;
    r.v[slot_qw + 3] = z;
    return r;
  };
  std::vector<std::string> fields;
  // |q|^2 - 1 = -5.6e-17 is invisible in double but not to the exact path: refused at tolerance 0.
  q_request.tolerance = 0;
  const batch_converter strict(q_request);
  CHECK_THROWS_AS(strict.convert(quaternion_row(0.5, 0.5, 0.5, 0.49999999999999994), fields), convert_refusal);
  // A w of -1e-30 is the first non-zero component: the sign flips it to 1e-30 and x to -1.
  q_request.tolerance = 1e-9;
  const batch_converter loose(q_request);
  fields.clear();
  loose.convert(quaternion_row(-1e-30, 1, 0, 0), fields);
  CHECK(fields[0] == "1.0000000000000001e-30");  // the double nearest 1e-30, to 17 digits
  CHECK(fields[1] == "-1");
  // An axis of two tiny components is an axis, not the convention (1, 0, 0) of angle 0.
  fields.clear();
  loose.convert(quaternion_row(1, 1e-30, 1e-30, 0), fields);
  CHECK(fields[4] == "0.70710678118654752");
  CHECK(fields[5] == "0.70710678118654752");
  CHECK(fields[6] == "0");
  // 1e30 degrees is fmod(1e30, 360) degrees: the exact path takes the turns off exactly.
  batch_request e_request;
  e_request.targets = {{kind::quaternion, {}, {}}};
  const batch_converter euler(e_request);
  std::vector<std::string> huge, reduced;
  euler.convert(angles_row(1e30, 0, 0), huge);
  euler.convert(angles_row(std::fmod(1e30, 360.0), 0, 0), reduced);
  CHECK(huge == reduced);
}
