// The matchers of one value on every matrix and quaternion type they take: IsRotation,
// IsSameRotationAs, MatchesEulerAngles, each passing on a true case and failing, with validate's
// cause, on a wrong one; and the whole message of a failing EXPECT_THAT as a user sees it.
#include "eigen_rotations.hpp"
#include "explanation.hpp"
#include "glm_rotations.hpp"

#include <rotproof/testing/gmock.hpp>
#include <rotproof/testing/gtest.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <array>
#include <string>

namespace {

using namespace rotproof::testing::gmock;
using rotproof::testing::angle_unit;
using testing::HasSubstr;
using testing::Not;

constexpr double pi = 3.14159265358979323846;


// Heading 90 about y: x goes to -z, z to x (rotproof's table, row-major).
const std::array<double, 9> heading_90{0, 0, 1, 0, 1, 0, -1, 0, 0};

TEST(IsRotation, TakesEveryMatrixType) {
  EXPECT_THAT(heading_90, IsRotation());
  EXPECT_THAT(eigen_rotations::intrinsic_matrix(2, 1, 0, 0.1, 0.2, 0.3), IsRotation());
  EXPECT_THAT(glm::dmat3(glm::eulerAngleYXZ(0.1, 0.2, 0.3)), IsRotation());
  EXPECT_THAT(glm::eulerAngleYXZ(0.1, 0.2, 0.3), IsRotation());  // dmat4: the bottom row is checked too
  EXPECT_THAT(eigen_rotations::intrinsic_quaternion(2, 1, 0, 0.1, 0.2, 0.3), IsRotation());
}

TEST(IsRotation, FailsWithValidatesCause) {
  std::array<double, 9> scaled = heading_90;
  for (double& x : scaled) x *= 1.001;
  EXPECT_THAT(explanation(IsRotation(), scaled), HasSubstr("uniform scale"));
  Eigen::Matrix3d mirrored = eigen_rotations::intrinsic_matrix(2, 1, 0, 0.1, 0.2, 0.3);
  mirrored.col(2) *= -1;
  EXPECT_THAT(explanation(IsRotation(), mirrored), HasSubstr("reflection"));
  EXPECT_THAT(explanation(IsRotation(), std::array<double, 4>{1, 0.01, 0, 0}), HasSubstr("quaternion not normalised"));
  // float32 entries pass at validate's float32 tolerance only.
  const glm::mat3 single(glm::eulerAngleYXZ(0.1f, 0.2f, 0.3f));
  EXPECT_THAT(single, IsRotation(1e-6));
  EXPECT_THAT(single, Not(IsRotation(1e-12)));
}

TEST(IsSameRotationAs, QuaternionsOfEitherSign) {
  const Eigen::Quaterniond q = eigen_rotations::intrinsic_quaternion(1, 2, 0, 0.4, -0.5, 0.6);
  const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_THAT(minus_q, IsSameRotationAs(q));
  EXPECT_THAT(q.toRotationMatrix(), IsSameRotationAs(minus_q));  // matrix against quaternion
  const glm::dquat g = glm::quat_cast(glm::eulerAngleYZX(0.4, -0.5, 0.6));
  EXPECT_THAT(g, IsSameRotationAs(q));                            // glm against Eigen
  EXPECT_THAT(-g, IsSameRotationAs(std::array<double, 4>{q.w(), q.x(), q.y(), q.z()}));
}

TEST(IsSameRotationAs, Matrices) {
  const Eigen::Matrix3d m = eigen_rotations::intrinsic_matrix(1, 2, 0, 0.4, -0.5, 0.6);
  EXPECT_THAT(glm::eulerAngleYZX(0.4, -0.5, 0.6), IsSameRotationAs(m));
  EXPECT_THAT(explanation(IsSameRotationAs(m), m.transpose().eval()), HasSubstr("transposed"));
}

TEST(IsSameRotationAs, ConjugateFailsAsConjugate) {
  const glm::dquat q = glm::quat_cast(glm::eulerAngleZYX(0.4, -0.5, 0.6));
  const std::string why = explanation(IsSameRotationAs(q), glm::conjugate(q));
  EXPECT_THAT(why, HasSubstr("likely cause: the conjugate quaternion"));
  // "expected" is the expected quaternion's entry, "found" the one found.
  EXPECT_THAT(why, HasSubstr("expected " + std::to_string(q.x).substr(0, 6)));
}

TEST(IsSameRotationAs, XyzwOrderAgainstAMatrixFailsAsSuch) {
  const Eigen::Quaterniond q = eigen_rotations::intrinsic_quaternion(2, 0, 1, 0.4, -0.5, 0.6);
  const std::array<double, 4> coeffs{q.coeffs()[0], q.coeffs()[1], q.coeffs()[2], q.coeffs()[3]};  // Eigen's x y z w
  EXPECT_THAT(explanation(IsSameRotationAs(q.toRotationMatrix()), coeffs), HasSubstr("(x, y, z, w) order"));
}

TEST(IsSameRotationAs, FoundMustBeARotation) {
  Eigen::Matrix3d m = eigen_rotations::intrinsic_matrix(2, 0, 1, 0.4, -0.5, 0.6);
  const Eigen::Matrix3d expected = m;
  m *= 1.01;
  EXPECT_THAT(explanation(IsSameRotationAs(expected), m), HasSubstr("not a rotation"));
}

TEST(MatchesEulerAngles, ConventionsAsTheCliSpellsThem) {
  // Heading 90, attitude 0, bank 0 (degrees, exact on the lattice) in several spellings.
  EXPECT_THAT(heading_90, MatchesEulerAngles("YZX", {90, 0, 0}));
  EXPECT_THAT(heading_90, MatchesEulerAngles("heading-attitude-bank", {90, 0, 0}));
  EXPECT_THAT(eigen_rotations::intrinsic_matrix(2, 1, 0, 0.1, 0.2, 0.3),
              MatchesEulerAngles("intrinsic-zyx", Eigen::Vector3d(0.1, 0.2, 0.3), angle_unit::radians));
  EXPECT_THAT(eigen_rotations::intrinsic_quaternion(2, 1, 0, 0.1, 0.2, 0.3),
              MatchesEulerAngles("3-2-1", glm::dvec3(0.1, 0.2, 0.3), angle_unit::radians));
  EXPECT_THAT(glm::eulerAngleXYZ(pi / 2, 0.0, 0.0), MatchesEulerAngles("XYZ", {90, 0, 0}));
}

TEST(MatchesEulerAngles, WrongUnitOrOrderFailsAsSuch) {
  EXPECT_THAT(explanation(MatchesEulerAngles("YZX", {30, 20, 10}, angle_unit::radians),
                          eigen_rotations::intrinsic_matrix(1, 2, 0, pi / 6, pi / 9, pi / 18)),
              HasSubstr("radians read as degrees: the matrix is that of the angles taken in degrees (if the angles are "
                        "degrees, pass angle_unit::degrees (the default))"));
  EXPECT_THAT(explanation(MatchesEulerAngles("YZX", {pi / 6, pi / 9, pi / 18}),
                          eigen_rotations::intrinsic_matrix(1, 2, 0, pi / 6, pi / 9, pi / 18)),
              HasSubstr("degrees read as radians: the matrix is that of the angles taken in radians (if the angles are "
                        "radians, pass angle_unit::radians)"));
  EXPECT_THAT(explanation(MatchesEulerAngles("extrinsic-YZX", {30, 20, 10}),
                          eigen_rotations::intrinsic_matrix(1, 2, 0, pi / 6, pi / 9, pi / 18)),
              HasSubstr("reversed order"));
}

TEST(MatchesEulerAngles, UnknownConventionThrows) {
  EXPECT_THROW(MatchesEulerAngles("YZQ", {0, 0, 0}), std::invalid_argument);
}

// A failing EXPECT_THAT: its whole message names the value, what was expected and validate's verdict.
TEST(FailureMessage, IsValidatesText) {
  const Eigen::Matrix3d transposed = eigen_rotations::intrinsic_matrix(1, 2, 0, pi / 2, pi / 4, 0).transpose();
  EXPECT_NONFATAL_FAILURE(EXPECT_THAT(transposed, MatchesEulerAngles("YZX", {90, 45, 0})),
                          "Expected: is the rotation of the intrinsic-YZX angles (90, 45, 0) degrees within 1e-09");
  EXPECT_NONFATAL_FAILURE(EXPECT_THAT(transposed, MatchesEulerAngles("YZX", {90, 45, 0})),
                          "row 0: FAIL matrix-vs-angles");
  EXPECT_NONFATAL_FAILURE(EXPECT_THAT(transposed, MatchesEulerAngles("YZX", {90, 45, 0})),
                          "likely cause: the transposed matrix");
  // Plain gtest, no gmock: the verdict as an AssertionResult.
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(rotproof::testing::as_assertion(rotproof::testing::check_euler_angles(
                              transposed, "YZX", std::array<double, 3>{90, 45, 0}))),
                          "likely cause: the transposed matrix");
}

}  // namespace
