// SPDX-License-Identifier: Apache-2.0
#include "hrvo/arena/static_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrvo::arena {
namespace {

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear.
int orientation(const Vector2& a, const Vector2& b, const Vector2& c) {
  const double turn = det(b - a, c - a);
  return turn > 0.0 ? 1 : (turn < 0.0 ? -1 : 0);
}

// True when c lies on segment ab, given that the three are collinear.
bool onCollinearSegment(const Vector2& a, const Vector2& b, const Vector2& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

// Closed segments pq and ab share a point.
bool segmentsMeet(const Vector2& p, const Vector2& q, const Vector2& a, const Vector2& b) {
  const int o1 = orientation(p, q, a);
  const int o2 = orientation(p, q, b);
  const int o3 = orientation(a, b, p);
  const int o4 = orientation(a, b, q);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && onCollinearSegment(p, q, a)) || (o2 == 0 && onCollinearSegment(p, q, b)) ||
         (o3 == 0 && onCollinearSegment(a, b, p)) || (o4 == 0 && onCollinearSegment(a, b, q));
}

const Polygon& polygonOf(const StaticMap& map, const PolygonRef& polygon) {
  return polygon.is_arena ? *map.arena : map.obstacles.at(static_cast<std::size_t>(polygon.index));
}

}  // namespace

std::string PolygonRef::name() const {
  return is_arena ? std::string("arena") : "obstacles[" + std::to_string(index) + "]";
}

std::optional<std::string> polygonProblem(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return "has " + std::to_string(n) + " vertices, needs at least 3";
  if (n > kMaxPolygonVertices) {
    return "has " + std::to_string(n) + " vertices, at most " + std::to_string(kMaxPolygonVertices);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!polygon[k].allFinite()) return "vertex " + std::to_string(k) + " is not finite";
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (polygon[k] == polygon[(k + 1) % n]) {
      return "vertices " + std::to_string(k) + " and " + std::to_string((k + 1) % n) + " coincide";
    }
  }
  // Edge k: vertex k to k + 1. Neighbouring edges share a vertex and must meet nowhere else
  // (folding back along each other); others must not meet at all.
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& p = polygon[i];
    const Vector2& q = polygon[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vector2& a = polygon[j];
      const Vector2& b = polygon[(j + 1) % n];
      bool meet = false;
      if (j == i + 1) {
        // Shared vertex q == a: they overlap only if collinear and b folds back onto pq.
        meet = orientation(p, q, b) == 0 && (b - q).dot(p - q) > 0.0;
      } else if (i == 0 && j == n - 1) {
        // Shared vertex p == b.
        meet = orientation(a, p, q) == 0 && (a - p).dot(q - p) > 0.0;
      } else {
        meet = segmentsMeet(p, q, a, b);
      }
      if (meet) return "edges " + std::to_string(i) + " and " + std::to_string(j) + " cross";
    }
  }
  const double area = signedArea(polygon);
  if (area == 0.0) return std::string("has zero area");
  if (area < 0.0) return std::string("is clockwise");
  return std::nullopt;
}

double signedArea(const Polygon& polygon) {
  double twice = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    twice += det(polygon[k], polygon[(k + 1) % polygon.size()]);
  }
  return 0.5 * twice;
}

bool containsPoint(const Polygon& polygon, const Vector2& p) {
  // Even-odd crossings of the ray from p towards +x; the boundary itself counts as inside.
  bool inside = false;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vector2& a = polygon[k];
    const Vector2& b = polygon[(k + 1) % polygon.size()];
    if (orientation(a, b, p) == 0 && onCollinearSegment(a, b, p)) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x > p.x()) inside = !inside;
    }
  }
  return inside;
}

double pointSegmentDistance(const Vector2& p, const Vector2& a, const Vector2& b) {
  const Vector2 along = b - a;
  const double squared = along.squaredNorm();
  const double t = squared > 0.0 ? std::clamp((p - a).dot(along) / squared, 0.0, 1.0) : 0.0;
  return (a + t * along - p).norm();
}

double segmentDistance(const Vector2& p, const Vector2& q, const Vector2& a, const Vector2& b) {
  if (segmentsMeet(p, q, a, b)) return 0.0;
  // Apart, the nearest points include an endpoint of one of them.
  return std::min({pointSegmentDistance(p, a, b), pointSegmentDistance(q, a, b),
                   pointSegmentDistance(a, p, q), pointSegmentDistance(b, p, q)});
}

double boundaryDistance(const Polygon& polygon, const Vector2& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    nearest = std::min(nearest,
                       pointSegmentDistance(p, polygon[k], polygon[(k + 1) % polygon.size()]));
  }
  return nearest;
}

double signedClearance(const StaticMap& map, const PolygonRef& polygon, const Vector2& p) {
  const Polygon& vertices = polygonOf(map, polygon);
  const double distance = boundaryDistance(vertices, p);
  const bool inside = containsPoint(vertices, p);
  const bool free_side = polygon.is_arena ? inside : !inside;
  // On the boundary: 0 either way.
  return free_side || distance == 0.0 ? distance : -distance;
}

double clearance(const StaticMap& map, const Vector2& p) {
  double least = std::numeric_limits<double>::infinity();
  if (map.arena) least = signedClearance(map, {true, 0}, p);
  for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
    least = std::min(least, signedClearance(map, {false, static_cast<int>(k)}, p));
  }
  return least;
}

std::vector<WallSegment> wallSegments(const StaticMap& map) {
  std::vector<WallSegment> walls;
  if (map.arena) {
    const Polygon& arena = *map.arena;
    for (std::size_t k = 0; k < arena.size(); ++k) {
      walls.push_back({arena[k], arena[(k + 1) % arena.size()]});
    }
  }
  for (const Polygon& obstacle : map.obstacles) {
    for (std::size_t k = 0; k < obstacle.size(); ++k) {
      walls.push_back({obstacle[(k + 1) % obstacle.size()], obstacle[k]});
    }
  }
  return walls;
}

}  // namespace hrvo::arena
