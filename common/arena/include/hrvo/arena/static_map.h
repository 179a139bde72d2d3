// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hrvo/hrvo/vector2.h"
#include "hrvo/hrvo/velocity_obstacle.h"

namespace hrvo::arena {

/// A simple polygon in the floor frame W [m], vertices counter-clockwise, not repeated at the end.
using Polygon = std::vector<Vector2>;

/// The static part of a scene: a room the robots stay inside and obstacles they keep out of.
struct StaticMap {
  std::optional<Polygon> arena;    ///< the room's walls; absent: the open plane
  std::vector<Polygon> obstacles;  ///< tables, pillars, wall pieces; convex or not

  [[nodiscard]] bool empty() const { return !arena && obstacles.empty(); }
};

/// Vertices a polygon may have at most (the simple-polygon check is quadratic in them).
inline constexpr std::size_t kMaxPolygonVertices = 1000;

/// What keeps `polygon` from being a simple counter-clockwise polygon, if anything: "has N
/// vertices, needs at least 3", "has N vertices, at most 1000", "vertex K is not finite",
/// "vertices K and K+1 coincide", "edges K and M cross" (or touch), "is clockwise" (or "has zero
/// area"). Vertices and edges count from 0, edge K runs from vertex K to vertex K+1.
std::optional<std::string> polygonProblem(const Polygon& polygon);

/// [m^2] Signed area: positive for counter-clockwise vertices.
double signedArea(const Polygon& polygon);

/// True when p is inside the polygon or on its boundary.
bool containsPoint(const Polygon& polygon, const Vector2& p);

/// [m] Distance from p to the polygon's boundary (>= 0).
double boundaryDistance(const Polygon& polygon, const Vector2& p);

/// [m] Distance from p to segment ab.
double pointSegmentDistance(const Vector2& p, const Vector2& a, const Vector2& b);

/// [m] Distance between segments pq and ab: 0 when they cross or touch.
double segmentDistance(const Vector2& p, const Vector2& q, const Vector2& a, const Vector2& b);

/// Which polygon of a map: the arena or obstacle `index`.
struct PolygonRef {
  bool is_arena = false;
  int index = 0;  ///< into StaticMap::obstacles when not the arena
  /// "arena" or "obstacles[i]", as in the scenario file.
  [[nodiscard]] std::string name() const;
};

/// [m] Signed clearance of p from one polygon of the map: the distance to its boundary, positive
/// on the free side (inside the arena, outside an obstacle), negative beyond it.
double signedClearance(const StaticMap& map, const PolygonRef& polygon, const Vector2& p);

/// [m] The least signed clearance of p over the whole map (+infinity for an empty map): how far a
/// disc centred at p may grow before it touches a wall, negative when p is not in free space.
double clearance(const StaticMap& map, const Vector2& p);

/// Every edge of the map with the free side on its left, for the planner (makeWallObstacle): the
/// arena's edges in their counter-clockwise order, each obstacle's edges reversed.
std::vector<WallSegment> wallSegments(const StaticMap& map);

}  // namespace hrvo::arena
