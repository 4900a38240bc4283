// glm 0.9.9's rotations through the GoogleMock matchers: eulerAngle* and extractEulerAngle* for all
// twelve sequences, yawPitchRoll, the quaternion from Euler angles and back, single precision.
#include "explanation.hpp"
#include "glm_rotations.hpp"

#include <rotproof/testing/gmock.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using namespace rotproof::testing::gmock;
using rotproof::testing::conformance;
using glm_rotations::sequence;
using testing::HasSubstr;

// Fewer vectors than the default: the grid of 45 degrees and the stress rows cover every pole.
conformance glm_vectors(const std::string& name) { return conformance(name).radians().step(45).random(100); }


class GlmSequence : public testing::TestWithParam<sequence> {};

// eulerAngleSEQ(t1, t2, t3) = R_S0(t1) R_S1(t2) R_S2(t3): intrinsic-SEQ, angles in glm's order.
TEST_P(GlmSequence, EulerAngleIsTheIntrinsicMatrix) {
  const sequence s = GetParam();
  EXPECT_THAT([s](double a, double b, double c) { return s.build(a, b, c); },
              ConformsAsAnglesToMatrix(glm_vectors(glm_rotations::intrinsic(s))));
}

// extractEulerAngleSEQ decodes every test matrix, poles included (it uses atan2 throughout).
TEST_P(GlmSequence, ExtractEulerAngleDecodesTheIntrinsicSequence) {
  const sequence s = GetParam();
  EXPECT_THAT([s](const glm::dmat4& m) { return glm_rotations::extract(s.extract, m); },
              ConformsAsMatrixToAngles(glm_vectors(glm_rotations::intrinsic(s))));
}

// ... but not into rotproof's canonical ranges (the free angle at the poles, and for proper Euler
// sequences the first and third angle, are chosen otherwise): a convention, not an error.
TEST_P(GlmSequence, ExtractEulerAngleIsNotCanonical) {
  const sequence s = GetParam();
  const auto decode = [s](const glm::dmat4& m) { return glm_rotations::extract(s.extract, m); };
  EXPECT_THAT(explanation(ConformsAsMatrixToAngles(glm_vectors(glm_rotations::intrinsic(s)).canonical().random(0)), decode),
              HasSubstr("FAIL free-angle"));
}

INSTANTIATE_TEST_SUITE_P(AllTwelve, GlmSequence, testing::ValuesIn(glm_rotations::sequences()),
                         [](const testing::TestParamInfo<sequence>& p) { return std::string(p.param.name); });

TEST(Glm, YawPitchRollIsIntrinsicYXZ) {
  EXPECT_THAT([](double y, double p, double r) { return glm::yawPitchRoll(y, p, r); },
              ConformsAsAnglesToMatrix(glm_vectors("intrinsic-YXZ")));
}

// dquat(dvec3(x, y, z)) rotates about x, then the fixed y, then the fixed z: extrinsic X-Y-Z.
TEST(Glm, QuaternionFromEulerAnglesIsExtrinsicXYZ) {
  EXPECT_THAT([](double x, double y, double z) { return glm::dquat(glm::dvec3(x, y, z)); },
              ConformsAsAnglesToQuaternion(glm_vectors("extrinsic-XYZ")));
}

// eulerAngles(q), meant as the inverse of dquat(dvec3), is right away from the gimbal lock ...
TEST(Glm, EulerAnglesOfQuaternionDecodeAwayFromThePoles) {
  EXPECT_THAT([](const glm::dmat3& m) { return glm::eulerAngles(glm::quat_cast(m)); },
              ConformsAsMatrixToAngles(conformance("extrinsic-XYZ").radians().step(360).random(1000).stress(false)));
}

// ... and wrong at it (y = +-90 degrees): a finding about glm 0.9.9.8, not a rotproof artefact.
// There pitch becomes 2 atan2(x, w) while roll keeps its own formula, and the two no longer
// rebuild the matrix (errors up to 1.8); next to the pole asin loses the middle angle's digits.
TEST(Glm, EulerAnglesOfQuaternionFailAtTheGimbalLock) {
  const auto decode = [](const glm::dmat3& m) { return glm::eulerAngles(glm::quat_cast(m)); };
  const std::string why = explanation(ConformsAsMatrixToAngles(conformance("extrinsic-XYZ").radians().step(30).random(0)), decode);
  EXPECT_THAT(why, HasSubstr("FAIL matrix-vs-angles"));
  EXPECT_THAT(why, HasSubstr("pole 8 of 8"));          // every row exactly at a pole fails
  EXPECT_THAT(why, HasSubstr("near-pole-1e-9 6 of 6"));
}

// Single precision: glm's float mat4 is float32 output, within 1e-6 of the truth but not 1e-9.
TEST(Glm, FloatMatricesAreFloat32Output) {
  const auto build = [](double a, double b, double c) {
    return glm::eulerAngleYZX(static_cast<float>(a), static_cast<float>(b), static_cast<float>(c));
  };
  EXPECT_THAT(build, ConformsAsAnglesToMatrix(glm_vectors("intrinsic-YZX").tolerance(1e-6)));
  EXPECT_THAT(explanation(ConformsAsAnglesToMatrix(glm_vectors("intrinsic-YZX").random(20)), build), HasSubstr("float32"));
}

}  // namespace
