// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/velocity_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "hrvo/hrvo/planner.h"

namespace hrvo {
namespace {

const double kCos30 = std::sqrt(3.0) / 2.0;

// A cone with apex at the origin around +x with half-angle 30 degrees.
VelocityObstacle coneAlongX(const Vector2& apex = Vector2::Zero()) {
  VelocityObstacle cone;
  cone.apex = apex;
  cone.left = {kCos30, 0.5};
  cone.right = {kCos30, -0.5};
  cone.relative_position = {2.0, 0.0};
  cone.combined_radius = 1.0;
  return cone;
}

TEST(VelocitySolver, FreePreferredVelocityIsKept) {
  VelocitySolver solver;
  const std::vector<VelocityObstacle> obstacles{coneAlongX()};
  const auto choice = solver.solve(obstacles, {0.0, 1.0}, 2.0);
  EXPECT_TRUE(choice.feasible);
  EXPECT_EQ(choice.velocity, Vector2(0.0, 1.0));
}

// v_pref = (1, 0.1) is inside. Distance to the left side: |det(l, v)| = |c 0.1 - 0.5| = 0.41340,
// to the right side: c 0.1 + 0.5 = 0.58660, so the answer is the projection on the left side:
// (v . l) l = (c + 0.05) l.
TEST(VelocitySolver, InsideOneConeProjectsOnNearestSide) {
  VelocitySolver solver;
  const std::vector<VelocityObstacle> obstacles{coneAlongX()};
  const auto choice = solver.solve(obstacles, {1.0, 0.1}, 2.0);
  ASSERT_TRUE(choice.feasible);
  const Vector2 expected = (kCos30 + 0.05) * Vector2(kCos30, 0.5);
  EXPECT_NEAR(choice.velocity.x(), expected.x(), 1e-12);
  EXPECT_NEAR(choice.velocity.y(), expected.y(), 1e-12);
}

TEST(VelocitySolver, PreferredVelocityBeyondMaxSpeedIsScaledOnTheCircle) {
  VelocitySolver solver;
  const auto choice = solver.solve({}, {3.0, 4.0}, 1.0);
  EXPECT_TRUE(choice.feasible);
  EXPECT_NEAR(choice.velocity.x(), 0.6, 1e-12);
  EXPECT_NEAR(choice.velocity.y(), 0.8, 1e-12);
}

// Two cones whose union hides every projection: the cone along +x and its copy turned by +50
// degrees overlap, so v_pref = (1, 0.35) between them leaves only the far sides (and their
// crossings) free. The best velocity lies on the boundary of the union and is closer than any
// other free grid point.
TEST(VelocitySolver, UnionOfConesIsAvoidedAtItsNearestPoint) {
  VelocitySolver solver;
  VelocityObstacle turned = coneAlongX();
  const double angle = 50.0 * M_PI / 180.0;
  const Eigen::Rotation2Dd rotation(angle);
  turned.left = rotation * turned.left;
  turned.right = rotation * turned.right;
  const std::vector<VelocityObstacle> obstacles{coneAlongX(), turned};
  const Vector2 v_pref(1.0, 0.35);
  const auto choice = solver.solve(obstacles, v_pref, 2.0);
  ASSERT_TRUE(choice.feasible);
  for (const auto& obstacle : obstacles) EXPECT_FALSE(obstacle.contains(choice.velocity, 1e-9));
  const double best = (choice.velocity - v_pref).norm();
  for (double x = -2.0; x <= 2.0; x += 0.01) {
    for (double y = -2.0; y <= 2.0; y += 0.01) {
      const Vector2 v(x, y);
      if (v.norm() > 2.0) continue;
      if (obstacles[0].contains(v, 1e-6) || obstacles[1].contains(v, 1e-6)) continue;
      ASSERT_GE((v - v_pref).norm(), best - 1e-9) << v.transpose();
    }
  }
}

// Four cones around the agent, apexes pushed out, cover the whole max-speed disc.
std::vector<VelocityObstacle> surrounded() {
  std::vector<VelocityObstacle> obstacles;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Rotation2Dd rotation(k * M_PI / 2.0);
    VelocityObstacle cone;
    const Vector2 direction = rotation * Vector2(1.0, 0.0);
    cone.apex = -0.5 * direction;  // behind the agent: covers the origin too
    cone.left = rotation * Vector2(std::cos(0.9), std::sin(0.9));
    cone.right = rotation * Vector2(std::cos(0.9), -std::sin(0.9));
    cone.relative_position = 0.5 * direction;
    cone.combined_radius = 0.45;
    cone.neighbor_velocity = -0.2 * direction;  // all approaching
    obstacles.push_back(cone);
  }
  return obstacles;
}

TEST(VelocitySolver, NoFreeVelocityFallsBackWithinMaxSpeed) {
  VelocitySolver solver;
  const auto obstacles = surrounded();
  const auto choice = solver.solve(obstacles, {0.3, 0.0}, 0.5);
  EXPECT_FALSE(choice.feasible);
  EXPECT_TRUE(choice.velocity.allFinite());
  EXPECT_LE(choice.velocity.norm(), 0.5 + 1e-9);
}

TEST(VelocitySolver, FallbackKeepsToItsSpeedLimit) {
  VelocitySolver solver;
  const auto obstacles = surrounded();
  const auto limited = solver.solve(obstacles, {0.3, 0.0}, 0.5, 0.1);
  EXPECT_FALSE(limited.feasible);
  EXPECT_LE(limited.velocity.norm(), 0.1 + 1e-9);
  // A free velocity is not limited.
  EXPECT_EQ(solver.solve({}, {0.3, 0.0}, 0.5, 0.1).velocity, Vector2(0.3, 0.0));
}

// Overlapping a neighbour straight ahead that comes closer: the fallback must not drive into it,
// even though the goal is straight ahead.
TEST(VelocitySolver, FallbackDoesNotApproachAnOverlappedNeighbour) {
  auto obstacles = surrounded();
  obstacles[0].relative_position = {0.3, 0.0};  // now overlapping (combined radius 0.45)
  VelocitySolver solver;
  const auto choice = solver.solve(obstacles, {0.5, 0.0}, 0.5);
  ASSERT_FALSE(choice.feasible);
  const Vector2 relative = choice.velocity - obstacles[0].neighbor_velocity;
  EXPECT_LE(relative.x(), 1e-9) << choice.velocity.transpose();
}

// Exactly symmetric head-on robots pick mirror-image velocities: both veer to their own right.
TEST(HrvoPlanner, HeadOnRobotsPassOnTheSameSide) {
  DiscState a;
  a.p_W = {-2.0, 0.0};
  a.v_W = {0.25, 0.0};
  a.radius = 0.17;
  DiscState b = a;
  b.p_W = {2.0, 0.0};
  b.v_W = {-0.25, 0.0};
  HrvoPlanner planner_a, planner_b;
  const std::vector<NeighborDisc> sees_b{{b, true}};
  const std::vector<NeighborDisc> sees_a{{a, true}};
  const auto choice_a = planner_a.plan(a, {0.25, 0.0}, 0.5, sees_b);
  const auto choice_b = planner_b.plan(b, {-0.25, 0.0}, 0.5, sees_a);
  ASSERT_TRUE(choice_a.feasible);
  ASSERT_TRUE(choice_b.feasible);
  EXPECT_LT(choice_a.velocity.y(), 0.0);  // A heads +x, its right is -y
  EXPECT_GT(choice_b.velocity.y(), 0.0);  // B heads -x, its right is +y
  EXPECT_NEAR(choice_a.velocity.x(), -choice_b.velocity.x(), 1e-12);
  EXPECT_NEAR(choice_a.velocity.y(), -choice_b.velocity.y(), 1e-12);
}

// Boxed in by eight robots closing in: with no free velocity the robot moves at most
// safety_margin / (2 response_time), so two in the fallback close by at most the margin within
// their response time.
TEST(HrvoPlanner, WithoutAFreeVelocityTheRobotMovesHalfItsMarginPerResponseTime) {
  DiscState self;
  self.radius = 0.17;
  self.v_W = {0.25, 0.0};
  std::vector<NeighborDisc> ring;
  for (int k = 0; k < 8; ++k) {
    const double angle = 2.0 * M_PI * k / 8.0;
    const Vector2 direction(std::cos(angle), std::sin(angle));
    // Closing in while the crowd drifts along +x, where the robot wants to go.
    const Vector2 velocity = Vector2(0.3, 0.0) - 0.1 * direction;
    ring.push_back({{0.6 * direction, velocity, 0.17, 0.0, 0.0}, true});
  }
  PlannerOptions options;
  options.obstacle.safety_margin = 0.08;
  options.response_time = 0.3;
  HrvoPlanner planner(options);
  const auto choice = planner.plan(self, {0.25, 0.0}, 0.5, ring);
  ASSERT_FALSE(choice.feasible);
  EXPECT_LE(choice.velocity.norm(), 0.5 * 0.08 / 0.3 + 1e-9);
  // The limit is what holds it: on the same obstacles without one the fallback goes faster.
  VelocitySolver unlimited;
  EXPECT_GT(unlimited.solve(planner.lastObstacles(), {0.25, 0.0}, 0.5).velocity.norm(),
            0.5 * 0.08 / 0.3 + 1e-3);
  // Twice the response time (a time step twice as long): half the speed again.
  planner.setResponseTime(0.6);
  EXPECT_LE(planner.plan(self, {0.25, 0.0}, 0.5, ring).velocity.norm(), 0.5 * 0.08 / 0.6 + 1e-9);
}

TEST(HrvoPlanner, NonCooperativeNeighbourGetsPlainVo) {
  EXPECT_EQ(obstacleKindFor(AvoidanceMode::kHrvo, false), ObstacleKind::kVo);
  EXPECT_EQ(obstacleKindFor(AvoidanceMode::kRvo, false), ObstacleKind::kVo);
  EXPECT_EQ(obstacleKindFor(AvoidanceMode::kHrvo, true), ObstacleKind::kHrvo);
  EXPECT_EQ(obstacleKindFor(AvoidanceMode::kRvo, true), ObstacleKind::kRvo);
  EXPECT_EQ(obstacleKindFor(AvoidanceMode::kVo, true), ObstacleKind::kVo);
}

TEST(PreferredVelocity, SlowsDownNotToOvershoot) {
  const Vector2 far = preferredVelocity({0.0, 0.0}, {3.0, 4.0}, 0.25, 0.1);
  EXPECT_NEAR(far.norm(), 0.25, 1e-12);
  EXPECT_NEAR(far.x(), 0.15, 1e-12);
  const Vector2 near = preferredVelocity({0.0, 0.0}, {0.01, 0.0}, 0.25, 0.1);
  EXPECT_NEAR(near.x(), 0.1, 1e-12);  // reaches the goal in one cycle
  EXPECT_EQ(preferredVelocity({1.0, 1.0}, {1.0, 1.0}, 0.25, 0.1), Vector2::Zero());
}

}  // namespace
}  // namespace hrvo
