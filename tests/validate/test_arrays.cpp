/// @file
/// validate and detect on arrays: the same verdicts, causes and summary as on a file of the
/// same rows; layouts; bad arrays; the conformance drivers pass a right function and refute
/// wrong ones with the right cause.
#include "validate/arrays.hpp"
#include "validate/conformance.hpp"
#include "validate/vectors.hpp"

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

using namespace rotproof;
using namespace rotproof::validate;

// Named, not anonymous: the test files are compiled as one unit (unity build).
namespace arrays_test {

using mat = std::array<double, 9>;
constexpr double radians_per_degree = M_PI / 180;

mat multiply(const mat& a, const mat& b) {
  mat p{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(3 * r + c)] += a[static_cast<std::size_t>(3 * r + k)] * b[static_cast<std::size_t>(3 * k + c)];
  return p;
}
mat transposed(const mat& m) { return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}; }
// Elementary rotations written out here, independently of rotproof's own.
mat rx(double t) { return {1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t)}; }
mat ry(double t) { return {std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t)}; }
mat rz(double t) { return {std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1}; }

// heading-attitude-bank: R = Ry(h) Rz(a) Rx(b), angles in degrees.
mat hab_matrix(const std::array<double, 3>& d) {
  return multiply(multiply(ry(d[0] * radians_per_degree), rz(d[1] * radians_per_degree)), rx(d[2] * radians_per_degree));
}

conformance_options yzx_options() {
  conformance_options o;
  o.check.conv = find_convention("YZX");
  o.step = 30;
  o.random = 200;
  return o;
}

bool has_cause(const array_validation& v, cause_kind kind) {
  for (const row_outcome& o : v.reported)
    for (const cause& c : o.causes)
      if (c.kind == kind) return true;
  return false;
}

// The rows of vectors as CSV (angles, matrix, quaternion) in a temporary file, run through the
// file path.
struct file_run {
  validation_summary summary;
  std::vector<row_outcome> reported;
};
file_run validate_as_file(const std::vector<test_vector>& rows, const std::vector<mat>& matrices, const check_options& o) {
  char name[] = "/tmp/rotproof-arrays-XXXXXX";
  const int fd = ::mkstemp(name);
  REQUIRE(fd >= 0);
  ::close(fd);
  {
    std::ofstream out(name);
    out << "heading,attitude,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22,qw,qx,qy,qz\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      out << fmt::format("{:.17g},{:.17g},{:.17g}", rows[i].angles[0], rows[i].angles[1], rows[i].angles[2]);
      for (double x : matrices[i]) out << fmt::format(",{:.17g}", x);
      for (double x : rows[i].quaternion) out << fmt::format(",{:.17g}", x);
      out << "\n";
    }
  }
  validation_request request;
  request.path = name;
  request.options = o;
  file_run run;
  run.summary = run_validation(request, {}, [&](const row_outcome& r) { run.reported.push_back(r); });
  std::remove(name);
  return run;
}

}  // namespace arrays_test

using namespace arrays_test;

TEST_CASE("arrays and a file of the same rows give the same verdicts, causes and summary") {
  vectors_request request;
  request.conv = find_convention("YZX");
  request.step = 45;
  request.random = 50;
  request.stress = true;
  const std::vector<test_vector> rows = vector_set(request);
  std::vector<mat> matrices;
  std::vector<double> angles, flat, quats;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    mat m = rows[i].matrix;
    if (i % 7 == 3) m = transposed(m);        // some rows transposed
    if (i % 11 == 5) m[4] += 1e-6;             // some with one entry off
    matrices.push_back(m);
    angles.insert(angles.end(), rows[i].angles.begin(), rows[i].angles.end());
    flat.insert(flat.end(), m.begin(), m.end());
    quats.insert(quats.end(), rows[i].quaternion.begin(), rows[i].quaternion.end());
  }
  check_options o;
  o.conv = request.conv;
  rotation_arrays in;
  in.rows = static_cast<long>(rows.size());
  in.angles = angles.data();
  in.matrices = flat.data();
  in.quaternions = quats.data();
  const array_validation a = validate_arrays(in, o, 2);
  const file_run f = validate_as_file(rows, matrices, o);

  REQUIRE(a.summary.failed > 20);  // the corruptions are seen at all
  CHECK(a.summary.rows == f.summary.rows);
  CHECK(a.summary.failed == f.summary.failed);
  CHECK(a.summary.notes == f.summary.notes);
  CHECK(a.summary.precise_rows == f.summary.precise_rows);
  CHECK(a.summary.max_error == f.summary.max_error);
  CHECK(a.summary.max_error_line == f.summary.max_error_line - 2);  // index 0 is line 2 (after the header)
  REQUIRE(a.reported.size() == f.reported.size());
  for (std::size_t i = 0; i < a.reported.size(); ++i) {
    const row_outcome& x = a.reported[i];
    const row_outcome& y = f.reported[i];
    CHECK(x.line == y.line - 2);
    REQUIRE(x.failures.size() == y.failures.size());
    for (std::size_t k = 0; k < x.failures.size(); ++k) {
      CHECK(x.failures[k].item == y.failures[k].item);
      CHECK(x.failures[k].found == y.failures[k].found);
      CHECK(x.failures[k].expected_exact == y.failures[k].expected_exact);
    }
    REQUIRE(x.causes.size() == y.causes.size());
    for (std::size_t k = 0; k < x.causes.size(); ++k) CHECK(x.causes[k].text == y.causes[k].text);
  }
  CHECK(has_cause(a, cause_kind::transposed_matrix));
  CHECK(a.causes.of(cause_kind::transposed_matrix).rows > 0);
  // One thread and two give the same.
  const array_validation serial = validate_arrays(in, o, 1);
  CHECK(verdict_text(serial, o) == verdict_text(a, o));
}

TEST_CASE("arrays: column-major matrices and scalar-last quaternions are read as laid out") {
  const std::array<double, 3> angles{30, 45, 60};
  const mat m = hab_matrix(angles);
  const mat column_major = transposed(m);  // the same matrix stored column by column
  check_options o;
  o.conv = find_convention("YZX");
  rotation_arrays in;
  in.rows = 1;
  in.angles = angles.data();
  in.matrices = column_major.data();
  in.layout = matrix_layout::column_major;
  CHECK(validate_arrays(in, o).ok());
  in.layout = matrix_layout::row_major;  // read as rows, it is the transpose: refuted
  const array_validation wrong = validate_arrays(in, o);
  CHECK_FALSE(wrong.ok());
  CHECK(has_cause(wrong, cause_kind::transposed_matrix));

  vectors_request request;
  request.conv = o.conv;
  request.random = 1;
  const test_vector v = vector_set(request).back();  // a random rotation: no symmetry hides the swap
  const std::array<double, 4> xyzw{v.quaternion[1], v.quaternion[2], v.quaternion[3], v.quaternion[0]};
  rotation_arrays q;
  q.rows = 1;
  q.angles = v.angles.data();
  q.quaternions = xyzw.data();
  q.quaternion_order = quaternion_layout::scalar_last;
  CHECK(validate_arrays(q, o).ok());
  q.quaternion_order = quaternion_layout::scalar_first;
  const array_validation swapped = validate_arrays(q, o);
  CHECK_FALSE(swapped.ok());
  CHECK(has_cause(swapped, cause_kind::quaternion_xyzw));
}

TEST_CASE("arrays: bad arrays are refused with the array, row and column") {
  check_options o;
  o.conv = find_convention("YZX");
  std::array<double, 8> q{1, 0, 0, 0, 1, 0, 0, std::nan("")};
  rotation_arrays in;
  in.rows = 2;
  in.quaternions = q.data();
  CHECK_THROWS_WITH(validate_arrays(in, o), "quaternions[1, 3] is nan (expected a finite number)");
  q[7] = 0;
  CHECK(validate_arrays(in, o).ok());
  in.rows = 0;
  CHECK_THROWS_AS(validate_arrays(in, o), array_error);
  rotation_arrays angles_only;
  const std::array<double, 3> a{0, 0, 0};
  angles_only.rows = 1;
  angles_only.angles = a.data();
  CHECK_THROWS_WITH(validate_arrays(angles_only, o), Catch::Contains("angles alone"));
  rotation_arrays five = angles_only;
  five.matrices = q.data();
  five.matrix_size = 5;
  CHECK_THROWS_WITH(validate_arrays(five, o), Catch::Contains("matrix size 5"));
  CHECK_THROWS_AS(detect_arrays(angles_only, 1e-9), array_error);
}

TEST_CASE("verdict_text is validate's text with rows by index") {
  const std::array<double, 3> angles{30, 45, 60};
  const mat m = transposed(hab_matrix(angles));
  check_options o;
  o.conv = find_convention("YZX");
  rotation_arrays in;
  in.rows = 1;
  in.angles = angles.data();
  in.matrices = m.data();
  const std::string text = verdict_text(validate_arrays(in, o), o);
  CHECK_THAT(text, Catch::StartsWith("row 0: FAIL matrix-vs-angles"));
  CHECK_THAT(text, Catch::Contains("row 0: likely cause: the transposed matrix"));
  CHECK_THAT(text, Catch::Contains("rows: 1, passed: 0, failed: 1, largest error: "));
  CHECK_THAT(text, Catch::Contains(" at row 0\n"));
}

TEST_CASE("detect on arrays finds the convention of the rows") {
  vectors_request request;
  request.conv = find_convention("YZX");
  request.random = 20;
  std::vector<double> angles, matrices;
  for (const test_vector& v : vector_set(request)) {
    angles.insert(angles.end(), v.angles.begin(), v.angles.end());
    matrices.insert(matrices.end(), v.matrix.begin(), v.matrix.end());
  }
  rotation_arrays in;
  in.rows = static_cast<long>(angles.size() / 3);
  in.angles = angles.data();
  in.matrices = matrices.data();
  const detect_result d = detect_arrays(in, 1e-9);
  REQUIRE(d.fits.size() == 1);
  CHECK(d.fits[0].conv.id == request.conv.id);
  CHECK_FALSE(d.fits[0].conv.passive);
  CHECK(d.fits[0].degrees);
  CHECK(d.rows == in.rows);
}

TEST_CASE("conformance: a right angles-to-matrix function passes, wrong ones fail with their cause") {
  const conformance_options o = yzx_options();
  const conformance_report right = check_angles_to_matrix(hab_matrix, o);
  INFO(right.text());
  CHECK(right.ok());
  CHECK(right.result.summary.rows > 1000);  // grid, random and stress rows all driven

  const conformance_report transposed_fn =
      check_angles_to_matrix([](const std::array<double, 3>& a) { return transposed(hab_matrix(a)); }, o);
  CHECK_FALSE(transposed_fn.ok());
  CHECK(transposed_fn.result.causes.of(cause_kind::transposed_matrix).rows > 0);
  CHECK_THAT(transposed_fn.text(), Catch::Contains("likely cause: the transposed matrix"));

  const conformance_report reversed = check_angles_to_matrix(
      [](const std::array<double, 3>& d) {
        return multiply(multiply(rx(d[2] * radians_per_degree), rz(d[1] * radians_per_degree)), ry(d[0] * radians_per_degree));
      },
      o);
  CHECK_FALSE(reversed.ok());
  CHECK(reversed.result.causes.of(cause_kind::reversed_order).rows > 0);

  // Radians claimed, degrees computed with: every non-zero row fails.
  conformance_options radians = o;
  radians.check.degrees = false;
  const conformance_report unit = check_angles_to_matrix(hab_matrix, radians);
  CHECK_FALSE(unit.ok());
  CHECK(unit.result.causes.of(cause_kind::radians_as_degrees).rows > 0);
  // The text names the API's option, not the command line's flags.
  CHECK_THAT(unit.text(), Catch::Contains("if the angles are degrees, set check_options::degrees = true"));
  CHECK_THAT(unit.text(), !Catch::Contains("--"));
  // The same function handed as column-major is its transpose.
  CHECK_FALSE(check_angles_to_matrix(hab_matrix, o, matrix_layout::column_major).ok());
  CHECK(check_angles_to_matrix([](const std::array<double, 3>& a) { return transposed(hab_matrix(a)); }, o,
                               matrix_layout::column_major)
            .ok());
}

TEST_CASE("conformance: a decoder is checked by the rotation its angles give") {
  const conformance_options o = yzx_options();
  // R = Ry(h) Rz(a) Rx(b): m10 = sin a, m11 = cos a cos b, m12 = -cos a sin b, m00 = cos h cos a,
  // m20 = -sin h cos a; at the poles (cos a = 0: m10 is 1 in double already 1e-7 degrees away, so
  // the test is on cos a itself) bank 0 and heading from m02, m22. The attitude
  // by atan2 against the column's other two entries: asin loses half the digits next to +-1.
  const auto decode = [](const mat& m) -> std::array<double, 3> {
    const double cos_a = std::hypot(m[0], m[6]);
    const double a = std::atan2(m[3], cos_a);
    if (cos_a == 0) return {std::atan2(m[2], m[8]) / radians_per_degree, a / radians_per_degree, 0};
    return {std::atan2(-m[6], m[0]) / radians_per_degree, a / radians_per_degree, std::atan2(-m[5], m[4]) / radians_per_degree};
  };
  const conformance_report right = check_matrix_to_angles(decode, o);
  INFO(right.text());
  CHECK(right.ok());
  // Wrong at the poles: the heading there taken as if the bank were 0 in the general formula.
  const auto pole_blind = [](const mat& m) -> std::array<double, 3> {
    const double a = std::asin(std::fmax(-1.0, std::fmin(1.0, m[3])));
    return {std::atan2(-m[6], m[0]) / radians_per_degree, a / radians_per_degree, std::atan2(-m[5], m[4]) / radians_per_degree};
  };
  const conformance_report wrong = check_matrix_to_angles(pole_blind, o);
  CHECK_FALSE(wrong.ok());
  long pole_failures = 0;
  for (const auto& f : wrong.result.summary.families)
    if (f.family == "pole") pole_failures = f.failed;
  CHECK(pole_failures > 0);
  // The asin decoder, right away from the poles, loses digits next to them: rotproof says so.
  const auto by_asin = [&](const mat& m) -> std::array<double, 3> {
    std::array<double, 3> a = decode(m);
    a[1] = std::asin(std::fmax(-1.0, std::fmin(1.0, m[3]))) / radians_per_degree;
    return a;
  };
  const conformance_report imprecise = check_matrix_to_angles(by_asin, o);
  CHECK_FALSE(imprecise.ok());
  CHECK(imprecise.result.causes.of(cause_kind::precision_lost_at_pole).rows > 0);
}

TEST_CASE("conformance: angles to quaternion, either order") {
  const conformance_options o = yzx_options();
  vectors_request request;
  request.conv = o.check.conv;
  request.step = o.step;
  request.random = o.random;
  request.stress = o.stress;
  // The reference quaternion of each vector, found by its angles (the driver hands the angles in order).
  const std::vector<test_vector> vectors = vector_set(request);
  std::size_t next = 0;
  const auto from_table = [&](const std::array<double, 3>&) { return vectors[next++].quaternion; };
  CHECK(check_angles_to_quaternion(from_table, o).ok());
  next = 0;
  const auto xyzw = [&](const std::array<double, 3>&) {
    const auto& q = vectors[next++].quaternion;
    return std::array<double, 4>{q[1], q[2], q[3], q[0]};
  };
  CHECK(check_angles_to_quaternion(xyzw, o, quaternion_layout::scalar_last).ok());
  next = 0;
  const conformance_report swapped = check_angles_to_quaternion(xyzw, o, quaternion_layout::scalar_first);
  CHECK_FALSE(swapped.ok());
  CHECK(swapped.result.causes.of(cause_kind::quaternion_xyzw).rows > 0);
}
