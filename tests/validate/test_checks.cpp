/// @file
/// The per-row checks: verdicts, exact expected values, the precise path at a tie, notes,
/// 4x4 matrices, and every diagnosis on a row built to show it.
#include "validate/checks.hpp"
#include "validate/fast_rotation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotproof;
using namespace rotproof::validate;

namespace {

std::vector<std::string> names_for(bool angles, int matrix, bool quaternion, bool axis_angle = false) {
  std::vector<std::string> names;
  if (angles) names = {"heading", "attitude", "bank"};
  for (int r = 0; r < matrix; ++r)
    for (int c = 0; c < matrix; ++c) names.push_back("m" + std::to_string(r) + std::to_string(c));
  if (quaternion) names.insert(names.end(), {"qw", "qx", "qy", "qz"});
  if (axis_angle) names.insert(names.end(), {"axis_x", "axis_y", "axis_z", "angle"});
  return names;
}

schema make(bool angles, int matrix, bool quaternion, bool axis_angle = false) {
  return make_schema(names_for(angles, matrix, quaternion, axis_angle), angle_naming{{"heading", "attitude", "bank"}, false}, 1);
}

check_options hab_options(double tolerance = 1e-9) {
  check_options o;
  o.conv = heading_attitude_bank();
  o.tolerance = tolerance;
  return o;
}

// A row with heading-attitude-bank angles (degrees) and the matching matrix and quaternion.
row good_row(double h, double a, double b) {
  row r;
  r.line = 7;
  r.v[0] = h;
  r.v[1] = a;
  r.v[2] = b;
  const fast_convention fc = make_fast_convention(heading_attitude_bank());
  const std::array<double, 3> rad{h * degrees_to_radians, a * degrees_to_radians, b * degrees_to_radians};
  const mat3 m = matrix_from_angles(fc, rad);
  for (int i = 0; i < 9; ++i) r.v[static_cast<std::size_t>(matrix_slot(i / 3, i % 3))] = m[static_cast<std::size_t>(i)];
  const quat q = quaternion_from_angles(fc, rad);
  for (int i = 0; i < 4; ++i) r.v[static_cast<std::size_t>(slot_qw + i)] = q[static_cast<std::size_t>(i)];
  return r;
}

void set_matrix(row& r, const mat3& m) {
  for (int i = 0; i < 9; ++i) r.v[static_cast<std::size_t>(matrix_slot(i / 3, i % 3))] = m[static_cast<std::size_t>(i)];
}
mat3 matrix_of(const row& r) {
  mat3 m{};
  for (int i = 0; i < 9; ++i) m[static_cast<std::size_t>(i)] = r.v[static_cast<std::size_t>(matrix_slot(i / 3, i % 3))];
  return m;
}

}  // namespace

TEST_CASE("a correct row passes; q and -q both pass") {
  const row_checker checker(make(true, 3, true), hab_options());
  for (const std::array<double, 3>& a : {std::array<double, 3>{0, 0, 0}, {30, 45, 60}, {12.3, -45.6, 78.9}, {170, 89.5, -3}}) {
    row r = good_row(a[0], a[1], a[2]);
    CHECK_FALSE(checker.check(r).failed());
    for (int i = 0; i < 4; ++i) r.v[static_cast<std::size_t>(slot_qw + i)] *= -1;
    CHECK_FALSE(checker.check(r).failed());
  }
}

TEST_CASE("a failure reports the entry, the exact expected value, the value found and the error") {
  const row_checker checker(make(true, 3, false), hab_options());
  row r = good_row(0, 0, 45);
  r.v[matrix_slot(1, 1)] = 0.7;  // expected sqrt(2)/2
  const row_outcome o = checker.check(r);
  // Column 1 is no longer a unit vector nor orthogonal to column 2, det != 1, and the entry.
  REQUIRE(o.failures.size() == 4);
  const failure& f = o.failures.back();
  CHECK(f.kind == check_kind::matrix_vs_angles);
  CHECK(f.item == "m11");
  CHECK(f.expected_exact == "sqrt(2)/2");
  CHECK(f.found == 0.7);
  CHECK(f.error == Approx(0.00710678118654757));
  CHECK(o.failures[0].item == "(M^T M)[1][1]");
  CHECK(o.failures[1].item == "(M^T M)[1][2]");
  CHECK(o.failures[2].item == "det");
  CHECK(o.line == 7);
}

TEST_CASE("an error exactly at the tolerance passes, decided exactly; one double above fails") {
  const double tol = 1e-9;
  const row_checker checker(make(true, 3, false), hab_options(tol));
  row r = good_row(0, 0, 0);
  r.v[matrix_slot(0, 1)] = tol;  // expected 0 exactly: error = tol
  row_outcome o = checker.check(r);
  CHECK(o.precise);
  for (const failure& f : o.failures) CHECK(f.kind != check_kind::matrix_vs_angles);
  r.v[matrix_slot(0, 1)] = std::nextafter(tol, 1.0);
  o = checker.check(r);
  CHECK(o.precise);
  bool entry_failed = false;
  for (const failure& f : o.failures) entry_failed = entry_failed || (f.kind == check_kind::matrix_vs_angles && f.item == "m01");
  CHECK(entry_failed);
}

TEST_CASE("an orthogonality error within rounding of its allowed error is decided in exact arithmetic") {
  // diag(1, 1, 1 + e): (M^T M)[2][2] - 1 = 2e + e^2, allowed 2 sqrt(3) T + 3 T^2. At the root
  // e0 the double verdict is a coin toss, so CLN decides; a millionth either side is clear.
  const double tol = 1e-9;
  const double e0 = std::sqrt(1 + allowed_error(check_kind::matrix_orthogonal, tol)) - 1;
  const row_checker checker(make(false, 3, false), hab_options(tol));
  row r;
  r.line = 2;
  set_matrix(r, {1, 0, 0, 0, 1, 0, 0, 0, 1 + e0});
  CHECK(checker.check(r).precise);
  set_matrix(r, {1, 0, 0, 0, 1, 0, 0, 0, 1 + e0 * (1 + 1e-6)});
  row_outcome o = checker.check(r);
  CHECK_FALSE(o.precise);
  REQUIRE(o.failures.size() == 1);
  CHECK(o.failures[0].kind == check_kind::matrix_orthogonal);
  CHECK(o.failures[0].allowed == Approx(2 * std::sqrt(3.0) * tol));
  set_matrix(r, {1, 0, 0, 0, 1, 0, 0, 0, 1 + e0 * (1 - 1e-6)});
  CHECK_FALSE(checker.check(r).failed());
}

TEST_CASE("entries within T of a rotation never fail validity at T; a little more does") {
  // Each entry of a random rotation moved by exactly +-T (the worst case for the bounds), with
  // a quaternion moved the same way: nothing fails. Scaled by 1 + 4T, the matrix fails.
  for (double tol : {1e-9, 1e-7, 1e-4}) {
    const row_checker checker(make(false, 3, true), hab_options(tol));
    std::uint64_t state = 12345;
    const auto next = [&] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(state >> 11) * 0x1p-53;
    };
    for (int i = 0; i < 2000; ++i) {
      const row good = good_row(360 * next() - 180, 180 * next() - 90, 360 * next() - 180);
      row r = good;
      for (int k = 0; k < 9; ++k) r.v[static_cast<std::size_t>(slot_m00 + 4 * (k / 3) + k % 3)] += next() < 0.5 ? -tol : tol;
      for (int k = 0; k < 4; ++k) r.v[static_cast<std::size_t>(slot_qw + k)] += next() < 0.5 ? -tol : tol;
      const row_outcome o = checker.check(r);
      INFO("tolerance " << tol << ", row " << i);
      for (const failure& f : o.failures) {
        INFO(check_name(f.kind) << " " << f.item << " error " << f.error << " allowed " << f.allowed);
        CHECK(f.kind != check_kind::matrix_orthogonal);
        CHECK(f.kind != check_kind::matrix_determinant);
        CHECK(f.kind != check_kind::quaternion_norm);
        CHECK(f.kind != check_kind::quaternion_vs_matrix);
      }
      row scaled = good;
      for (int k = 0; k < 9; ++k) scaled.v[static_cast<std::size_t>(slot_m00 + 4 * (k / 3) + k % 3)] *= 1 + 4 * tol;
      CHECK(checker.check(scaled).failed());
    }
  }
}

TEST_CASE("tolerance_to_pass inverts allowed_error") {
  for (int k = 0; k < 11; ++k) {
    const auto kind = static_cast<check_kind>(k);
    for (double t : {1e-12, 1e-9, 1e-6, 1e-3, 0.1}) {
      INFO(check_name(kind) << " at " << t);
      CHECK(tolerance_to_pass(kind, allowed_error(kind, t)) == Approx(t).epsilon(1e-10));
    }
  }
  CHECK(allowed_error(check_kind::matrix_vs_angles, 1e-9) == 1e-9);
  CHECK(allowed_error(check_kind::matrix_orthogonal, 1e-9) > 3e-9);
}

TEST_CASE("validity alone: a matrix, a quaternion, a 4x4 matrix") {
  const row_checker m_only(make(false, 3, false), hab_options());
  row r;
  set_matrix(r, {0, -1, 0, 1, 0, 0, 0, 0, 1});
  CHECK_FALSE(m_only.check(r).failed());
  set_matrix(r, {0, 1, 0, 1, 0, 0, 0, 0, 1});  // a reflection
  row_outcome o = m_only.check(r);
  REQUIRE(o.failed());
  CHECK(o.failures[0].kind == check_kind::matrix_determinant);
  REQUIRE(o.causes.size() == 1);
  CHECK(o.causes[0].kind == cause_kind::reflection);
  CHECK(o.causes[0].text.find("a reflection") == 0);

  const row_checker q_only(make(false, 0, true), hab_options());
  row q;
  q.v[slot_qw] = 0.5;
  q.v[slot_qw + 1] = 0.5;
  q.v[slot_qw + 2] = 0.5;
  q.v[slot_qw + 3] = 0.5;
  CHECK_FALSE(q_only.check(q).failed());
  q.v[slot_qw] = 0.6;
  o = q_only.check(q);
  REQUIRE(o.failures.size() == 1);
  CHECK(o.failures[0].kind == check_kind::quaternion_norm);

  const row_checker four(make(false, 4, false), hab_options());
  row h;
  for (int i = 0; i < 4; ++i) h.v[static_cast<std::size_t>(matrix_slot(i, i))] = 1;
  h.v[matrix_slot(0, 3)] = 5;  // translation: reported, not judged
  o = four.check(h);
  CHECK_FALSE(o.failed());
  CHECK(o.translation);
  h.v[matrix_slot(3, 1)] = 0.25;
  o = four.check(h);
  REQUIRE(o.failures.size() == 1);
  CHECK(o.failures[0].kind == check_kind::matrix_bottom_row);
  CHECK(o.failures[0].item == "m31");
}

TEST_CASE("quaternion against a matrix, axis-angle against angles") {
  const row_checker qm(make(false, 3, true), hab_options());
  row r = good_row(20, 30, 40);
  CHECK_FALSE(qm.check(r).failed());
  r.v[slot_qw + 1] = -r.v[slot_qw + 1];
  CHECK(qm.check(r).failed());

  const row_checker aa(make(true, 0, false, true), hab_options());
  row a;
  a.v[0] = 90;  // heading 90: a quarter turn about +y
  a.v[slot_axis_x + 1] = 1;
  a.v[slot_axis_angle] = 90;
  CHECK_FALSE(aa.check(a).failed());
  a.v[slot_axis_angle] = -270;  // the same rotation
  CHECK_FALSE(aa.check(a).failed());
  a.v[slot_axis_angle] = 91;
  CHECK(aa.check(a).failed());
}

TEST_CASE("non-canonical angles are notes; --canonical makes them failures") {
  check_options o = hab_options();
  const row_checker notes(make(true, 3, false), o);
  const row r = good_row(270, 90, 30);  // heading out of range; bank 30 at the pole
  row_outcome out = notes.check(r);
  CHECK_FALSE(out.failed());
  REQUIRE(out.notes.size() == 2);
  CHECK(out.notes[0] == "heading 270 is outside the canonical range (-180, 180]");
  CHECK(out.notes[1] == "bank 30 at a singularity (attitude 90): another choice of the free angle (canonical: bank 0)");
  o.canonical = true;
  const row_checker strict(make(true, 3, false), o);
  out = strict.check(r);
  REQUIRE(out.failures.size() == 2);
  CHECK(out.failures[0].kind == check_kind::canonical_range);
  CHECK(out.failures[1].kind == check_kind::free_angle);
}

TEST_CASE("diagnosis names the mistake that explains the row") {
  const row_checker checker(make(true, 3, true), hab_options());
  const row good = good_row(30, 20, 40);
  const auto cause = [&](const row& r) {
    const row_outcome o = checker.check(r);
    REQUIRE(o.failed());
    std::string text;
    for (const auto& c : o.causes) text += (text.empty() ? "" : "; ") + c.text;
    return text;
  };
  row r = good;
  set_matrix(r, transpose(matrix_of(good)));
  // Only the matrix is transposed (the quaternion is right): the row does not fit the passive convention.
  CHECK(cause(r) == "the transposed matrix: active and passive mixed up");

  r = good;
  set_matrix(r, matrix_from_angles(make_fast_convention(find_convention("extrinsic-yzx")),
                                   {30 * degrees_to_radians, 20 * degrees_to_radians, 40 * degrees_to_radians}));
  CHECK(cause(r) == "the same axes in reversed order: intrinsic read as extrinsic (the row fits extrinsic-YZX)");

  r = good;
  set_matrix(r, matrix_from_angles(make_fast_convention(find_convention("ZYX")),
                                   {30 * degrees_to_radians, 20 * degrees_to_radians, 40 * degrees_to_radians}));
  CHECK(cause(r) == "another convention: the row fits intrinsic-ZYX");

  r = good;
  set_matrix(r, matrix_from_angles(make_fast_convention(heading_attitude_bank()), {30, 20, 40}));
  CHECK(cause(r) == "degrees read as radians: the matrix is that of the angles taken in radians (if the file's angles "
                   "are radians, pass --angles rad)");

  r = good;
  mat3 m = matrix_of(good);
  for (double& e : m) e *= 1.5;
  set_matrix(r, m);
  CHECK(cause(r) == "a uniform scale: the matrix is 1.5 times a rotation");

  r = good;
  for (int i = 0; i < 4; ++i) r.v[static_cast<std::size_t>(slot_qw + i)] = good.v[static_cast<std::size_t>(slot_qw + (i + 1) % 4)];
  CHECK(cause(r) == "a quaternion in (x, y, z, w) order: the columns qw qx qy qz hold x, y, z, w");

  r = good;
  for (int i = 1; i < 4; ++i) r.v[static_cast<std::size_t>(slot_qw + i)] *= -1;
  CHECK(cause(r).rfind("the conjugate quaternion", 0) == 0);

  // A decoder that snaps at the pole: the matrix has attitude 88, the angles say 90.
  r = good_row(10, 88, 0);
  const mat3 near_pole = matrix_of(r);
  r = good_row(10, 90, 0);
  set_matrix(r, near_pole);
  for (int i = 0; i < 4; ++i) r.v[static_cast<std::size_t>(slot_qw + i)] = good_row(10, 88, 0).v[static_cast<std::size_t>(slot_qw + i)];
  CHECK(cause(r).rfind("angles snapped at a pole: attitude is 90 but the matrix has attitude 88", 0) == 0);

  // A sign flipped in one entry: nothing explains it.
  r = good;
  r.v[matrix_slot(0, 1)] *= -1;
  CHECK(cause(r).empty());
}
