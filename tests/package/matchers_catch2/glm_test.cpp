// glm 0.9.9's rotations through the Catch2 matchers: eulerAngle* and extractEulerAngle* for all
// twelve sequences, the quaternion from Euler angles and back (wrong at the gimbal lock).
#include "explanation.hpp"
#include "glm_rotations.hpp"

#include <rotproof/testing/catch2.hpp>

#include <catch2/catch.hpp>

namespace {

using namespace rotproof::testing::catch2;
using rotproof::testing::conformance;

// Fewer vectors than the default: the grid of 45 degrees and the stress rows cover every pole.
conformance glm_vectors(const std::string& name) { return conformance(name).radians().step(45).random(100); }

TEST_CASE("glm: eulerAngle and extractEulerAngle are intrinsic, angles in glm's order") {
  for (const glm_rotations::sequence& s : glm_rotations::sequences()) {
    INFO("glm sequence " << s.name);
    CHECK_THAT([&s](double a, double b, double c) { return s.build(a, b, c); },
               ConformsAsAnglesToMatrix(glm_vectors(glm_rotations::intrinsic(s))));
    CHECK_THAT([&s](const glm::dmat4& m) { return glm_rotations::extract(s.extract, m); },
               ConformsAsMatrixToAngles(glm_vectors(glm_rotations::intrinsic(s))));
  }
}

TEST_CASE("glm: dquat(dvec3) is extrinsic XYZ; eulerAngles(q) fails at the gimbal lock") {
  CHECK_THAT([](double x, double y, double z) { return glm::dquat(glm::dvec3(x, y, z)); },
             ConformsAsAnglesToQuaternion(glm_vectors("extrinsic-XYZ")));
  const auto decode = [](const glm::dmat3& m) { return glm::eulerAngles(glm::quat_cast(m)); };
  CHECK_THAT(decode, ConformsAsMatrixToAngles(conformance("extrinsic-XYZ").radians().step(360).random(1000).stress(false)));
  const std::string why = explanation(ConformsAsMatrixToAngles(glm_vectors("extrinsic-XYZ").random(0)), decode);
  CHECK_THAT(why, Catch::Contains("FAIL matrix-vs-angles") && Catch::Contains("pole 8 of 8"));
}

}  // namespace
