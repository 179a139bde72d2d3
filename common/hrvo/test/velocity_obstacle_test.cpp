// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/velocity_obstacle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hrvo {
namespace {

constexpr double kTol = 1e-9;
const double kCos30 = std::sqrt(3.0) / 2.0;

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): position, velocity, radius, as DiscState.
DiscState disc(double x, double y, double vx, double vy, double radius = 0.5) {
  DiscState state;
  state.p_W = {x, y};
  state.v_W = {vx, vy};
  state.radius = radius;
  return state;
}

void expectNear(const Vector2& actual, const Vector2& expected, double tolerance = 1e-7) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance) << "x of " << actual.transpose();
  EXPECT_NEAR(actual.y(), expected.y(), tolerance) << "y of " << actual.transpose();
}

// B at distance 2 with combined radius 1: sin(alpha) = 1/2, so the sides are at +-30 degrees.
TEST(VelocityObstacle, VoApexIsNeighbourVelocityAndSidesAreTangent) {
  const auto vo = makeVelocityObstacle(disc(0, 0, 1, 0), disc(2, 0, -1, 0), ObstacleKind::kVo);
  expectNear(vo.apex, {-1.0, 0.0});
  expectNear(vo.left, {kCos30, 0.5});
  expectNear(vo.right, {kCos30, -0.5});
  EXPECT_TRUE(vo.contains({0.0, 0.0}));     // relative velocity (1, 0) hits B
  EXPECT_FALSE(vo.contains({0.0, 1.0}));    // relative velocity (1, 1) at 45 degrees misses
}

TEST(VelocityObstacle, RvoApexIsMeanVelocity) {
  const auto rvo = makeVelocityObstacle(disc(0, 0, 1, 0.4), disc(2, 0, -1, 0), ObstacleKind::kRvo);
  expectNear(rvo.apex, {0.0, 0.2});
  expectNear(rvo.left, {kCos30, 0.5});
  expectNear(rvo.right, {kCos30, -0.5});
}

// v_A = (1, -0.2) is right of the centreline: det((2, 0), v_A - v_B = (2, -0.2)) = -0.4 < 0.
// Right side from the RVO apex (0, -0.1) along (c, -1/2), left side from the VO apex (-1, 0)
// along (c, 1/2), c = cos 30. Intersection: (-1, 0) + s (c, 1/2) = (0, -0.1) + t (c, -1/2)
// gives s = -0.2 - t and t = -(1 + 0.2 c) / (2 c) = -0.6773503, so the apex is
// (c t, -0.1 - t / 2) = (-0.5866025, 0.2386751).
TEST(VelocityObstacle, HrvoRightOfCentrelineKeepsRvoRightSideAndVoLeftSide) {
  const auto hrvo = makeVelocityObstacle(disc(0, 0, 1, -0.2), disc(2, 0, -1, 0),
                                         ObstacleKind::kHrvo);
  const double t = -(1.0 + 0.2 * kCos30) / (2.0 * kCos30);
  expectNear(hrvo.apex, {kCos30 * t, -0.1 - 0.5 * t});
  expectNear(hrvo.apex, {-0.5866025, 0.2386751});
  // The apex lies on the VO's left side and on the RVO's right side.
  EXPECT_NEAR(det(hrvo.left, hrvo.apex - Vector2(-1.0, 0.0)), 0.0, kTol);
  EXPECT_NEAR(det(hrvo.right, hrvo.apex - Vector2(0.0, -0.1)), 0.0, kTol);
}

TEST(VelocityObstacle, HrvoIsMirrorSymmetric) {
  const auto right = makeVelocityObstacle(disc(0, 0, 1, -0.2), disc(2, 0.3, -1, 0.1),
                                          ObstacleKind::kHrvo);
  const auto left = makeVelocityObstacle(disc(0, 0, 1, 0.2), disc(2, -0.3, -1, -0.1),
                                         ObstacleKind::kHrvo);
  auto mirror = [](const Vector2& v) { return Vector2(v.x(), -v.y()); };
  expectNear(left.apex, mirror(right.apex));
  expectNear(left.left, mirror(right.right));
  expectNear(left.right, mirror(right.left));
}

// Exactly head-on: det = 0, the right case. Right side from (0, 0) along (c, -1/2), left side from
// (-1, 0) along (c, 1/2): s = -t and -1 = 2 c t, t = -0.5773503, apex (c t, -t / 2) = (-0.5, 0.2886751).
TEST(VelocityObstacle, HeadOnTakesTheRightCaseForBothRobots) {
  const DiscState a = disc(0, 0, 1, 0);
  const DiscState b = disc(2, 0, -1, 0);
  const auto of_a = makeVelocityObstacle(a, b, ObstacleKind::kHrvo);
  const auto of_b = makeVelocityObstacle(b, a, ObstacleKind::kHrvo);
  expectNear(of_a.apex, {-0.5, 0.5 / std::sqrt(3.0)});
  // B's obstacle is A's turned by 180 degrees: both enlarge the same (their left) side.
  expectNear(of_b.apex, -of_a.apex);
  expectNear(of_b.left, -of_a.left);
  expectNear(of_b.right, -of_a.right);
}

// VO*: the sides move out by sigma(V_B) = 0.1; with half-angle 30 degrees the apex moves back along
// the centreline by 0.1 / sin(30) = 0.2.
TEST(VelocityObstacle, VoStarPushesSidesOutBySigmaOfNeighbourVelocity) {
  DiscState b = disc(2, 0, -1, 0);
  b.velocity_sigma = 0.1;
  const auto vo = makeVelocityObstacle(disc(0, 0, 1, 0), b, ObstacleKind::kVo);
  expectNear(vo.apex, {-1.2, 0.0});
}

// RVO*: (sigma(V_A) + sigma(V_B)) / 2 = (0.1 + 0.3) / 2 = 0.2, so the apex moves back by 0.4.
TEST(VelocityObstacle, RvoStarPushesSidesOutByMeanSigma) {
  DiscState a = disc(0, 0, 1, 0);
  DiscState b = disc(2, 0, -1, 0);
  a.velocity_sigma = 0.1;
  b.velocity_sigma = 0.3;
  const auto rvo = makeVelocityObstacle(a, b, ObstacleKind::kRvo);
  expectNear(rvo.apex, {-0.4, 0.0});
}

// Position sigmas grow the combined radius: 0.5 + 0.5 + 0.2 + 0.3 = 1.5 at distance 3 keeps
// sin(alpha) = 1/2.
TEST(VelocityObstacle, PositionSigmasGrowTheRadius) {
  DiscState a = disc(0, 0, 0, 0);
  DiscState b = disc(3, 0, 0, 0);
  a.position_sigma = 0.2;
  b.position_sigma = 0.3;
  const auto vo = makeVelocityObstacle(a, b, ObstacleKind::kVo);
  EXPECT_DOUBLE_EQ(vo.combined_radius, 1.5);
  expectNear(vo.left, {kCos30, 0.5});
}

// Overlap by 0.5 with recovery time 0.5 s wants 1 m/s, capped at 0.2 m/s: velocities must leave B at
// 0.2 m/s or more, so standing still is forbidden and backing away at 0.3 m/s is allowed.
TEST(VelocityObstacle, OverlapBecomesSeparatingHalfPlane) {
  ObstacleOptions options;
  options.overlap_recovery_time = 0.5;
  options.max_separation_speed = 0.2;
  const auto vo = makeVelocityObstacle(disc(0, 0, 0, 0), disc(0.5, 0, 0, 0), ObstacleKind::kVo,
                                       options);
  expectNear(vo.apex, {-0.2, 0.0});
  EXPECT_TRUE(vo.contains({0.0, 0.0}));
  EXPECT_TRUE(vo.contains({-0.1, 5.0}));
  EXPECT_FALSE(vo.contains({-0.3, 0.0}));
  EXPECT_FALSE(vo.contains({-0.3, -4.0}));
}

// Only the uncertainty overlaps: radii 0.5 + 0.5 at distance 1.2, position sigma 0.5 (combined
// 1.5). The half-plane forbids approaching B but asks for no separation speed: standing still is
// allowed, moving towards B is not.
TEST(VelocityObstacle, AnOverlapOfTheUncertaintyAloneOnlyForbidsApproaching) {
  ObstacleOptions options;
  options.overlap_recovery_time = 0.5;
  options.max_separation_speed = 0.2;
  DiscState b = disc(1.2, 0, 0, 0);
  b.position_sigma = 0.5;
  const auto vo = makeVelocityObstacle(disc(0, 0, 0, 0), b, ObstacleKind::kVo, options);
  EXPECT_DOUBLE_EQ(vo.combined_radius, 1.5);
  expectNear(vo.apex, {0.0, 0.0});
  EXPECT_FALSE(vo.contains({0.0, 0.0}));
  EXPECT_FALSE(vo.contains({0.0, 0.3}));
  EXPECT_TRUE(vo.contains({0.1, 0.0}));
}

// Overlapping with an uncertain velocity: the half-plane's side moves out by sigma(V_B) = 0.1 as a
// cone's sides do. B is said to move away at 0.3 m/s; separation 0.2 (capped): the apex is
// 0.3 - 0.2 - 0.1 = 0.0 along n, so following B at 0.05 m/s is no longer allowed.
TEST(VelocityObstacle, AnOverlapHalfPlaneMovesOutByTheVelocitySigma) {
  ObstacleOptions options;
  options.overlap_recovery_time = 0.5;
  options.max_separation_speed = 0.2;
  DiscState b = disc(0.5, 0, 0.3, 0);
  const auto sure = makeVelocityObstacle(disc(0, 0, 0, 0), b, ObstacleKind::kVo, options);
  expectNear(sure.apex, {0.1, 0.0});
  EXPECT_FALSE(sure.contains({0.05, 0.0}));
  b.velocity_sigma = 0.1;
  const auto unsure = makeVelocityObstacle(disc(0, 0, 0, 0), b, ObstacleKind::kVo, options);
  expectNear(unsure.apex, {0.0, 0.0});
  EXPECT_TRUE(unsure.contains({0.05, 0.0}));
  EXPECT_FALSE(unsure.contains({-0.05, 0.0}));
}

TEST(VelocityObstacle, DegenerateInputsGiveFiniteObstacles) {
  for (const auto kind : {ObstacleKind::kVo, ObstacleKind::kRvo, ObstacleKind::kHrvo}) {
    // Coincident centres, exactly touching, and barely apart.
    for (const double x : {0.0, 1.0, 1.0 + 1e-15, 1.0 + 1e-9, 1e6}) {
      const auto vo = makeVelocityObstacle(disc(0, 0, 0.3, 0), disc(x, 0, -0.3, 0), kind);
      EXPECT_TRUE(vo.apex.allFinite()) << x;
      EXPECT_TRUE(vo.left.allFinite()) << x;
      EXPECT_TRUE(vo.right.allFinite()) << x;
      EXPECT_NEAR(vo.left.norm(), 1.0, 1e-9);
      EXPECT_NEAR(vo.right.norm(), 1.0, 1e-9);
    }
  }
}

// Time horizon 10 s: B at distance 2 with combined radius 1, both at rest. The gap 1 closes in
// 10 s at 0.1 m/s: the VO is cut at v_x > 0.1; each robot takes half of it in the RVO and HRVO:
// v_x > 0.05 from the RVO apex (0, 0).
TEST(VelocityObstacle, TimeHorizonCutsTheConeWhereTheGapClosesAfterIt) {
  ObstacleOptions options;
  options.time_horizon = 10.0;
  const auto vo = makeVelocityObstacle(disc(0, 0, 0, 0), disc(2, 0, 0, 0), ObstacleKind::kVo,
                                       options);
  expectNear(vo.cut_normal, {1.0, 0.0});
  EXPECT_NEAR(vo.cut_offset, 0.1, 1e-12);
  EXPECT_TRUE(vo.contains({0.2, 0.0}));
  EXPECT_FALSE(vo.contains({0.07, 0.0}));  // reaches B only after 1 / 0.07 = 14 s
  const auto hrvo = makeVelocityObstacle(disc(0, 0, 0, 0), disc(2, 0, 0, 0),
                                         ObstacleKind::kHrvo, options);
  EXPECT_NEAR(hrvo.cut_offset, 0.05, 1e-12);
  EXPECT_TRUE(hrvo.contains({0.07, 0.0}));
  EXPECT_FALSE(hrvo.contains({0.04, 0.0}));
  // Without a horizon nothing is cut: the slowest approach is inside.
  EXPECT_TRUE(makeVelocityObstacle(disc(0, 0, 0, 0), disc(2, 0, 0, 0), ObstacleKind::kVo)
                  .contains({0.01, 0.0}));
}

}  // namespace
}  // namespace hrvo
