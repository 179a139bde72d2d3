// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/planner.h"

#include <algorithm>

namespace hrvo {

std::optional<AvoidanceMode> parseAvoidanceMode(std::string_view name) {
  for (std::size_t i = 0; i < kAvoidanceModeNames.size(); ++i) {
    if (name == kAvoidanceModeNames[i]) return static_cast<AvoidanceMode>(i);
  }
  return std::nullopt;
}

std::string_view avoidanceModeName(AvoidanceMode mode) {
  return kAvoidanceModeNames.at(static_cast<std::size_t>(mode));
}

ObstacleKind obstacleKindFor(AvoidanceMode mode, bool neighbor_cooperative) {
  if (!neighbor_cooperative) return ObstacleKind::kVo;
  switch (mode) {
    case AvoidanceMode::kHrvo:
      return ObstacleKind::kHrvo;
    case AvoidanceMode::kRvo:
      return ObstacleKind::kRvo;
    case AvoidanceMode::kVo:
      return ObstacleKind::kVo;
  }
  return ObstacleKind::kHrvo;
}

VelocityChoice HrvoPlanner::plan(const DiscState& self, const Vector2& v_pref, double max_speed,
                                 std::span<const NeighborDisc> neighbors,
                                 std::span<const WallSegment> walls) {
  obstacles_.clear();
  const double lead = std::max(options_.response_time, 0.0);
  DiscState ahead = self;
  ahead.p_W += lead * self.v_W;
  for (const NeighborDisc& neighbor : neighbors) {
    DiscState other = neighbor.state;
    other.p_W += lead * other.v_W;
    obstacles_.push_back(makeVelocityObstacle(
        ahead, other, obstacleKindFor(options_.mode, neighbor.cooperative), options_.obstacle));
  }
  for (const WallSegment& wall : walls) {
    // Seen from behind now and at the prediction: hidden by the walls in front.
    if (!facesWall(self, wall) && !facesWall(ahead, wall)) continue;
    const VelocityObstacle obstacle =
        makeWallObstacle(ahead, wall, options_.wall_time_horizon, options_.obstacle);
    // Truncated beyond max speed: no admissible velocity reaches it within the horizon.
    if (obstacle.cut_offset >= max_speed) continue;
    obstacles_.push_back(obstacle);
  }
  // Should no velocity avoid every neighbour, the fallback trades one constraint against another,
  // and what it gets wrong grows with the way covered before the next plans correct it: two
  // robots in the fallback close within their response time by no more than the safety margin
  // (the room kept for what the model leaves out), each taking half. Slower, the longer the step.
  const double margin = options_.obstacle.safety_margin;
  const double fallback_speed = margin > 0.0 && lead > 0.0 ? 0.5 * margin / lead : max_speed;
  return solver_.solve(obstacles_, v_pref, max_speed, fallback_speed);
}

Vector2 preferredVelocity(const Vector2& p_W, const Vector2& goal_W, double pref_speed,
                          double time_step) {
  const Vector2 to_goal = goal_W - p_W;
  const double distance = to_goal.norm();
  if (distance <= 0.0) return Vector2::Zero();
  const double speed = std::min(pref_speed, time_step > 0.0 ? distance / time_step : pref_speed);
  return to_goal * (speed / distance);
}

}  // namespace hrvo
