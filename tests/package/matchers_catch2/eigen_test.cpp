// Eigen 3.4's rotations through the Catch2 matchers: AngleAxis products as angles -> matrix and
// angles -> quaternion, Matrix3d::eulerAngles as matrix -> angles, for several conventions.
#include "eigen_rotations.hpp"
#include "explanation.hpp"

#include <rotproof/testing/catch2.hpp>

#include <catch2/catch.hpp>

namespace {

using namespace rotproof::testing::catch2;
using rotproof::testing::conformance;
using eigen_rotations::extrinsic_matrix;
using eigen_rotations::intrinsic_matrix;
using eigen_rotations::intrinsic_quaternion;

// Fewer vectors than the default: the grid of 45 degrees and the stress rows cover every pole.
conformance eigen_vectors(const char* name) { return conformance(name).radians().step(45).random(100); }

TEST_CASE("Eigen: AngleAxis products are the intrinsic and extrinsic matrices") {
  CHECK_THAT([](double a, double b, double c) { return intrinsic_matrix(2, 1, 0, a, b, c); },
             ConformsAsAnglesToMatrix(eigen_vectors("intrinsic-ZYX")));
  CHECK_THAT([](double a, double b, double c) { return intrinsic_matrix(0, 1, 0, a, b, c); },
             ConformsAsAnglesToMatrix(eigen_vectors("XYX")));
  CHECK_THAT([](double a, double b, double c) { return extrinsic_matrix(2, 0, 1, a, b, c); },
             ConformsAsAnglesToMatrix(eigen_vectors("extrinsic-zxy")));
}

TEST_CASE("Eigen: AngleAxis products are the intrinsic quaternions") {
  CHECK_THAT([](const std::array<double, 3>& t) { return intrinsic_quaternion(1, 2, 0, t[0], t[1], t[2]); },
             ConformsAsAnglesToQuaternion(eigen_vectors("heading-attitude-bank")));
}

// The first angle of eulerAngles lies in [0, pi]: the matrices pass, canonical ranges do not.
TEST_CASE("Eigen: eulerAngles decodes intrinsic sequences, not into canonical ranges") {
  const auto zyx = [](const Eigen::Matrix3d& m) { return m.eulerAngles(2, 1, 0); };
  CHECK_THAT(zyx, ConformsAsMatrixToAngles(eigen_vectors("intrinsic-ZYX")));
  CHECK_THAT([](const Eigen::Matrix3d& m) { return m.eulerAngles(0, 1, 0); },
             ConformsAsMatrixToAngles(eigen_vectors("intrinsic-XYX")));
  CHECK_THAT(explanation(ConformsAsMatrixToAngles(eigen_vectors("intrinsic-ZYX").canonical()), zyx),
             Catch::Contains("FAIL canonical-range"));
}

}  // namespace
