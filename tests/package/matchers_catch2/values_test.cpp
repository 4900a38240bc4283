// The Catch2 matchers of one value: IsRotation, IsSameRotationAs, MatchesEulerAngles, each
// passing on a true case and failing, with validate's cause, on a wrong one.
#include "eigen_rotations.hpp"
#include "explanation.hpp"
#include "glm_rotations.hpp"

#include <rotproof/testing/catch2.hpp>

#include <catch2/catch.hpp>

#include <array>

namespace {

using namespace rotproof::testing::catch2;
using rotproof::testing::angle_unit;

constexpr double pi = 3.14159265358979323846;

TEST_CASE("IsRotation on Eigen, glm and std::array; a scaled matrix fails as a uniform scale") {
  const std::array<double, 9> heading_90{0, 0, 1, 0, 1, 0, -1, 0, 0};
  CHECK_THAT(heading_90, IsRotation());
  CHECK_THAT(eigen_rotations::intrinsic_matrix(0, 2, 1, 1.0, 0.5, -2.0), IsRotation());
  CHECK_THAT(glm::eulerAngleXZY(1.0, 0.5, -2.0), IsRotation());
  CHECK_THAT(glm::dquat(glm::dvec3(1.0, 0.5, -2.0)), IsRotation());
  std::array<double, 9> scaled = heading_90;
  for (double& x : scaled) x *= 0.999;
  CHECK_THAT(explanation(IsRotation(), scaled), Catch::Contains("uniform scale"));
}

TEST_CASE("IsSameRotationAs: q and -q alike, across libraries; the conjugate fails as such") {
  const Eigen::Quaterniond q = eigen_rotations::intrinsic_quaternion(2, 1, 0, 0.3, 0.2, 0.1);
  const glm::dquat g = glm::quat_cast(glm::eulerAngleZYX(0.3, 0.2, 0.1));
  CHECK_THAT(g, IsSameRotationAs(q));
  CHECK_THAT(-g, IsSameRotationAs(q));
  CHECK_THAT(glm::eulerAngleZYX(0.3, 0.2, 0.1), IsSameRotationAs(q.toRotationMatrix()));
  CHECK_THAT(explanation(IsSameRotationAs(q), glm::conjugate(g)), Catch::Contains("the conjugate quaternion"));
}

TEST_CASE("MatchesEulerAngles in the CLI's spellings; degrees as radians fails as such") {
  const Eigen::Matrix3d m = eigen_rotations::intrinsic_matrix(1, 2, 0, pi / 2, pi / 4, 0);
  CHECK_THAT(m, MatchesEulerAngles("YZX", {90, 45, 0}));
  CHECK_THAT(m, MatchesEulerAngles("intrinsic-yzx", Eigen::Vector3d(pi / 2, pi / 4, 0), angle_unit::radians));
  CHECK_THAT(explanation(MatchesEulerAngles("YZX", {90, 45, 0}, angle_unit::radians), m), Catch::Contains("degrees"));
}

// Fails on purpose ([!shouldfail] passes only if it does): the output shows a failing CHECK_THAT
// exactly as a user sees it.
TEST_CASE("A failing CHECK_THAT prints validate's text", "[!shouldfail]") {
  const Eigen::Matrix3d transposed = eigen_rotations::intrinsic_matrix(1, 2, 0, pi / 2, pi / 4, 0).transpose();
  CHECK_THAT(transposed, MatchesEulerAngles("YZX", {90, 45, 0}));
}

}  // namespace
