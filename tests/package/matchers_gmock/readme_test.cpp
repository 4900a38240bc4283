// The README's example ("C++ test matchers"): a user's function under test and three assertions.
#include <rotproof/testing/gmock.hpp>

#include <Eigen/Geometry>
#include <gmock/gmock.h>

using namespace rotproof::testing::gmock;
using rotproof::testing::conformance;

// The code under test: yaw about z, then pitch about the new y, then roll about the newest x.
Eigen::Matrix3d yaw_pitch_roll(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

constexpr double quarter_turn = 1.5707963267948966;  // pi / 2

TEST(YawPitchRoll, IsAerospace321) {
  // rotproof's grid, random and stress vectors (poles, half turns, ...) through the function.
  EXPECT_THAT(yaw_pitch_roll, ConformsAsAnglesToMatrix(conformance("3-2-1").radians()));
  // One value: a rotation, and the one of these angles (degrees unless told otherwise).
  EXPECT_THAT(yaw_pitch_roll(0.1, 0.2, 0.3), IsRotation());
  EXPECT_THAT(yaw_pitch_roll(0, quarter_turn, 0), MatchesEulerAngles("intrinsic-ZYX", {0, 90, 0}));
}
