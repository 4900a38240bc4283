/// @file
/// The Euler decoder, the stress families, and each cause of a failing row on rows built to
/// show it (every convention and pole where the cause concerns poles), plus rows no cause fits.
#include "all_conventions_48.hpp"
#include "validate/checks.hpp"
#include "validate/euler_decode.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/stress_vectors.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

using namespace rotproof;
using namespace rotproof::validate;

using rotproof_test::all_48;

namespace diagnosis_test {

std::array<double, 3> to_radians(const std::array<double, 3>& d) {
  return {d[0] * degrees_to_radians, d[1] * degrees_to_radians, d[2] * degrees_to_radians};
}

bool same(const mat3& a, const mat3& b, double tol) {
  for (std::size_t i = 0; i < 9; ++i)
    if (!(std::fabs(a[i] - b[i]) <= tol)) return false;
  return true;
}

// A row of angles (in the unit of `degrees`) and a matrix, for conv's angle names.
struct row_maker {
  convention conv;
  bool degrees = true;
  schema s;
  explicit row_maker(const convention& c, bool deg = true) : conv(c), degrees(deg) {
    std::vector<std::string> names{c.angle_names[0], c.angle_names[1], c.angle_names[2]};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) names.push_back("m" + std::to_string(r) + std::to_string(k));
    s = make_schema(names, angle_naming{c.angle_names, false}, 1);
  }
  row make(const std::array<double, 3>& angles, const mat3& m) const {
    row r;
    r.line = 2;
    for (std::size_t i = 0; i < 3; ++i) r.v[i] = angles[i];
    for (std::size_t i = 0; i < 9; ++i) r.v[static_cast<std::size_t>(matrix_slot(static_cast<int>(i / 3), static_cast<int>(i % 3)))] = m[i];
    return r;
  }
  row_outcome check(const row& r, double tolerance = 1e-9) const {
    check_options o;
    o.conv = conv;
    o.degrees = degrees;
    o.tolerance = tolerance;
    return row_checker(s, o).check(r);
  }
};

std::vector<cause_kind> kinds(const row_outcome& o) {
  std::vector<cause_kind> out;
  for (const cause& c : o.causes) out.push_back(c.kind);
  return out;
}

// The two singular middle angles (degrees) and a direction into the canonical range.
std::array<std::array<double, 2>, 2> poles_of(const convention& c) {
  if (c.is_proper_euler()) return {{{0, 1}, {180, -1}}};
  return {{{90, -1}, {-90, 1}}};
}

}  // namespace diagnosis_test

using namespace diagnosis_test;

TEST_CASE("angles_from_matrix rebuilds the matrix for every convention, active and passive") {
  std::uint64_t state = 99;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  for (const convention& c : all_48()) {
    const fast_convention fc = make_fast_convention(c);
    INFO(c.full_id());
    for (int i = 0; i < 200; ++i) {
      const double middle = c.is_proper_euler() ? 180 * next() : 180 * next() - 90;
      const std::array<double, 3> a = to_radians({360 * next() - 180, middle, 360 * next() - 180});
      const mat3 m = matrix_from_angles(fc, a);
      const std::array<double, 3> back = angles_from_matrix(fc, m);
      CHECK(same(matrix_from_angles(fc, back), m, 1e-12));
      CHECK(std::fabs(back[1] - a[1]) < 1e-9);  // the middle angle is unique in its range
    }
    // At each pole: the forced decode puts the third angle at 0 and first +- third into the
    // first; both decodes rebuild the matrix.
    for (const auto& [pole, inward] : poles_of(c)) {
      (void)inward;
      const mat3 m = matrix_from_angles(fc, to_radians({30, pole, 45}));
      CHECK(same(matrix_from_angles(fc, angles_from_matrix(fc, m)), m, 1e-12));
      const std::array<double, 3> forced = angles_from_matrix_third_zero(fc, m);
      CHECK(forced[2] == 0);
      CHECK(same(matrix_from_angles(fc, forced), m, 1e-12));
      const pole_entry pe = pole_entry_of(fc);
      CHECK(std::fabs(pe.sign * m[pe.index] - (c.is_proper_euler() ? std::cos(pole * degrees_to_radians)
                                                                    : std::sin(pole * degrees_to_radians))) < 1e-15);
    }
  }
}

TEST_CASE("the stress families: where decoders break, every row a rotation of its family") {
  for (const convention& c : all_conventions()) {
    INFO(c.id);
    const std::vector<stress_case> cases = stress_cases(c);
    std::map<std::string, int> count;
    for (const stress_case& k : cases) ++count[k.family];
    for (int e = 1; e <= 9; ++e) CHECK(count["near-pole-1e-" + std::to_string(e)] == 6);
    CHECK(count["pole"] == 8);
    CHECK(count["half-turn"] == 13);
    CHECK(count["signed-permutation"] == 24);
    CHECK(count["near-identity-1e-9"] == 4);
    const fast_convention fc = make_fast_convention(c);
    std::set<std::vector<double>> permutations;
    for (const stress_case& k : cases) {
      const mat3 m = matrix_from_angles(fc, to_radians(k.degrees));
      if (k.family == "signed-permutation") {
        std::vector<double> rounded;
        for (double x : m) rounded.push_back(std::round(x));
        CHECK(same(m, mat3{rounded[0], rounded[1], rounded[2], rounded[3], rounded[4], rounded[5], rounded[6], rounded[7], rounded[8]}, 1e-15));
        permutations.insert(rounded);
      }
      if (k.family == "half-turn") CHECK(std::fabs(quaternion_from_angles(fc, to_radians(k.degrees))[0]) < 1e-15);
      if (k.family.rfind("near-pole-1e-", 0) == 0) {
        const double distance = std::pow(10.0, -std::stoi(k.family.substr(13)));
        double nearest = 1e9;
        for (const auto& [pole, inward] : poles_of(c)) nearest = std::fmin(nearest, std::fabs(k.degrees[1] - pole));
        CHECK(nearest == Approx(distance).epsilon(1e-4));  // 90 - 1e-9 keeps about 5 digits of the 1e-9
      }
    }
    CHECK(permutations.size() == 24);
  }
}

TEST_CASE("a pole test with a threshold: the third angle forced to 0 near every pole of every convention") {
  for (const convention& c : all_48()) {
    const fast_convention fc = make_fast_convention(c);
    const row_maker maker(c);
    for (const auto& [pole, inward] : poles_of(c)) {
      INFO(c.full_id() << " pole " << pole);
      // 0.001 degrees from the pole: |pole entry| = cos(1.7e-5) = 1 - 1.5e-10.
      const mat3 m = matrix_from_angles(fc, to_radians({30, pole + inward * 1e-3, 40}));
      std::array<double, 3> decoded = angles_from_matrix_third_zero(fc, m);
      for (double& x : decoded) x /= degrees_to_radians;
      const row_outcome o = maker.check(maker.make(decoded, m));
      REQUIRE(o.failed());
      REQUIRE(kinds(o) == std::vector<cause_kind>{cause_kind::free_angle_forced_to_zero});
      CHECK(o.causes[0].text.find("> 1 - 1e-9") != std::string::npos);
      CHECK(o.causes[0].measure == Approx(1e-3).epsilon(1e-6));
      // The regular decode of the same matrix passes: the matrix is not what is wrong.
      std::array<double, 3> regular = angles_from_matrix(fc, m);
      for (double& x : regular) x /= degrees_to_radians;
      CHECK_FALSE(maker.check(maker.make(regular, m)).failed());
      // The same, but snapped: the middle angle put exactly at the pole.
      decoded[1] = pole;
      const row_outcome snapped = maker.check(maker.make(decoded, m));
      REQUIRE(kinds(snapped) == std::vector<cause_kind>{cause_kind::pole_snapped});
    }
  }
}

TEST_CASE("precision lost next to the singularity: the middle angle off by what acos next to 1 loses") {
  for (const convention& c : all_48()) {
    const fast_convention fc = make_fast_convention(c);
    const row_maker maker(c);
    for (const auto& [pole, inward] : poles_of(c)) {
      INFO(c.full_id() << " pole " << pole);
      // Exactly at the pole (third 0, canonical), the decoded middle angle 1.2e-6 degrees off,
      // as scipy 1.10's acos of an entry one ulp below 1 gives.
      const mat3 m = matrix_from_angles(fc, to_radians({30, pole, 0}));
      const row r = maker.make({30, pole - inward * 1.2074182697257333e-06, 0}, m);
      const row_outcome o = maker.check(r);
      REQUIRE(o.failed());
      REQUIRE(kinds(o) == std::vector<cause_kind>{cause_kind::precision_lost_at_pole});
      CHECK(o.causes[0].text.find("passes with --tolerance") != std::string::npos);
      // At that tolerance it passes; at half of it, it does not.
      const std::string text = o.causes[0].text;
      const double needed = std::stod(text.substr(text.rfind(' ') + 1));
      CHECK_FALSE(maker.check(r, needed).failed());
      CHECK(maker.check(r, needed / 2).failed());
    }
  }
}

TEST_CASE("float32 and rounded output, and the tolerance at which they pass") {
  const convention& c = heading_attitude_bank();
  const fast_convention fc = make_fast_convention(c);
  const row_maker maker(c);
  const std::array<double, 3> angles{31.5, -47.25, 101.75};
  const mat3 m = matrix_from_angles(fc, to_radians(angles));
  mat3 f32 = m, decimal = m;
  for (double& x : f32) x = static_cast<double>(static_cast<float>(x));
  for (double& x : decimal) x = std::round(x * 1e6) / 1e6;
  const row_outcome o32 = maker.check(maker.make(angles, f32));
  REQUIRE(kinds(o32) == std::vector<cause_kind>{cause_kind::float32_output});
  const row_outcome od = maker.check(maker.make(angles, decimal));
  REQUIRE(kinds(od) == std::vector<cause_kind>{cause_kind::rounded_output});
  INFO(od.causes[0].text);
  CHECK(od.causes[0].text.find("rounded to 6 ") != std::string::npos);  // digits or decimal places: here both
  CHECK_FALSE(maker.check(maker.make(angles, decimal), 5e-7).failed());
  // A wrong entry among rounded ones is not rounding.
  decimal[4] += 1e-3;
  CHECK(maker.check(maker.make(angles, decimal)).causes.empty());
}

TEST_CASE("causes speak only of what the row has, and validity failures get only validity causes") {
  const convention& c = heading_attitude_bank();
  const fast_convention fc = make_fast_convention(c);
  // A matrix alone, slightly off orthogonal in one entry: no cause fits (not a scale, not a mirror).
  const std::vector<std::string> matrix_names{"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
  const schema only_m = make_schema(matrix_names, angle_naming{c.angle_names, false}, 1);
  check_options o;
  o.conv = c;
  row r;
  mat3 m = matrix_from_angles(fc, to_radians({20, 30, 40}));
  m[4] += 1e-6;
  for (std::size_t i = 0; i < 9; ++i) r.v[static_cast<std::size_t>(matrix_slot(static_cast<int>(i / 3), static_cast<int>(i % 3)))] = m[i];
  row_outcome out = row_checker(only_m, o).check(r);
  REQUIRE(out.failed());
  for (const failure& f : out.failures) CHECK((f.kind == check_kind::matrix_orthogonal || f.kind == check_kind::matrix_determinant));
  CHECK(out.causes.empty());
  // Mirrored: orthogonal with determinant -1, and nothing about quaternions or conventions.
  m = matrix_from_angles(fc, to_radians({20, 30, 40}));
  for (std::size_t i = 0; i < 3; ++i) m[3 * i + 2] = -m[3 * i + 2];
  for (std::size_t i = 0; i < 9; ++i) r.v[static_cast<std::size_t>(matrix_slot(static_cast<int>(i / 3), static_cast<int>(i % 3)))] = m[i];
  out = row_checker(only_m, o).check(r);
  REQUIRE(kinds(out) == std::vector<cause_kind>{cause_kind::reflection});
  // With angles, the mirror is named.
  const row_maker maker(c);
  out = maker.check(maker.make({20, 30, 40}, m));
  REQUIRE(kinds(out) == std::vector<cause_kind>{cause_kind::reflection});
  CHECK(out.causes[0].text.find("column z negated") != std::string::npos);
  // A quaternion alone, not normalised: that, and only that.
  const schema only_q = make_schema({"qw", "qx", "qy", "qz"}, angle_naming{c.angle_names, false}, 1);
  row q;
  q.v[slot_qw] = 0.6;
  q.v[slot_qw + 1] = 0.8 * 1.01;
  out = row_checker(only_q, o).check(q);
  REQUIRE(kinds(out) == std::vector<cause_kind>{cause_kind::quaternion_not_normalised});
}

TEST_CASE("another convention: every one that fits is named, in the conventions' order") {
  const convention& c = heading_attitude_bank();
  const row_maker maker(c);
  // The angles' matrix in intrinsic Z-Y-X: only that convention reads the row.
  const convention zyx = find_convention("ZYX");
  const mat3 m = matrix_from_angles(make_fast_convention(zyx), to_radians({30, 20, 40}));
  const row_outcome o = maker.check(maker.make({30, 20, 40}, m));
  REQUIRE(kinds(o) == std::vector<cause_kind>{cause_kind::another_convention});
  CHECK(o.causes[0].text == "another convention: the row fits intrinsic-ZYX");
  // Nothing fits a random matrix.
  const mat3 other = matrix_from_angles(make_fast_convention(zyx), to_radians({-70, 11, 123}));
  CHECK(maker.check(maker.make({30, 20, 40}, other)).causes.empty());
}

TEST_CASE("an axis-angle within T of the row's rotation passes against the matrix, the quaternion and the angles") {
  const convention& c = heading_attitude_bank();
  const auto schema_of = [&](std::vector<std::string> names) { return make_schema(names, angle_naming{c.angle_names, false}, 1); };
  check_options o;
  o.conv = c;
  o.degrees = false;
  const double t = 1e-9;
  // Identity with one entry off by T, and the axis-angle (1, 0, 0), T rad: each within T of the identity.
  row r;
  for (int i = 0; i < 3; ++i) r.v[static_cast<std::size_t>(matrix_slot(i, i))] = 1;
  r.v[matrix_slot(1, 2)] = t;
  r.v[slot_axis_x] = 1;
  r.v[slot_axis_angle] = t;
  const schema am = schema_of({"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22", "axis_x", "axis_y", "axis_z", "angle"});
  CHECK_FALSE(row_checker(am, o).check(r).failed());
  r.v[slot_axis_angle] = -20 * t;  // 21 T apart in m12: beyond (1 + 6 sqrt 2) T
  CHECK(row_checker(am, o).check(r).failed());
  const schema aq = schema_of({"qw", "qx", "qy", "qz", "axis_x", "axis_y", "axis_z", "angle"});
  row q;
  q.v[slot_qw] = 1;
  q.v[slot_qw + 1] = t;
  q.v[slot_axis_x] = 1;
  q.v[slot_axis_angle] = -t;
  CHECK_FALSE(row_checker(aq, o).check(q).failed());
}

TEST_CASE("an axis-angle of the other frame is the inverse rotation, not a quaternion the row lacks") {
  const convention& c = heading_attitude_bank();
  const schema s = make_schema({"heading", "attitude", "bank", "axis_x", "axis_y", "axis_z", "angle"},
                               angle_naming{c.angle_names, false}, 1);
  check_options o;
  o.conv = c;
  row r;
  r.v[0] = 30;  // heading 30: +30 degrees about y; the row says -30
  r.v[slot_axis_x + 1] = 1;
  r.v[slot_axis_angle] = -30;
  const row_outcome out = row_checker(s, o).check(r);
  REQUIRE(kinds(out) == std::vector<cause_kind>{cause_kind::inverse_rotation});
  CHECK(out.causes[0].text == "the inverse rotation: active and passive mixed up (the axis-angle fits intrinsic-YZX, passive)");
}

TEST_CASE("the free-angle note at every pole of every convention, in degrees and radians") {
  // At a singularity a third angle other than 0 is another choice of the free angle (a note);
  // the same row just off the pole has no such note. Both poles of each convention, since a
  // pole test that lost its absolute value would see only one of them.
  for (const convention& c : all_48()) {
    const fast_convention fc = make_fast_convention(c);
    for (bool deg : {true, false}) {
      const row_maker maker(c, deg);
      const double unit = deg ? 1.0 : degrees_to_radians;
      for (const auto& [pole, inward] : poles_of(c)) {
        INFO(c.full_id() << (deg ? " deg" : " rad") << " pole " << pole);
        for (const double offset : {0.0, 1e-3}) {
          const std::array<double, 3> a{30 * unit, (pole + inward * offset) * unit, 40 * unit};
          const row_outcome o = maker.check(maker.make(a, matrix_from_angles(fc, to_radians({30, pole + inward * offset, 40}))));
          CHECK_FALSE(o.failed());
          bool free_note = false;
          for (const std::string& n : o.notes) free_note = free_note || n.find("another choice of the free angle") != std::string::npos;
          CHECK(free_note == (offset == 0));
        }
      }
    }
  }
}

TEST_CASE("the tolerance, pinned: an entry off by half of it passes, by twice it fails") {
  const convention& c = heading_attitude_bank();
  const fast_convention fc = make_fast_convention(c);
  const row_maker maker(c);
  const std::array<double, 3> angles{12.5, -33.25, 71.125};
  for (double t : {1e-9, 1e-6, 1e-3}) {
    INFO("tolerance " << t);
    for (double factor : {0.5, 2.0}) {
      mat3 m = matrix_from_angles(fc, to_radians(angles));
      m[5] += factor * t;  // one entry: a comparison with the angles' matrix, and validity beside it
      const row_outcome o = maker.check(maker.make(angles, m), t);
      CHECK(o.failed() == (factor > 1));
      if (factor > 1) {
        bool entry = false;
        for (const failure& f : o.failures) entry = entry || (f.kind == check_kind::matrix_vs_angles && f.item == "m12");
        CHECK(entry);
      }
    }
  }
}
