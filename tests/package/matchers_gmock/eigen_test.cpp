// Eigen 3.4's rotations through the GoogleMock matchers: AngleAxis products as angles -> matrix and
// angles -> quaternion, Matrix3d::eulerAngles as matrix -> angles, for several conventions.
#include "eigen_rotations.hpp"
#include "explanation.hpp"

#include <rotproof/testing/gmock.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using namespace rotproof::testing::gmock;
using rotproof::testing::conformance;
using eigen_rotations::extrinsic_matrix;
using eigen_rotations::intrinsic_matrix;
using eigen_rotations::intrinsic_quaternion;

// Fewer vectors than the default (grid of 15 degrees, 1000 random): the grid of 45 degrees and the
// stress rows still cover every pole and half turn, and the suite stays quick under sanitizers too.
conformance eigen_vectors(const char* name) { return conformance(name).radians().step(45).random(100); }

TEST(EigenAngleAxis, ProductsAreTheIntrinsicMatrices) {
  EXPECT_THAT([](double a, double b, double c) { return intrinsic_matrix(2, 1, 0, a, b, c); },
              ConformsAsAnglesToMatrix(eigen_vectors("intrinsic-ZYX")));
  EXPECT_THAT([](double a, double b, double c) { return intrinsic_matrix(1, 2, 0, a, b, c); },
              ConformsAsAnglesToMatrix(eigen_vectors("YZX")));  // scipy's spelling: heading-attitude-bank
  EXPECT_THAT([](double a, double b, double c) { return intrinsic_matrix(2, 0, 2, a, b, c); },
              ConformsAsAnglesToMatrix(eigen_vectors("intrinsic-zxz")));
}

TEST(EigenAngleAxis, ReversedProductsAreTheExtrinsicMatrices) {
  EXPECT_THAT([](double a, double b, double c) { return extrinsic_matrix(0, 1, 2, a, b, c); },
              ConformsAsAnglesToMatrix(eigen_vectors("extrinsic-XYZ")));
  EXPECT_THAT([](double a, double b, double c) { return extrinsic_matrix(1, 0, 1, a, b, c); },
              ConformsAsAnglesToMatrix(eigen_vectors("yxy")));  // scipy: lowercase is extrinsic
}

TEST(EigenAngleAxis, ProductsAreTheIntrinsicQuaternions) {
  EXPECT_THAT([](double a, double b, double c) { return intrinsic_quaternion(2, 1, 0, a, b, c); },
              ConformsAsAnglesToQuaternion(eigen_vectors("3-2-1")));  // aerospace yaw, pitch, roll
  EXPECT_THAT([](double a, double b, double c) { return intrinsic_quaternion(0, 2, 0, a, b, c); },
              ConformsAsAnglesToQuaternion(eigen_vectors("intrinsic-XZX")));
}

// eulerAngles(a0, a1, a2) gives angles with M = R_a0(e0) R_a1(e1) R_a2(e2), the first in [0, pi]:
// the matrices they give back are checked, so they pass though they are often not canonical.
TEST(EigenEulerAngles, DecodesIntrinsicSequences) {
  EXPECT_THAT([](const Eigen::Matrix3d& m) { return m.eulerAngles(2, 1, 0); },
              ConformsAsMatrixToAngles(eigen_vectors("intrinsic-ZYX")));
  EXPECT_THAT([](const Eigen::Matrix3d& m) { return m.eulerAngles(1, 2, 0); },
              ConformsAsMatrixToAngles(eigen_vectors("intrinsic-YZX")));
  EXPECT_THAT([](const Eigen::Matrix3d& m) { return m.eulerAngles(2, 0, 2); },
              ConformsAsMatrixToAngles(eigen_vectors("intrinsic-ZXZ")));
}

// The same decoder is not canonical: its first angle lies in [0, pi], rotproof's in (-pi, pi].
TEST(EigenEulerAngles, IsNotCanonical) {
  const auto decode = [](const Eigen::Matrix3d& m) { return m.eulerAngles(2, 1, 0); };
  EXPECT_THAT(explanation(ConformsAsMatrixToAngles(eigen_vectors("intrinsic-ZYX").canonical()), decode),
              testing::HasSubstr("FAIL canonical-range"));
}

}  // namespace
