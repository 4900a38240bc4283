// Tests of the convention registry and the spellings it accepts.
#include <catch2/catch.hpp>

#include "rotproof/convention.hpp"

#include <set>

using namespace rotproof;

TEST_CASE("conventions: 24 distinct ones, heading-attitude-bank among them", "[convention]") {
  const auto& all = all_conventions();
  REQUIRE(all.size() == 24);
  std::set<std::string> ids;
  for (const convention& c : all) ids.insert(c.id);
  CHECK(ids.size() == 24);
  CHECK(heading_attitude_bank().id == "intrinsic-YZX");
  CHECK(heading_attitude_bank().name == "heading-attitude-bank");
  CHECK(heading_attitude_bank().angle_names[1] == "attitude");
}

TEST_CASE("conventions: spellings people bring", "[convention]") {
  CHECK(find_convention("baker").id == "intrinsic-YZX");
  CHECK(find_convention("heading-attitude-bank").id == "intrinsic-YZX");
  CHECK(find_convention("intrinsic-yzx").id == "intrinsic-YZX");
  CHECK(find_convention("YZX").id == "intrinsic-YZX");     // scipy uppercase: intrinsic
  CHECK(find_convention("yzx").id == "extrinsic-YZX");     // scipy lowercase: extrinsic
  CHECK(find_convention("ryzx").id == "intrinsic-YZX");    // transforms3d rotating
  CHECK(find_convention("sxyz").id == "extrinsic-XYZ");    // transforms3d static
  CHECK(find_convention("extrinsic-xyz").id == "extrinsic-XYZ");
  CHECK(find_convention("yaw-pitch-roll").id == "intrinsic-ZYX");
  CHECK(find_convention("3-2-1").id == "intrinsic-ZYX");
  CHECK(find_convention("3-1-3").id == "intrinsic-ZXZ");
  CHECK(find_convention("roll-pitch-yaw").id == "extrinsic-XYZ");
  CHECK(find_convention("ZXZ", true).passive);
  CHECK(find_convention("ZXZ", true).full_id() == "intrinsic-ZXZ, passive");
}

TEST_CASE("conventions: unknown and ambiguous spellings are refused with a reason", "[convention]") {
  CHECK_THROWS_WITH(find_convention("Yzx"), Catch::Contains("all uppercase (intrinsic) or all lowercase"));
  CHECK_THROWS_WITH(find_convention("XXY"), Catch::Contains("unknown convention 'XXY'"));
  CHECK_THROWS_WITH(find_convention(""), Catch::Contains("unknown convention"));
  CHECK_THROWS_AS(find_convention("4-2-1"), std::invalid_argument);
}

TEST_CASE("conventions: product strings follow the frame", "[convention]") {
  CHECK(find_convention("YZX").product_string() == "Ry(heading) Rz(attitude) Rx(bank)");
  CHECK(find_convention("xyz").product_string() == "Rz(yaw) Ry(pitch) Rx(roll)");
  CHECK(find_convention("ZXZ", true).product_string() == "(Rz(alpha) Rx(beta) Rz(gamma))^T");
}

TEST_CASE("conventions: other libraries' names for the intrinsic sequences", "[convention]") {
  using labels = std::vector<std::string>;
  // Eigen's eulerAngles(1, 2, 0) and glm's eulerAngleYZX build Ry Rz Rx (tests/package checks the
  // libraries themselves); three.js has the six Tait-Bryan orders only.
  CHECK(find_convention("YZX").library_labels ==
        labels{"three.js Euler order 'YZX'", "Eigen eulerAngles(1, 2, 0)", "glm eulerAngleYZX"});
  CHECK(find_convention("ZXZ").library_labels == labels{"Eigen eulerAngles(2, 0, 2)", "glm eulerAngleZXZ"});
  // Extrinsic sequences are none of these libraries' (a label there would be a wrong claim).
  for (const convention& c : all_conventions())
    CHECK(c.library_labels.empty() == (c.kind == frame::extrinsic));
}
