// Adapters with a deliberate mistake fail through the Catch2 matchers, and the failure names the
// mistake with validate's words: a transposed matrix, a reversed axis order.
#include "eigen_rotations.hpp"
#include "explanation.hpp"
#include "glm_rotations.hpp"

#include <rotproof/testing/catch2.hpp>

#include <catch2/catch.hpp>

namespace {

using namespace rotproof::testing::catch2;
using rotproof::testing::conformance;

conformance few(const char* name) { return conformance(name).radians().step(90).random(20).stress(false); }

TEST_CASE("A transposed Eigen matrix fails as the transposed matrix") {
  const auto transposed = [](double a, double b, double c) {
    return eigen_rotations::intrinsic_matrix(1, 2, 0, a, b, c).transpose().eval();
  };
  CHECK_THAT(explanation(ConformsAsAnglesToMatrix(few("YZX")), transposed),
             Catch::Contains("likely cause: the transposed matrix: active and passive mixed up"));
  CHECK_THAT(transposed, ConformsAsAnglesToMatrix(few("YZX").passive()));
}

TEST_CASE("Eigen's AngleAxis product in reversed order fails as the reversed order") {
  // R_z(c) R_y(b) R_x(a) claimed as intrinsic X-Y-Z (which is R_x(a) R_y(b) R_z(c)).
  const auto reversed = [](double a, double b, double c) { return eigen_rotations::extrinsic_matrix(0, 1, 2, a, b, c); };
  CHECK_THAT(explanation(ConformsAsAnglesToMatrix(few("intrinsic-XYZ")), reversed),
             Catch::Contains("likely cause: the same axes in reversed order"));
}

TEST_CASE("glm's decoder claimed for the reversed order fails as the reversed order") {
  const auto decode = [](const glm::dmat4& m) { return glm_rotations::extract(glm::extractEulerAngleYXZ<double>, m); };
  CHECK_THAT(explanation(ConformsAsMatrixToAngles(few("extrinsic-YXZ")), decode),
             Catch::Contains("likely cause: the same axes in reversed order"));
}

}  // namespace
