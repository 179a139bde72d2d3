// SPDX-License-Identifier: Apache-2.0
#include "hrvo/arena/static_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hrvo::arena {
namespace {

Polygon square(double x0, double y0, double size) {
  return {{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}};
}

TEST(PolygonProblem, AcceptsConvexAndNonConvexCounterClockwise) {
  EXPECT_EQ(polygonProblem(square(0, 0, 1)), std::nullopt);
  // A U opening upwards: non-convex, simple.
  const Polygon u{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(polygonProblem(u), std::nullopt);
  EXPECT_DOUBLE_EQ(signedArea(u), 5.0);  // 3 x 2 less the 1 x 1 notch
}

TEST(PolygonProblem, NamesWhatIsWrong) {
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 0}}), "has 2 vertices, needs at least 3");
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 0}, {1, std::numeric_limits<double>::quiet_NaN()}}),
            "vertex 2 is not finite");
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), "vertices 1 and 2 coincide");
  // A bow tie: edges 0 ((0,0)-(1,1)) and 2 ((1,0)-(0,1)) cross.
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), "edges 0 and 2 cross");
  Polygon clockwise = square(0, 0, 1);
  std::reverse(clockwise.begin(), clockwise.end());
  EXPECT_EQ(polygonProblem(clockwise), "is clockwise");
  // All on one line: the middle edge folds back onto its neighbour.
  EXPECT_EQ(polygonProblem({{0, 0}, {2, 0}, {1, 0}}), "edges 0 and 1 cross");
  // Two squares touching at one corner (a pinch): edges 1 ((1,0)-(1,1)) and 5 ((1,2)-(1,1))
  // meet at (1, 1).
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}),
            "edges 1 and 5 cross");
}

TEST(StaticMapGeometry, ContainsAndDistances) {
  const Polygon box = square(0, 0, 2);
  EXPECT_TRUE(containsPoint(box, {1, 1}));
  EXPECT_TRUE(containsPoint(box, {2, 1}));  // boundary
  EXPECT_FALSE(containsPoint(box, {3, 1}));
  EXPECT_DOUBLE_EQ(boundaryDistance(box, {1, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(boundaryDistance(box, {3, 3}), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(pointSegmentDistance({0, 1}, {-1, 0}, {1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(segmentDistance({0, -1}, {0, 1}, {-1, 0}, {1, 0}), 0.0);   // crossing
  EXPECT_DOUBLE_EQ(segmentDistance({0, 1}, {0, 2}, {-1, 0}, {1, 0}), 1.0);    // T apart
  EXPECT_DOUBLE_EQ(segmentDistance({2, 1}, {3, 1}, {0, 0}, {1, 0}), std::sqrt(2.0));
}

TEST(StaticMapGeometry, SignedClearanceIsNegativeOutsideTheFreeSpace) {
  StaticMap map;
  map.arena = square(-5, -5, 10);
  map.obstacles.push_back(square(0, 0, 1));
  EXPECT_DOUBLE_EQ(signedClearance(map, {true, 0}, {4, 0}), 1.0);
  EXPECT_DOUBLE_EQ(signedClearance(map, {true, 0}, {6, 0}), -1.0);
  EXPECT_DOUBLE_EQ(signedClearance(map, {false, 0}, {0.5, 0.25}), -0.25);
  EXPECT_DOUBLE_EQ(signedClearance(map, {false, 0}, {-1, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(clearance(map, {-1, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(clearance(map, {-4.5, 0.5}), 0.5);  // the arena's wall is nearer
  EXPECT_DOUBLE_EQ(clearance(map, {0.5, 0.5}), -0.5);
  EXPECT_EQ(clearance(StaticMap{}, {0, 0}), std::numeric_limits<double>::infinity());
  EXPECT_EQ((PolygonRef{false, 3}).name(), "obstacles[3]");
  EXPECT_EQ((PolygonRef{true, 0}).name(), "arena");
}

// The free side is on the left of every wall: inside the arena, outside each obstacle.
TEST(StaticMapGeometry, WallsKeepTheFreeSideOnTheLeft) {
  StaticMap map;
  map.arena = square(-5, -5, 10);
  map.obstacles.push_back(square(0, 0, 1));
  const std::vector<WallSegment> walls = wallSegments(map);
  ASSERT_EQ(walls.size(), 8U);
  const Vector2 free_point(-2.0, -2.0);
  for (const WallSegment& wall : walls) {
    const Vector2 middle = 0.5 * (wall.a + wall.b);
    const Vector2 left = middle + 0.01 * perpLeft((wall.b - wall.a).normalized());
    EXPECT_GT(clearance(map, left), 0.0) << wall.a.transpose() << " -> " << wall.b.transpose();
  }
  EXPECT_GT(clearance(map, free_point), 0.0);
}

}  // namespace
}  // namespace hrvo::arena
