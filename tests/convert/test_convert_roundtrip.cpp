/// @file
/// Round trips of rotproof convert on the lattice: Euler angles of every convention, active and
/// passive, to every representation and back give the canonical angles, string-equal.
#include "rotproof/euler.hpp"
#include "rotproof/exact_parser.hpp"
#include "validate/convert.hpp"
#include "validate/convert_source.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rotproof;
using namespace rotproof::validate;

namespace {

// Every convention active, then passive: the order convert_rotation lists them in.
std::vector<convention> both_frames() {
  std::vector<convention> out;
  for (const convention& c : all_conventions())
    for (const bool passive : {false, true}) {
      convention copy = c;
      copy.passive = passive;
      out.push_back(copy);
    }
  return out;
}

std::string triple_text(const std::array<int, 3>& t) {
  return std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]);
}

// The canonical angles of every grid rotation, found without the decoder: the one triple of
// the grid inside the canonical ranges (in_canonical_ranges) that builds the same matrix.
std::map<std::string, std::array<int, 3>> canonical_by_matrix(const convention& c, int step) {
  std::map<std::string, std::array<int, 3>> out;
  for (int a = -180 + step; a <= 180; a += step)
    for (int b = -180 + step; b <= 180; b += step)
      for (int g = -180 + step; g <= 180; g += step) {
        const std::array<int, 3> t{a, b, g};
        if (!in_canonical_ranges(c, t)) continue;
        const bool fresh = out.emplace(to_string(lattice_matrix(c, t)), t).second;
        REQUIRE(fresh);  // canonical angles are unique
      }
  return out;
}

std::vector<parsed_number> parse_all(const std::vector<std::string>& texts, bool allow_pi) {
  std::vector<parsed_number> out;
  for (const std::string& t : texts) out.push_back(parse_exact_number(t, allow_pi));
  return out;
}

conversion convert_exact(convert_from from, std::vector<parsed_number> values, const convention& conv = heading_attitude_bank(),
                         bool radians = false, std::optional<std::vector<convention>> only = std::nullopt) {
  convert_request r;
  r.from = from;
  r.values = std::move(values);
  r.conv = conv;
  r.radians = radians;
  r.decimals = false;
  r.only_conventions = std::move(only);
  return convert_rotation(r);
}

std::vector<std::string> angle_strings(const conversion& c) {
  std::vector<std::string> out;
  for (const converted_euler& e : c.conventions)
    for (const converted_value& v : e.angles) out.push_back(v.exact);
  return out;
}

// Axis-angle and rotation vector have exact parseable values when the angle is on the lattice.
// (Off it the angle is acos of its cosine, or the axis needs a root outside the field.)
bool has_exact_axis_angle(const conversion& c) {
  bool exact_pair = c.angle.exact.find("acos") == std::string::npos;
  for (std::size_t i = 0; i < 3; ++i)
    exact_pair = exact_pair && c.axis[i].exact.find(")*sqrt(") == std::string::npos && !c.rotvec[i].exact.empty();
  return exact_pair;
}

// From each representation of c back to angles: every convention's exact angles as c's.
void check_back_conversions(const conversion& c, long& axis_angle_skipped) {
  const std::vector<std::string> expected = angle_strings(c);
  std::vector<std::string> m, q;
  for (const converted_value& v : c.matrix) m.push_back(v.exact);
  for (const converted_value& v : c.quaternion) q.push_back(v.exact);
  REQUIRE(angle_strings(convert_exact(convert_from::matrix, parse_all(m, false))) == expected);
  REQUIRE(angle_strings(convert_exact(convert_from::quaternion, parse_all(q, false))) == expected);
  if (!has_exact_axis_angle(c)) {
    ++axis_angle_skipped;
    return;
  }
  std::vector<std::string> aa{c.axis[0].exact, c.axis[1].exact, c.axis[2].exact, c.angle.exact};
  REQUIRE(angle_strings(convert_exact(convert_from::axis_angle, parse_all(aa, false))) == expected);
  std::vector<std::string> rv{c.rotvec[0].exact, c.rotvec[1].exact, c.rotvec[2].exact};
  REQUIRE(angle_strings(convert_exact(convert_from::rotvec, parse_all(rv, false))) == expected);
}

void round_trip_grid(int step, const std::string& only_id = "") {
  long checked = 0, skipped = 0;
  std::map<std::string, bool> rotations_done;
  const std::vector<convention> list = both_frames();
  for (std::size_t n = 0; n < list.size(); ++n) {
    const convention& c = list[n];
    if (!only_id.empty() && c.id != only_id) continue;
    const std::map<std::string, std::array<int, 3>> canonical = canonical_by_matrix(c, step);
    for (int a = 0; a < 360; a += step)
      for (int b = 0; b < 360; b += step)
        for (int g = 0; g < 360; g += step) {
          const std::array<int, 3> t{a, b, g};
          INFO(c.full_id() << " angles " << triple_text(t));
          const conversion x = convert_exact(convert_from::euler, parse_all({std::to_string(a), std::to_string(b), std::to_string(g)}, false), c);
          const std::array<int, 3>& want = canonical.at(to_string(lattice_matrix(c, t)));
          const converted_euler& mine = x.conventions[n];
          REQUIRE(mine.conv->id == c.id);
          REQUIRE(mine.passive == c.passive);
          CHECK(mine.angles[0].exact + "," + mine.angles[1].exact + "," + mine.angles[2].exact == triple_text(want));
          REQUIRE(x.input_singular.has_value());
          CHECK(*x.input_singular == mine.singular);
          const bool singular = c.is_proper_euler() ? (want[1] == 0 || want[1] == 180) : (want[1] == 90 || want[1] == -90);
          CHECK(mine.singular == singular);
          // The same rotation reached again (another convention, another triple) is checked once.
          std::string key;
          for (const converted_value& v : x.matrix) key += v.exact + ";";
          if (rotations_done.emplace(key, true).second) check_back_conversions(x, skipped);
          ++checked;
        }
  }
  WARN("step " << step << (only_id.empty() ? "" : " " + only_id) << ": " << checked << " conversions from Euler angles, " << rotations_done.size()
               << " distinct rotations converted back from each representation (" << skipped
               << " without an exact axis-angle, back from matrix and quaternion only)");
}

// The round trip of one convention on its own: every grid point from Euler angles to the
// matrix, quaternion, axis-angle and rotation vector, and from each of them back, computing that
// convention's angles alone (only_conventions): the canonical angles, string-equal, every time.
void round_trip_own(int step, const convention& c) {
  const std::map<std::string, std::array<int, 3>> canonical = canonical_by_matrix(c, step);
  const std::vector<convention> only{c};
  std::map<std::string, bool> rotations_done;
  long skipped = 0;
  const auto own_angles = [&](const conversion& x) {
    REQUIRE(x.conventions.size() == 1);
    REQUIRE(x.conventions[0].conv->id == c.id);
    REQUIRE(x.conventions[0].passive == c.passive);
    const converted_euler& e = x.conventions[0];
    return e.angles[0].exact + "," + e.angles[1].exact + "," + e.angles[2].exact;
  };
  for (int a = 0; a < 360; a += step)
    for (int b = 0; b < 360; b += step)
      for (int g = 0; g < 360; g += step) {
        const std::array<int, 3> t{a, b, g};
        INFO(c.full_id() << " angles " << triple_text(t));
        const conversion x = convert_exact(convert_from::euler, parse_all({std::to_string(a), std::to_string(b), std::to_string(g)}, false), c,
                                           false, only);
        const std::string want = triple_text(canonical.at(to_string(lattice_matrix(c, t))));
        CHECK(own_angles(x) == want);
        std::string key;
        for (const converted_value& v : x.matrix) key += v.exact + ";";
        if (!rotations_done.emplace(key, true).second) continue;
        std::vector<std::string> m, q;
        for (const converted_value& v : x.matrix) m.push_back(v.exact);
        for (const converted_value& v : x.quaternion) q.push_back(v.exact);
        CHECK(own_angles(convert_exact(convert_from::matrix, parse_all(m, false), c, false, only)) == want);
        CHECK(own_angles(convert_exact(convert_from::quaternion, parse_all(q, false), c, false, only)) == want);
        if (!has_exact_axis_angle(x)) {
          ++skipped;
          continue;
        }
        CHECK(own_angles(convert_exact(convert_from::axis_angle,
                                       parse_all({x.axis[0].exact, x.axis[1].exact, x.axis[2].exact, x.angle.exact}, false), c,
                                       false, only)) == want);
        CHECK(own_angles(convert_exact(convert_from::rotvec, parse_all({x.rotvec[0].exact, x.rotvec[1].exact, x.rotvec[2].exact}, false),
                                       c, false, only)) == want);
      }
  REQUIRE(rotations_done.size() == canonical.size());  // every canonical triple was reached
  WARN("step " << step << " " << c.full_id() << ": " << rotations_done.size() << " rotations there and back ("
               << skipped << " without an exact axis-angle)");
}

}  // namespace

TEST_CASE("round trip: every convention, active and passive, step 90", "[convert][roundtrip]") { round_trip_grid(90); }

TEST_CASE("round trip: every convention, active and passive, step 45", "[convert][roundtrip][exhaustive]") { round_trip_grid(45); }

long entry_exact_count(const conversion& c) {
  long n = 0;
  for (const converted_euler& e : c.conventions) n += e.angles[0].exact.empty() ? 0 : 1;
  return n;
}

// Step 15 with every convention's angles from every conversion (all 48 checked against each
// other) for Baker's convention; every convention on its own below.
TEST_CASE("round trip: heading-attitude-bank, active and passive, step 15", "[convert][roundtrip][exhaustive]") {
  round_trip_grid(15, "intrinsic-YZX");
}

TEST_CASE("round trip: radians read as multiples of pi give the same angles", "[convert][roundtrip]") {
  const convention zyx = find_convention("ZYX");
  const conversion deg = convert_exact(convert_from::euler, parse_all({"30", "-45", "150"}, false), zyx);
  const conversion rad = convert_exact(convert_from::euler, parse_all({"pi/6", "-pi/4", "5*pi/6"}, true), zyx, true);
  for (std::size_t n = 0; n < deg.conventions.size(); ++n)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string& d = deg.conventions[n].angles[i].exact;
      const std::string& r = rad.conventions[n].angles[i].exact;
      // Off the lattice in another convention: the same closed form, in radians and in degrees.
      const bool lattice = !d.empty() && d.find_first_not_of("-0123456789") == std::string::npos;
      CHECK(r == (lattice ? exact_angle_text(std::stol(d), true) : r));
      if (!lattice) CHECK(d == "180*" + r + "/pi");
    }
  CHECK(entry_exact_count(deg) > 0);
  CHECK(exact_angle_text(-90, true) == "-pi/2");
  CHECK(exact_angle_text(150, true) == "5*pi/6");
  CHECK(exact_angle_text(180, true) == "pi");
  CHECK(exact_angle_text(0, true) == "0");
}

const converted_euler& entry(const conversion& c, const std::string& id, bool passive = false) {
  for (const converted_euler& e : c.conventions)
    if (e.conv->id == id && e.passive == passive) return e;
  throw std::logic_error("no entry " + id);
}

TEST_CASE("singular family: the free angle's relation", "[convert][singular]") {
  // Baker's heading-attitude-bank at attitude 90: heading + bank is what counts.
  const conversion y = convert_exact(convert_from::euler, parse_all({"30", "90", "0"}, false));
  const converted_euler& baker = entry(y, "intrinsic-YZX");
  CHECK(baker.singular);
  CHECK(baker.family == "any (heading, 90, bank) with heading + bank = 30");
  // 10.5 and 19.5 are off the lattice (decimals: no exact matrix), but their sum is 30:
  // R(10.5, 90, 19.5) = R(30, 90, 0), singular to all digits, with the same family.
  const conversion x = convert_exact(convert_from::euler, parse_all({"10.5", "90", "19.5"}, false));
  CHECK(entry(x, "intrinsic-YZX").singular);
  CHECK(entry(x, "intrinsic-YZX").family == "any (heading, 90, bank) with heading + bank = 30");
  CHECK(entry(x, "intrinsic-YZX").angles[0].decimal == "30");
  // At attitude -90 the difference counts (scipy agrees: R(10, -90, 20) = R(-10, -90, 0)).
  const conversion z = convert_exact(convert_from::euler, parse_all({"30", "-90", "0"}, false));
  CHECK(entry(z, "intrinsic-YZX").family == "any (heading, -90, bank) with heading - bank = 30");
  // Not singular: no family.
  CHECK_FALSE(entry(z, "intrinsic-XYZ").singular);
  CHECK(entry(z, "intrinsic-XYZ").family.empty());
}

// Step 15, every convention active and passive, each computing its own angles alone: 6,384
// rotations each, there and back. Four groups, so that ctest spreads them over the cores.
void round_trip_own_group(bool proper, frame kind) {
  long done = 0;
  for (const convention& c : both_frames())
    if (c.is_proper_euler() == proper && c.kind == kind) {
      round_trip_own(15, c);
      ++done;
    }
  CHECK(done == 12);  // six sequences, active and passive
}

TEST_CASE("round trip: step 15, every intrinsic Tait-Bryan convention, active and passive", "[convert][roundtrip][exhaustive]") {
  round_trip_own_group(false, frame::intrinsic);
}

TEST_CASE("round trip: step 15, every extrinsic Tait-Bryan convention, active and passive", "[convert][roundtrip][exhaustive]") {
  round_trip_own_group(false, frame::extrinsic);
}

TEST_CASE("round trip: step 15, every intrinsic proper Euler convention, active and passive", "[convert][roundtrip][exhaustive]") {
  round_trip_own_group(true, frame::intrinsic);
}

TEST_CASE("round trip: step 15, every extrinsic proper Euler convention, active and passive", "[convert][roundtrip][exhaustive]") {
  round_trip_own_group(true, frame::extrinsic);
}
