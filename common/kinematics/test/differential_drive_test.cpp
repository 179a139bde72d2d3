// SPDX-License-Identifier: Apache-2.0
#include "hrvo/kinematics/differential_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hrvo::kinematics {
namespace {

constexpr double kPi = std::numbers::pi;
const DifferentialDriveParams kCreate{0.26, 0.5};

// Heading 0, v_new = 0.25 at +0.1 rad, tau = 0.2 s:
// eq. (6) v_r - v_l = 0.26 * 0.1 / 0.2 = 0.13, eq. (7) v_r + v_l = 0.5 -> v_r = 0.315, v_l = 0.185.
TEST(WheelSpeeds, DirectBranchSolvesEquationsSixAndSeven) {
  const auto result = wheelSpeedsFor(0.25 * Eigen::Vector2d(std::cos(0.1), std::sin(0.1)), 0.0,
                                     0.2, kCreate);
  EXPECT_EQ(result.branch, WheelBranch::kDirect);
  EXPECT_NEAR(result.wheels.right, 0.315, 1e-12);
  EXPECT_NEAR(result.wheels.left, 0.185, 1e-12);
}

// v_new = 0.45 at +0.5 rad: difference 0.26 * 0.5 / 0.2 = 0.65, sum 0.9 -> v_r = 0.775 > 0.5.
// Shift both by -0.275 keeping the difference: v_r = 0.5, v_l = -0.15.
TEST(WheelSpeeds, WheelAboveMaxShiftsBothKeepingDifference) {
  const auto result = wheelSpeedsFor(0.45 * Eigen::Vector2d(std::cos(0.5), std::sin(0.5)), 0.0,
                                     0.2, kCreate);
  EXPECT_EQ(result.branch, WheelBranch::kShifted);
  EXPECT_NEAR(result.wheels.right, 0.5, 1e-12);
  EXPECT_NEAR(result.wheels.left, -0.15, 1e-12);
  EXPECT_NEAR(result.wheels.right - result.wheels.left, 0.65, 1e-12);
}

// Target behind on the right: dtheta = -2.5 rad, difference 0.26 * -2.5 / 0.2 = -3.25, |.| > 1:
// rotate in place clockwise at full speed.
TEST(WheelSpeeds, DifferenceAboveTwiceMaxRotatesInPlace) {
  const auto result = wheelSpeedsFor(0.25 * Eigen::Vector2d(std::cos(-2.5), std::sin(-2.5)), 0.0,
                                     0.2, kCreate);
  EXPECT_EQ(result.branch, WheelBranch::kRotateInPlace);
  EXPECT_DOUBLE_EQ(result.wheels.right, -0.5);
  EXPECT_DOUBLE_EQ(result.wheels.left, 0.5);
}

// Heading 3.0 rad, target -3.0 rad: the wrapped difference is +0.2832 rad, not -6 rad.
TEST(WheelSpeeds, HeadingDifferenceIsWrapped) {
  const auto result = wheelSpeedsFor(0.2 * Eigen::Vector2d(std::cos(-3.0), std::sin(-3.0)), 3.0,
                                     0.2, kCreate);
  EXPECT_EQ(result.branch, WheelBranch::kDirect);
  const double dtheta = 2.0 * kPi - 6.0;
  EXPECT_NEAR(result.wheels.right - result.wheels.left, 0.26 * dtheta / 0.2, 1e-12);
}

TEST(WheelSpeeds, ZeroVelocityStopsWithoutTurning) {
  const auto result = wheelSpeedsFor(Eigen::Vector2d::Zero(), 1.0, 0.2, kCreate);
  EXPECT_EQ(result.branch, WheelBranch::kStopped);
  EXPECT_EQ(result.wheels.left, 0.0);
  EXPECT_EQ(result.wheels.right, 0.0);
  const auto nan = wheelSpeedsFor(Eigen::Vector2d(NAN, 0.0), 1.0, 0.2, kCreate);
  EXPECT_EQ(nan.branch, WheelBranch::kStopped);
}

TEST(Integrate, StraightLine) {
  const Pose2 end = integrate({1.0, 2.0, kPi / 2}, {0.3, 0.3}, 0.26, 2.0);
  EXPECT_NEAR(end.x, 1.0, 1e-12);
  EXPECT_NEAR(end.y, 2.6, 1e-12);
  EXPECT_NEAR(end.theta, kPi / 2, 1e-12);
}

// v = 0.2, omega = 0.26 / 0.26 = 1 rad/s... with v_r = 0.33, v_l = 0.07: v = 0.2, omega = 1.
// After pi/2 s the robot has turned a quarter circle of radius 0.2: from (0, 0, 0) to (0.2, 0.2).
TEST(Integrate, ArcIsExact) {
  const Pose2 end = integrate({0.0, 0.0, 0.0}, {0.07, 0.33}, 0.26, kPi / 2);
  EXPECT_NEAR(end.x, 0.2, 1e-12);
  EXPECT_NEAR(end.y, 0.2, 1e-12);
  EXPECT_NEAR(end.theta, kPi / 2, 1e-12);
}

TEST(Integrate, SpinInPlaceKeepsPosition) {
  const Pose2 end = integrate({0.5, -0.5, 0.0}, {-0.13, 0.13}, 0.26, kPi);
  EXPECT_NEAR(end.x, 0.5, 1e-12);
  EXPECT_NEAR(end.y, -0.5, 1e-12);
  EXPECT_NEAR(std::abs(end.theta), kPi, 1e-12);
}

// tau = 3 dt: a third of the change per cycle; tau <= dt: at once.
TEST(HolonomicVelocity, ReachesNewVelocityOverTau) {
  const Eigen::Vector2d v(0.3, 0.0);
  const Eigen::Vector2d v_new(0.0, 0.3);
  const Eigen::Vector2d next = holonomicVelocityFor(v, v_new, 0.1, 0.3);
  EXPECT_NEAR(next.x(), 0.2, 1e-12);
  EXPECT_NEAR(next.y(), 0.1, 1e-12);
  EXPECT_EQ(holonomicVelocityFor(v, v_new, 0.1, 0.05), v_new);
}

TEST(WrapAngle, IntoMinusPiToPi) {
  EXPECT_NEAR(wrapAngle(3.0 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.0 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
  EXPECT_EQ(wrapAngle(kPi), kPi);
  EXPECT_EQ(wrapAngle(-kPi), kPi) << "the half-open end";
  EXPECT_EQ(wrapAngle(3.0 * kPi), kPi);
  EXPECT_TRUE(std::isnan(wrapAngle(NAN)));
}

TEST(WheelSpeeds, AnUnknownHeadingStopsTheRobot) {
  DifferentialDriveParams params;
  const WheelCommandResult result = wheelSpeedsFor({0.2, 0.0}, NAN, 0.2, params);
  EXPECT_EQ(result.branch, WheelBranch::kStopped);
  EXPECT_EQ(result.wheels.left, 0.0);
  EXPECT_EQ(result.wheels.right, 0.0);
}

}  // namespace
}  // namespace hrvo::kinematics
