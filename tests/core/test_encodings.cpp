// Tests of exact quaternions and axis-angle pairs.
#include <catch2/catch.hpp>

#include "rotproof/encodings.hpp"
#include "rotproof/grid.hpp"
#include "rotproof/symbolic.hpp"
#include "rotproof/table_builder.hpp"

#include <cstdlib>
#include <map>
#include <string>

using namespace rotproof;

TEST_CASE("encodings: canonical quaternion sign", "[encodings]") {
  const quaternion q{0, -1, 0, 0};
  CHECK(canonical_sign(q) == quaternion{0, 1, 0, 0});
  const quaternion p{rational(1, 2), -1, 0, 0};
  CHECK(canonical_sign(p) == p);
}

TEST_CASE("encodings: half-angle quaternion matches Baker's expansion on the grid", "[encodings]") {
  // w = c1c2c3 - s1s2s3, x = s1s2c3 + c1c2s3, y = s1c2c3 + c1s2s3, z = c1s2c3 - s1c2s3
  for (const auto& t : grid_triples(90)) {
    const exact c1 = cos_degrees(t[0] / 2), s1 = sin_degrees(t[0] / 2);
    const exact c2 = cos_degrees(t[1] / 2), s2 = sin_degrees(t[1] / 2);
    const exact c3 = cos_degrees(t[2] / 2), s3 = sin_degrees(t[2] / 2);
    const quaternion baker{c1 * c2 * c3 - s1 * s2 * s3, s1 * s2 * c3 + c1 * c2 * s3, s1 * c2 * c3 + c1 * s2 * s3,
                           c1 * s2 * c3 - s1 * c2 * s3};
    INFO(t[0] << " " << t[1] << " " << t[2]);
    CHECK(from_euler(heading_attitude_bank(), t) == baker);
  }
}

TEST_CASE("encodings: quaternion, axis-angle and matrix agree on every grid point", "[encodings]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  for (const grid_point& p : evaluate_grid(rotation_matrix(conv, sym), sym, 90)) {
    INFO(to_string(p.matrix));
    CHECK(to_matrix(from_euler(conv, p.degrees)) == p.matrix);
    const axis_angle aa = to_axis_angle(p.matrix);
    CHECK(to_matrix(aa) == p.matrix);
    CHECK(aa.angle_degrees >= 0);
    CHECK(aa.angle_degrees <= 180);
  }
}

TEST_CASE("encodings: from_euler_each rebuilds every step-45 grid matrix, all 48 conventions", "[encodings]") {
  // Triples in grid order share their first-composed pairs in runs; reversed and with repeats,
  // the sharing must still give each triple its own quaternion.
  for (const convention& base : all_conventions()) {
    for (const bool passive : {false, true}) {
      const convention conv = find_convention(base.id, passive);
      const angle_symbols sym = make_angle_symbols(conv);
      const std::vector<grid_point> grid = evaluate_grid(rotation_matrix(conv, sym), sym, 45);
      std::vector<std::array<int, 3>> triples;
      for (auto p = grid.rbegin(); p != grid.rend(); ++p) triples.push_back(p->degrees);
      triples.push_back(grid.front().degrees);
      std::vector<quaternion> each(triples.size());
      from_euler_each(conv, triples, [&each](std::size_t i) -> quaternion& { return each[i]; });
      for (std::size_t i = 0; i < grid.size(); ++i) {
        const grid_point& p = grid[grid.size() - 1 - i];
        if (to_matrix(each[i]) != p.matrix || !(each[i] == from_euler(conv, p.degrees)))
          FAIL(conv.full_id() << " at " << p.degrees[0] << " " << p.degrees[1] << " " << p.degrees[2]);
      }
      CHECK(to_matrix(each.back()) == grid.front().matrix);
    }
  }
}

TEST_CASE("encodings: axis-angle special cases", "[encodings]") {
  const axis_angle identity = to_axis_angle(identity_matrix());
  CHECK(identity.angle_degrees == 0);
  CHECK(to_string(identity.axis) == "(1, 0, 0)");
  // Half turn about (1, -1, 0)/sqrt(2): the first non-zero axis component is positive.
  const exact_matrix half{{{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}}};
  const axis_angle aa = to_axis_angle(half);
  CHECK(aa.angle_degrees == 180);
  CHECK(to_string(aa.axis) == "(sqrt(2)/2, -sqrt(2)/2, 0)");
  // Third turn about (1, 1, 1)/sqrt(3): x -> y -> z.
  const exact_matrix third{{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
  CHECK(to_axis_angle(third).angle_degrees == 120);
  CHECK(to_string(to_axis_angle(third).axis) == "(sqrt(3)/3, sqrt(3)/3, sqrt(3)/3)");
  const exact_matrix skew{{{1, 0, 0}, {0, rational(3, 5), rational(-4, 5)}, {0, rational(4, 5), rational(3, 5)}}};
  // 53.13 degrees: off the 15-degree lattice, known by its exact cosine; sin = 4/5 is rational
  // so the axis stays exact.
  const axis_angle off = to_axis_angle(skew);
  CHECK_FALSE(off.angle_known);
  CHECK(off.cos_angle == rational(3, 5));
  CHECK(to_string(off.axis) == "(1, 0, 0)");
  CHECK(off.root == exact(1));
  CHECK(to_matrix(off) == skew);
}

TEST_CASE("encodings: off the lattice the axis may need one more square root", "[encodings]") {
  // Rx(30) Ry(30): angle with cos = (sqrt(3) + ... )/..., sin^2 irrational.
  const exact c = cos_degrees(30), s = sin_degrees(30);
  const exact_matrix rx{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  const exact_matrix ry{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  const exact_matrix m = rx * ry;
  const axis_angle aa = to_axis_angle(m);
  CHECK_FALSE(aa.angle_known);
  CHECK_FALSE(aa.root.is_rational());
  CHECK(aa.root * (aa.axis[0] * aa.axis[0] + aa.axis[1] * aa.axis[1] + aa.axis[2] * aa.axis[2]) == exact(1));
  CHECK(to_matrix(aa) == m);
  CHECK(axis_component(aa, 0).find(")*sqrt(") != std::string::npos);
  // A half turn about an axis whose components are not in the field as they stand.
  const axis_angle half = to_axis_angle(rx * rx * rx * rx * rx * rx * ry * ry * ry * ry * ry * ry);  // Rx(180) Ry(180)
  CHECK(half.angle_degrees == 180);
  CHECK(to_matrix(half) == rx * rx * rx * rx * rx * rx * ry * ry * ry * ry * ry * ry);
}

TEST_CASE("encodings: on the lattice the unit axis is exact even where sin^2 is irrational", "[encodings]") {
  // sin^2(15k degrees) is irrational for k = 1, 5, 7, 11, yet sin itself is in the field: the
  // axis of a turn about y by such an angle is (0, 1, 0), printed so, with nothing left under
  // a root.
  for (const int degrees : {15, 75, 105, 165, -15, -75}) {
    const exact c = cos_degrees(degrees), s = sin_degrees(degrees);
    const exact_matrix ry{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    const axis_angle aa = to_axis_angle(ry);
    INFO(degrees << " degrees");
    CHECK(aa.angle_known);
    CHECK(aa.angle_degrees == std::abs(degrees));
    CHECK(aa.root == exact(1));
    CHECK(to_string(aa.axis) == (degrees > 0 ? "(0, 1, 0)" : "(0, -1, 0)"));
    CHECK(axis_component(aa, 1) == (degrees > 0 ? "1" : "-1"));
    CHECK(to_matrix(aa) == ry);
    // A wrong axis is refuted by the matrix it rebuilds.
    axis_angle wrong = aa;
    wrong.axis = {0, 0, 1};
    CHECK_FALSE(to_matrix(wrong) == ry);
  }
}

TEST_CASE("encodings: the quaternion check on machine words agrees with exact arithmetic", "[encodings]") {
  // Every orientation of a 45-degree table, and wrong quaternions made from each: a sign
  // flipped, the components swapped, a quaternion not of unit length.
  const orientation_table table = build_orientation_table(find_convention("extrinsic-ZXZ", true), 45);
  auto exact_verdict = [](const quaternion& q, const exact_matrix& m) {
    return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z == exact(1) && to_matrix(q) == m;
  };
  std::size_t wrong_refuted = 0;
  for (const orientation& o : table.orientations) {
    INFO("orientation " << o.index);
    REQUIRE(unit_and_rebuilds_on_words(o.q, o.matrix).has_value());
    CHECK(*unit_and_rebuilds_on_words(o.q, o.matrix));
    const quaternion flipped{o.q.w, -o.q.x, o.q.y, o.q.z};
    const quaternion swapped{o.q.x, o.q.w, o.q.z, o.q.y};
    const quaternion longer{o.q.w * exact(2), o.q.x * exact(2), o.q.y * exact(2), o.q.z * exact(2)};
    for (const quaternion* wrong : {&flipped, &swapped, &longer}) {
      const std::optional<bool> on_words = unit_and_rebuilds_on_words(*wrong, o.matrix);
      REQUIRE(on_words.has_value());
      CHECK(*on_words == exact_verdict(*wrong, o.matrix));
      if (!*on_words) ++wrong_refuted;
    }
  }
  CHECK(wrong_refuted >= 2 * table.orientations.size());  // the longer one always, most others too
  // On the 15-degree lattice too (half angles of 7.5 degrees: the t part), every one on words.
  const orientation_table fine = build_orientation_table(find_convention("intrinsic-YZX"), 15);
  for (std::size_t n = 0; n < fine.orientations.size(); n += 7) {
    const orientation& o = fine.orientations[n];
    INFO("step 15, orientation " << o.index);
    CHECK(unit_and_rebuilds_on_words(o.q, o.matrix) == true);
  }
  // Any fast form is on words, a component of 1/3 too (and that is no unit quaternion).
  const quaternion third{rational(1, 3), 0, 0, 0};
  CHECK(unit_and_rebuilds_on_words(third, identity_matrix()) == false);
  // Off the fast form (sqrt 5): left to exact arithmetic.
  const quaternion root5{exact::sqrt_of(5) * rational(1, 5), exact::sqrt_of(5) * rational(2, 5), 0, 0};
  CHECK_FALSE(unit_and_rebuilds_on_words(root5, identity_matrix()).has_value());
}

TEST_CASE("encodings: the axis-angle check on machine words agrees with Rodrigues in exact arithmetic", "[encodings]") {
  // Step 15 has every kind of pair: on the lattice, half turns (some with a root), off the
  // lattice with a root, and off it with the root folded into an axis beyond the fast form
  // (sqrt(21)/7). Every fifth orientation of the table, and wrong pairs made from each (an axis
  // component negated, another root, another cosine, a longer axis), judged alike on words and
  // by the exact length and to_matrix.
  const orientation_table table = build_orientation_table(find_convention("YXY"), 15);
  std::size_t on_words = 0;
  std::size_t wrong_refuted = 0;
  std::map<std::string, std::size_t> kinds;
  for (std::size_t n = 0; n < table.orientations.size(); n += 5) {
    const orientation& o = table.orientations[n];
    const std::optional<bool> verdict = unit_and_rebuilds_on_words(o.rotation, o.matrix);
    if (!verdict) continue;
    INFO("orientation " << o.index);
    ++on_words;
    CHECK(*verdict);
    const axis_angle& aa = o.rotation;
    ++kinds[aa.cos_angle == exact(-1) ? "half turn" : aa.angle_known ? "lattice" : aa.root == exact(1) ? "folded" : "rooted"];
    axis_angle flipped = o.rotation;
    flipped.axis[1] = -flipped.axis[1];
    axis_angle other_root = o.rotation;
    other_root.root = other_root.root * rational(4, 3);
    axis_angle other_cos = o.rotation;
    other_cos.cos_angle = other_cos.cos_angle * rational(1, 2);
    axis_angle longer = o.rotation;
    for (exact& a : longer.axis) a = a * rational(3, 2);
    // The matrix a longer axis rebuilds passes Rodrigues with it: only the length refutes.
    const std::optional<bool> long_pair = unit_and_rebuilds_on_words(longer, to_matrix(longer));
    if (long_pair) CHECK_FALSE(*long_pair);
    for (const axis_angle* wrong : {&flipped, &other_root, &other_cos, &longer}) {
      const std::optional<bool> wrong_verdict = unit_and_rebuilds_on_words(*wrong, o.matrix);
      if (!wrong_verdict) continue;
      const exact length = wrong->root * (wrong->axis[0] * wrong->axis[0] + wrong->axis[1] * wrong->axis[1] +
                                          wrong->axis[2] * wrong->axis[2]);
      CHECK(*wrong_verdict == (length == exact(1) && to_matrix(*wrong) == o.matrix));
      if (!*wrong_verdict) ++wrong_refuted;
    }
  }
  CHECK(on_words == (table.orientations.size() + 4) / 5);  // every one of them
  CHECK(wrong_refuted > 2 * on_words);
  for (const char* kind : {"half turn", "lattice", "folded", "rooted"}) {
    INFO(kind);
    CHECK(kinds[kind] > 5);
  }
  CHECK(unit_and_rebuilds_on_words(to_axis_angle(identity_matrix()), identity_matrix()) == true);
  // Off the form (an axis component of 1/3 with root 1 and an irrational sine): left to exact arithmetic.
  axis_angle odd;
  odd.axis = {rational(1, 3), 0, 0};
  odd.cos_angle = exact::sqrt_of(2) * rational(1, 3);
  odd.angle_known = false;
  CHECK_FALSE(unit_and_rebuilds_on_words(odd, identity_matrix()).has_value());
  // A "known" angle off the lattice is left to exact arithmetic too (which reports it).
  axis_angle off = to_axis_angle(identity_matrix());
  off.angle_degrees = 10;
  CHECK_FALSE(unit_and_rebuilds_on_words(off, identity_matrix()).has_value());
}
