// Adapters with a deliberate mistake must fail, and the failure must name the mistake with
// validate's words: a transposed matrix (active and passive mixed up) and a reversed axis order
// (intrinsic read as extrinsic).
#include "eigen_rotations.hpp"
#include "explanation.hpp"
#include "glm_rotations.hpp"

#include <rotproof/testing/gmock.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>

#include <cmath>
#include <string>

namespace {

using namespace rotproof::testing::gmock;
using rotproof::testing::conformance;
using testing::HasSubstr;

// Every row fails and is diagnosed: a small set of vectors keeps that quick.
conformance few(const char* name) { return conformance(name).radians().step(90).random(20).stress(false); }

// Eigen's matrix transposed: the frame rotation, where the active one is claimed.
TEST(WrongAdapters, TransposedEigenMatrixFailsAsTransposed) {
  const auto transposed = [](double a, double b, double c) {
    return eigen_rotations::intrinsic_matrix(2, 1, 0, a, b, c).transpose().eval();
  };
  const std::string why = explanation(ConformsAsAnglesToMatrix(few("intrinsic-ZYX")), transposed);
  EXPECT_THAT(why, HasSubstr("the transposed matrix: active and passive mixed up"));
  EXPECT_THAT(why, HasSubstr("FAIL matrix-vs-angles"));
  // The same function is right for the passive convention.
  EXPECT_THAT(transposed, ConformsAsAnglesToMatrix(few("intrinsic-ZYX").passive()));
}

// A function of radians checked as if it took degrees: the cause names the setting to change.
TEST(WrongAdapters, RadiansFunctionClaimedDegreesNamesTheSetting) {
  const auto zyx = [](double a, double b, double c) { return eigen_rotations::intrinsic_matrix(2, 1, 0, a, b, c); };
  const std::string why =
      explanation(ConformsAsAnglesToMatrix(conformance("intrinsic-ZYX").step(90).random(20).stress(false)), zyx);
  EXPECT_THAT(why, HasSubstr("degrees read as radians"));
  EXPECT_THAT(why, HasSubstr("add .radians() to conformance(...)"));
}

// glm's eulerAngleZYX is intrinsic Z-Y-X; claiming extrinsic-ZYX is the reversed order.
TEST(WrongAdapters, GlmIntrinsicClaimedExtrinsicFailsAsReversedOrder) {
  const auto glm_zyx = [](double a, double b, double c) { return glm::eulerAngleZYX(a, b, c); };
  const std::string why = explanation(ConformsAsAnglesToMatrix(few("extrinsic-ZYX")), glm_zyx);
  EXPECT_THAT(why, HasSubstr("the same axes in reversed order"));
}

// A decoder with the reversed order: glm's extractEulerAngleZYX claimed as extrinsic-ZYX.
TEST(WrongAdapters, GlmDecoderClaimedExtrinsicFailsAsReversedOrder) {
  const auto decode = [](const glm::dmat4& m) { return glm_rotations::extract(glm::extractEulerAngleZYX<double>, m); };
  const std::string why = explanation(ConformsAsMatrixToAngles(few("extrinsic-ZYX")), decode);
  EXPECT_THAT(why, HasSubstr("the same axes in reversed order"));
}

// A function that returns NaN somewhere fails, naming the row and entry, instead of throwing.
TEST(WrongAdapters, NanFailsNamingTheEntry) {
  const auto nan_at_the_pole = [](double a, double b, double c) {
    Eigen::Matrix3d m = eigen_rotations::intrinsic_matrix(2, 1, 0, a, b, c);
    if (std::abs(std::cos(b)) < 1e-12) m(1, 2) = std::nan("");
    return m;
  };
  const std::string why = explanation(ConformsAsAnglesToMatrix(few("intrinsic-ZYX")), nan_at_the_pole);
  EXPECT_THAT(why, HasSubstr("matrices[4, 5] is nan"));
  EXPECT_THAT(why, HasSubstr("the function returned it for the angles (0, 1.5707963267948966, 0)"));
}

}  // namespace
