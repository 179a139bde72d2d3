// SPDX-License-Identifier: Apache-2.0
#include "hrvo/arena/roadmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hrvo::arena {
namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// The route length from p through its waypoint (which must be a node of the map, or the goal).
double routeLength(Roadmap& roadmap, const Vector2& p, const Vector2& goal) {
  const std::optional<Vector2> next = roadmap.waypoint(p);
  if (!next) return -1.0;
  if (*next == goal) return (goal - p).norm();
  for (std::size_t k = 0; k < roadmap.nodeCount(); ++k) {
    if (roadmap.nodes()[k] == *next) return (*next - p).norm() + roadmap.costToGoal(k);
  }
  ADD_FAILURE() << "waypoint " << next->transpose() << " is not a node";
  return -1.0;
}

// Walks a point from `start` towards successive waypoints in steps of `step` [m]; returns the
// path length when it reaches the goal, -1 if not within max_steps. Asserts the clearance held.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): from the start to the goal, as a route.
double follow(Roadmap& roadmap, const StaticMap& map, Vector2 p, const Vector2& goal, double step,
              int max_steps = 10000) {
  double length = 0.0;
  for (int k = 0; k < max_steps; ++k) {
    if ((goal - p).norm() <= step) return length + (goal - p).norm();
    const std::optional<Vector2> next = roadmap.waypoint(p);
    if (!next) return -1.0;
    const Vector2 move = (*next - p).normalized() * std::min(step, (*next - p).norm());
    p += move;
    length += move.norm();
    EXPECT_GE(clearance(map, p), roadmap.clearance() * (1.0 - 1e-6)) << "at " << p.transpose();
  }
  return -1.0;
}

TEST(Roadmap, OpenArenaHeadsStraightForTheGoal) {
  StaticMap map;
  map.arena = box(-5, -5, 5, 5);  // convex: no corner wraps the free space
  Roadmap roadmap(map, 0.2);
  EXPECT_EQ(roadmap.nodeCount(), 0U);
  EXPECT_EQ(roadmap.waypoint({0, 0}), std::nullopt);  // no goal yet
  roadmap.setGoal({3, 4});
  EXPECT_EQ(roadmap.waypoint({0, 0}), Vector2(3, 4));
}

// Around the square [-0.5, 0.5]^2 with clearance 0.2 from (-2, 0) to (2, 0). The shortest path of
// the grown square: tangent from (-2, 0) to the circle of radius 0.2 about (-0.5, 0.5), of length
// sqrt(2.5 - 0.04) = 1.56844, at atan(0.5 / 1.5) + asin(0.2 / sqrt(2.5)) = 25.70 degrees; the arc
// of 25.70 degrees (0.08972) to the top; 1 along the top; the same mirrored: 4.31631 in all. The
// nodes' polygonal arcs are a little longer, by under 1 %.
TEST(Roadmap, GoesRoundAnObstacleNearlyAsShortAsTheTrueShortestPath) {
  StaticMap map;
  map.obstacles.push_back(box(-0.5, -0.5, 0.5, 0.5));
  Roadmap roadmap(map, 0.2);
  EXPECT_EQ(roadmap.nodeCount(), 12U);  // 3 per corner (90 degrees in steps of 45)
  roadmap.setGoal({2, 0});
  const double angle = std::atan(0.5 / 1.5) + std::asin(0.2 / std::sqrt(2.5));
  const double shortest = 2.0 * (std::sqrt(2.5 - 0.04) + 0.2 * angle) + 1.0;
  EXPECT_NEAR(shortest, 4.31631, 1e-5);
  const double length = routeLength(roadmap, {-2, 0}, {2, 0});
  EXPECT_GE(length, shortest - 1e-9);
  EXPECT_LE(length, shortest * 1.01);
  ASSERT_TRUE(roadmap.routeLength({-2, 0}).has_value());
  EXPECT_NEAR(*roadmap.routeLength({-2, 0}), length, 1e-9);
  EXPECT_NEAR(*roadmap.routeLength({-2, 3}), std::hypot(4.0, 3.0), 1e-12);  // in sight
  const double walked = follow(roadmap, map, {-2, 0}, {2, 0}, 0.01);
  EXPECT_GE(walked, shortest - 1e-6);
  EXPECT_LE(walked, shortest * 1.01);
}

// A robot inside a U whose open side faces away from its goal: straight at the goal it would
// stay stuck at the U's base; the route leads out of the opening and round.
TEST(Roadmap, LeadsOutOfAUTrap) {
  StaticMap map;
  // The U opens upwards (+y); its base is the bar y in [-1.2, -1]. Counter-clockwise.
  map.obstacles.push_back({{-1.2, -1.2}, {1.2, -1.2}, {1.2, 1.0}, {1.0, 1.0}, {1.0, -1.0},
                           {-1.0, -1.0}, {-1.0, 1.0}, {-1.2, 1.0}});
  ASSERT_EQ(polygonProblem(map.obstacles[0]), std::nullopt);
  map.arena = box(-4, -4, 4, 4);
  Roadmap roadmap(map, 0.2);
  const Vector2 start(0.0, -0.5);
  const Vector2 goal(0.0, -2.5);
  roadmap.setGoal(goal);
  const std::optional<Vector2> first = roadmap.waypoint(start);
  ASSERT_TRUE(first.has_value());
  EXPECT_GT(first->y(), 0.9) << first->transpose();  // up, out of the opening
  // Out (about 1.5 up), round a side (1.1 across, 3.5 down, 1.1 across) at least.
  const double walked = follow(roadmap, map, start, goal, 0.01);
  EXPECT_GT(walked, 6.0);
  EXPECT_LT(walked, 8.5);
}

// Two blocks 0.3 apart: too narrow for clearance 0.2 (needs 0.4), so the route goes round;
// 0.6 apart it passes between them.
TEST(Roadmap, PassesOnlyGapsWideEnough) {
  for (const double gap : {0.3, 0.6}) {
    StaticMap map;
    map.obstacles.push_back(box(-2.0, -0.5, -0.5 * gap, 0.5));
    map.obstacles.push_back(box(0.5 * gap, -0.5, 2.0, 0.5));
    Roadmap roadmap(map, 0.2);
    roadmap.setGoal({0.0, 2.0});
    const double walked = follow(roadmap, map, {0.0, -2.0}, {0.0, 2.0}, 0.01);
    if (gap < 0.4) {
      // Round a block's end x = -2 or 2 (beyond 2.2 with the clearance): twice the distance
      // from (0, -2) to (2.2, -0.5), sqrt(2.2^2 + 1.5^2) = 2.66, plus 1 up: 6.3 at least.
      EXPECT_GT(walked, 6.0) << "gap " << gap;
    } else {
      EXPECT_NEAR(walked, 4.0, 1e-6) << "gap " << gap;
    }
  }
}

TEST(Roadmap, NoRouteToAGoalWalledOff) {
  StaticMap map;
  map.arena = box(-5, -5, 5, 5);
  map.obstacles.push_back(box(-0.1, -6, 0.1, 6));  // splits the arena in two
  Roadmap roadmap(map, 0.2);
  roadmap.setGoal({3, 0});
  EXPECT_EQ(roadmap.waypoint({-3, 0}), std::nullopt);
  EXPECT_EQ(roadmap.waypoint({2, 1}), Vector2(3, 0));
  roadmap.setGoal({0, 0});  // inside the obstacle
  EXPECT_EQ(roadmap.waypoint({2, 1}), std::nullopt);
}

// Straight behind a square both ways round are equally long: a small sideways step that makes
// the other way a little shorter does not switch to it.
TEST(Roadmap, KeepsItsWayRoundWhenRoutesNearlyTie) {
  StaticMap map;
  map.obstacles.push_back(box(-0.5, -0.5, 0.5, 0.5));
  Roadmap roadmap(map, 0.2);
  roadmap.setGoal({2, 0});
  const std::optional<Vector2> first = roadmap.waypoint({-2, 0.001});
  ASSERT_TRUE(first.has_value());
  ASSERT_GT(first->y(), 0.0);
  const std::optional<Vector2> next = roadmap.waypoint({-1.99, -0.01});
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(*next, *first);
  // Far to the other side the other way is much shorter: it switches.
  const std::optional<Vector2> far = roadmap.waypoint({-1.0, -0.9});
  ASSERT_TRUE(far.has_value());
  EXPECT_LT(far->y(), 0.0);
}

}  // namespace
}  // namespace hrvo::arena
