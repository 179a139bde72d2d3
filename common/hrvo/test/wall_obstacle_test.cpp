// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hrvo/arena/static_map.h"
#include "hrvo/hrvo/planner.h"
#include "hrvo/hrvo/velocity_obstacle.h"

namespace hrvo {
namespace {

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): position, then radius, as DiscState.
DiscState at(double x, double y, double radius) {
  DiscState state;
  state.p_W = {x, y};
  state.radius = radius;
  return state;
}

Vector2 unitAt(double angle) { return {std::cos(angle), std::sin(angle)}; }

void expectNear(const Vector2& actual, const Vector2& expected, double tolerance = 1e-9) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance) << "x of " << actual.transpose();
  EXPECT_NEAR(actual.y(), expected.y(), tolerance) << "y of " << actual.transpose();
}

// Exact distances as an oracle: the arena library's, which does not build on the cones.
using arena::pointSegmentDistance;
using arena::segmentDistance;

// A wall x = 2 for y in [-1, 1], free side towards the robot at the origin (radius 0.5, horizon
// 2 s). Nearest point (2, 0) at d = 2: the cut is x > (2 - 0.5) / 2 = 0.75. The capsule's
// tangents are those of its end discs: the end (2, 1) is at atan2(1, 2) = 26.565 degrees and
// distance sqrt(5), seen under asin(0.5 / sqrt(5)) = 12.921 degrees, so the left side is at
// 39.486 degrees; the right side mirrors it from the end (2, -1).
TEST(WallObstacle, TangentToTheCapsuleAndCutAtTheHorizon) {
  const WallSegment wall{{2.0, -1.0}, {2.0, 1.0}};
  const VelocityObstacle obstacle = makeWallObstacle(at(0, 0, 0.5), wall, 2.0);
  const double side = std::atan2(1.0, 2.0) + std::asin(0.5 / std::sqrt(5.0));
  EXPECT_NEAR(side * 180.0 / std::numbers::pi, 39.486, 1e-3);
  expectNear(obstacle.apex, {0.0, 0.0});
  expectNear(obstacle.left, unitAt(side));
  expectNear(obstacle.right, unitAt(-side));
  expectNear(obstacle.cut_normal, {1.0, 0.0});
  EXPECT_NEAR(obstacle.cut_offset, 0.75, 1e-12);
  EXPECT_TRUE(obstacle.is_static);
  EXPECT_TRUE(obstacle.contains({1.0, 0.0}));    // reaches x = 1.5 after 1.5 s
  EXPECT_FALSE(obstacle.contains({0.5, 0.0}));   // only after 3 s: beyond the horizon
  EXPECT_FALSE(obstacle.contains({0.0, 0.0}));   // standing still is always free
  EXPECT_FALSE(obstacle.contains(1.2 * unitAt(side + 0.01)));  // passes above the end
  EXPECT_TRUE(obstacle.contains(1.2 * unitAt(side - 0.01)));
}

// The robot radius grows by its position sigma and the margin: R = 0.3 + 0.05 + 0.15 = 0.5, the
// same obstacle as above.
TEST(WallObstacle, RadiusGrowsBySigmaAndMargin) {
  DiscState self = at(0, 0, 0.3);
  self.position_sigma = 0.05;
  ObstacleOptions options;
  options.safety_margin = 0.15;
  const VelocityObstacle grown = makeWallObstacle(self, {{2.0, 1.0}, {2.0, -1.0}}, 2.0, options);
  const VelocityObstacle plain = makeWallObstacle(at(0, 0, 0.5), {{2.0, 1.0}, {2.0, -1.0}}, 2.0);
  expectNear(grown.left, plain.left);
  expectNear(grown.right, plain.right);
  EXPECT_NEAR(grown.cut_offset, plain.cut_offset, 1e-12);
}

// Overlapping: the wall x = 0.3 is 0.3 from a robot of radius 0.5, a penetration of 0.2 that
// would separate at 0.2 / 0.5 s = 0.4 m/s, capped at 0.2 m/s: only v_x <= -0.2 is free.
TEST(WallObstacle, OverlapLeavesOnlyMovingAway) {
  const VelocityObstacle obstacle = makeWallObstacle(at(0, 0, 0.5), {{0.3, 1.0}, {0.3, -1.0}}, 2.0);
  EXPECT_TRUE(obstacle.contains({0.0, 0.0}));
  EXPECT_TRUE(obstacle.contains({-0.1, 0.4}));
  EXPECT_FALSE(obstacle.contains({-0.3, 0.0}));
  expectNear(obstacle.cut_normal, {1.0, 0.0});
  EXPECT_NEAR(obstacle.cut_offset, -0.2, 1e-12);
}

// On the segment itself the nearest point is the centre: away is the free side (left of a -> b).
TEST(WallObstacle, CentreOnTheWallMovesToTheFreeSide) {
  const VelocityObstacle obstacle = makeWallObstacle(at(0, 0, 0.2), {{0.0, -1.0}, {0.0, 1.0}}, 2.0);
  EXPECT_FALSE(obstacle.contains({-0.3, 0.0}));  // left of +y is -x
  EXPECT_TRUE(obstacle.contains({0.3, 0.0}));
}

TEST(WallObstacle, FacesOnlyFromTheFreeSide) {
  const WallSegment wall{{2.0, -1.0}, {2.0, 1.0}};  // free side x < 2
  EXPECT_TRUE(facesWall(at(0, 0, 0.2), wall));
  EXPECT_FALSE(facesWall(at(3, 0, 0.2), wall));
}

// Every velocity that brings the disc within R of the segment within the horizon is inside the
// obstacle (it may hold more, never less); and each velocity inside it points at the capsule.
TEST(WallObstacle, HoldsEveryVelocityThatTouchesWithinTheHorizon) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  std::uniform_real_distribution<double> radius_of(0.05, 0.6);
  int touching = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const WallSegment wall{{coordinate(rng), coordinate(rng)}, {coordinate(rng), coordinate(rng)}};
    const double radius = radius_of(rng);
    const double horizon = 2.0;
    if (pointSegmentDistance(Vector2::Zero(), wall.a, wall.b) <= radius) continue;
    const VelocityObstacle obstacle = makeWallObstacle(at(0, 0, radius), wall, horizon);
    const Vector2 v(speed(rng), speed(rng));
    const double within_horizon = segmentDistance(Vector2::Zero(), horizon * v, wall.a, wall.b);
    if (within_horizon < radius - 1e-6) {
      ++touching;
      EXPECT_TRUE(obstacle.contains(v)) << "trial " << trial;
    }
    if (obstacle.contains(v)) {
      const double on_ray = segmentDistance(Vector2::Zero(), 1e6 * v, wall.a, wall.b);
      EXPECT_LT(on_ray, radius + 1e-6) << "trial " << trial;
    }
  }
  EXPECT_GT(touching, 1000);  // the property was exercised
}

// Heading straight for a long wall 1 m ahead at 0.5 m/s with R = 0.2 and a 2 s horizon: the
// robot may approach at (1 - 0.2) / 2 = 0.4 m/s, and the nearest free velocity is that.
TEST(HrvoPlanner, SlowsBeforeAWallAhead) {
  HrvoPlanner planner;
  const std::vector<WallSegment> walls{{{1.0, -5.0}, {1.0, 5.0}}};
  const VelocityChoice choice = planner.plan(at(0, 0, 0.2), {0.5, 0.0}, 0.5, {}, walls);
  ASSERT_TRUE(choice.feasible);
  expectNear(choice.velocity, {0.4, 0.0}, 1e-9);
}

// A wall seen from behind (free side away from the robot) is left out; so is one that cannot be
// reached within the horizon at max speed: (3 - 0.2) / 2 = 1.4 > 0.5.
TEST(HrvoPlanner, LeavesOutWallsBehindAndOutOfReach) {
  HrvoPlanner planner;
  const std::vector<WallSegment> walls{{{1.0, 5.0}, {1.0, -5.0}}, {{3.0, -5.0}, {3.0, 5.0}}};
  const VelocityChoice choice = planner.plan(at(0, 0, 0.2), {0.5, 0.0}, 0.5, {}, walls);
  EXPECT_TRUE(planner.lastObstacles().empty());
  expectNear(choice.velocity, {0.5, 0.0});
}

// Driving along a corridor 1 m wide: the walls do not slow it down.
TEST(HrvoPlanner, DrivesAlongACorridor) {
  HrvoPlanner planner;
  const std::vector<WallSegment> walls{{{-5.0, 0.5}, {5.0, 0.5}}, {{-5.0, -0.5}, {5.0, -0.5}}};
  // Free sides: left of +x is +y, so the upper wall must run -x to keep the corridor on its
  // left; it is given as +x here and is seen from behind: only the lower wall counts.
  const VelocityChoice choice = planner.plan(at(0, 0, 0.2), {0.5, 0.0}, 0.5, {}, walls);
  EXPECT_EQ(planner.lastObstacles().size(), 1U);
  expectNear(choice.velocity, {0.5, 0.0});
  const std::vector<WallSegment> both{{{5.0, 0.5}, {-5.0, 0.5}}, {{-5.0, -0.5}, {5.0, -0.5}}};
  const VelocityChoice inside = planner.plan(at(0, 0, 0.2), {0.5, 0.0}, 0.5, {}, both);
  EXPECT_EQ(planner.lastObstacles().size(), 2U);
  expectNear(inside.velocity, {0.5, 0.0});
}

// A gap of 0.3 m between two walls is too narrow for a robot of radius 0.25: straight through
// it is blocked at any speed above the cut (the capsules overlap across the gap).
TEST(HrvoPlanner, DoesNotEnterAGapNarrowerThanItsDiameter) {
  const DiscState self = at(0.0, -0.6, 0.25);
  const std::vector<WallSegment> walls{{{-0.15, 0.0}, {-1.0, 0.0}}, {{1.0, 0.0}, {0.15, 0.0}}};
  HrvoPlanner planner;
  const VelocityChoice choice = planner.plan(self, {0.0, 0.5}, 0.5, {}, walls);
  ASSERT_TRUE(choice.feasible);
  // The cut of either wall: d = sqrt(0.15^2 + 0.6^2) = 0.6185, (0.6185 - 0.25) / 2 = 0.184 along
  // its normal, so no more than that towards the gap.
  EXPECT_LT(choice.velocity.y(), 0.19);
  for (const double speed : {0.3, 0.4, 0.5}) {
    const Vector2 through(0.0, speed);
    const bool blocked = std::ranges::any_of(planner.lastObstacles(),
                                             [&](const auto& o) { return o.contains(through); });
    EXPECT_TRUE(blocked) << speed;
  }
}

// Penned in by walls on all sides within reach and a neighbour coming head-on that leaves no
// free velocity: the fallback still keeps out of every wall's truncation.
TEST(HrvoPlanner, FallbackKeepsOutOfWalls) {
  DiscState self = at(0.0, 0.0, 0.2);
  const std::vector<WallSegment> walls{{{0.5, -0.5}, {0.5, 0.5}},
                                       {{0.5, 0.5}, {-0.5, 0.5}},
                                       {{-0.5, 0.5}, {-0.5, -0.5}},
                                       {{-0.5, -0.5}, {0.5, -0.5}}};
  // Wrong orientation would leave them out: this box is counter-clockwise around the robot.
  for (const WallSegment& wall : walls) ASSERT_TRUE(facesWall(self, wall));
  DiscState neighbor = at(0.25, 0.0, 0.2);  // overlapping: no velocity is free of everything
  neighbor.v_W = {-0.3, 0.0};
  HrvoPlanner planner;
  const std::vector<NeighborDisc> neighbors{{neighbor, false}};
  const VelocityChoice choice = planner.plan(self, {0.5, 0.0}, 0.5, neighbors, walls);
  for (const VelocityObstacle& obstacle : planner.lastObstacles()) {
    if (!obstacle.is_static) continue;
    EXPECT_LE(obstacle.cut_normal.dot(choice.velocity), obstacle.cut_offset + 1e-6)
        << choice.velocity.transpose();
  }
}

}  // namespace
}  // namespace hrvo
