// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "hrvo/arena/static_map.h"
#include "hrvo/hrvo/vector2.h"
#include "hrvo/hrvo/velocity_obstacle.h"

namespace hrvo::arena {

/// Shortest routes through a static map for a disc that keeps `clearance` [m] from every wall:
/// the robot's preferred velocity heads for the next corner of its route instead of straight at
/// its goal, so that velocity obstacles, which only look a horizon ahead, do not leave it stuck
/// behind a concave obstacle (a U-shaped wall between it and its goal).
///
/// The method: a visibility graph of the map grown by the clearance. Around each corner that the
/// free space wraps (a convex corner of an obstacle, a reflex corner of the arena) nodes stand on
/// an arc at the clearance, spaced so that the chords between them keep the clearance too; nodes
/// nearer than the clearance to any wall are dropped (a gap narrower than twice the clearance has
/// none, and no edge passes it). Two points see each other when the segment between them keeps
/// the clearance from every wall. setGoal runs Dijkstra from the goal once; waypoint(p) then
/// takes, of the nodes p sees, the one with the shortest |p - node| + route from it, or the goal
/// itself when p sees it, and looks along that route for the furthest node still in sight (so
/// that a robot at or past a node heads on rather than back).
///
/// What it guarantees: where the grown free space connects p and the goal through segments
/// between such nodes, waypoint(p) leads along a route whose every leg keeps the clearance, and
/// following waypoints strictly shortens the remaining route (so there are no local minima in the
/// static map). What it does not: routes are static and ignore other robots (two robots meeting
/// in a corridor one wide can still block each other; the velocity obstacles keep them apart, not
/// moving); a passage that only an arc hugging a corner more tightly than the node spacing would
/// fit through can be missed (the route then reports none); a robot squeezed nearer than the
/// clearance to a wall sees with its own smaller clearance for the first leg only.
class Roadmap {
 public:
  /// @param map the static map (validated polygons)
  /// @param clearance [m] the robot radius plus margin, > 0
  Roadmap(const StaticMap& map, double clearance);

  /// Routes to `goal_W` from now on (Dijkstra over the graph: O(nodes^2)).
  void setGoal(const Vector2& goal_W);

  /// Where a robot at p_W should head: the goal if it sees it, else the first node of its
  /// shortest route. None without a goal, when p_W is not in free space, or when no route from
  /// p_W reaches the goal. Keeps the previous node while its route is no more than kSwitchMargin
  /// longer than the best, so that near-equal routes (either way round an obstacle) do not
  /// alternate.
  std::optional<Vector2> waypoint(const Vector2& p_W);

  /// [m] Length of the shortest route from p_W to the goal (the straight distance when it sees
  /// the goal); none where waypoint(p_W) has none. Does not change the kept waypoint.
  [[nodiscard]] std::optional<double> routeLength(const Vector2& p_W) const;

  /// [m] How much longer a route through the previous waypoint may be and still be kept.
  static constexpr double kSwitchMargin = 0.1;

  [[nodiscard]] std::size_t nodeCount() const { return nodes_.size(); }
  [[nodiscard]] std::span<const Vector2> nodes() const { return nodes_; }
  /// [m] Route length from node k to the goal (infinite when none), after setGoal.
  [[nodiscard]] double costToGoal(std::size_t node) const { return cost_.at(node); }
  [[nodiscard]] double clearance() const { return clearance_; }

 private:
  struct Edge {
    std::size_t to;
    double length;
  };
  // [m] The clearance the leg that leaves p_W must keep; none without a goal in free space or
  // with p_W outside it (then no route starts there).
  [[nodiscard]] std::optional<double> firstLeg(const Vector2& p_W) const;
  // True when the segment from -> to keeps `required` [m] from every wall.
  [[nodiscard]] bool clearPath(const Vector2& from, const Vector2& to, double required) const;
  void addCornerNodes(const Polygon& chain);
  // The last node in sight of p_W along the route from `node` (at most kMaxLookAhead on).
  [[nodiscard]] std::size_t furthestInSight(const Vector2& p_W, std::size_t node,
                                            double required) const;

  static constexpr std::size_t kToGoal = static_cast<std::size_t>(-1);
  static constexpr int kMaxLookAhead = 3;

  StaticMap map_;
  double clearance_;
  std::vector<WallSegment> walls_;
  std::vector<Vector2> nodes_;
  std::vector<std::vector<Edge>> edges_;
  std::optional<Vector2> goal_;
  double goal_clearance_ = 0.0;
  std::vector<double> cost_;
  std::vector<std::size_t> next_;  // the next node of each node's route, kToGoal: the goal
  std::vector<std::size_t> order_;  // scratch of waypoint()
  std::optional<std::size_t> last_node_;
};

}  // namespace hrvo::arena
