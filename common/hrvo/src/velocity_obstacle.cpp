// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/velocity_obstacle.h"

#include <algorithm>
#include <cmath>

namespace hrvo {
namespace {

// Below this sine of the cone's opening the two sides are treated as parallel.
constexpr double kParallelSine = 1e-9;

// A side of a cone as a line: a point on it and its unit direction (pointing away from the apex).
struct SideLine {
  Vector2 point = Vector2::Zero();
  Vector2 direction = Vector2::UnitX();
};

// Left side moved outwards by `offset`: the interior is to the right of the left side.
SideLine pushLeft(const Vector2& apex, const Vector2& left, double offset) {
  return {apex + offset * perpLeft(left), left};
}

// Right side moved outwards by `offset`: the interior is to the left of the right side.
SideLine pushRight(const Vector2& apex, const Vector2& right, double offset) {
  return {apex + offset * perpRight(right), right};
}

// Apex of the cone bounded by two side lines: their intersection. The opening angle is below pi,
// so det(right, left) = sin(opening) > 0.
Vector2 intersectSides(const SideLine& left, const SideLine& right) {
  const double opening_sine = det(right.direction, left.direction);
  // s solves left.point + s * left.direction = right.point + t * right.direction.
  const double s = det(right.direction, right.point - left.point) / opening_sine;
  return left.point + s * left.direction;
}

VelocityObstacle makeOverlapHalfPlane(const Vector2& base_apex, const Vector2& direction_to_b,
                                      double penetration, const ObstacleOptions& options,
                                      const Vector2& relative_position, double combined_radius) {
  const double recovery_time = std::max(options.overlap_recovery_time, 1e-3);
  const double separation_speed =
      std::clamp(penetration / recovery_time, 0.0, std::max(options.max_separation_speed, 0.0));
  VelocityObstacle obstacle;
  obstacle.apex = base_apex - separation_speed * direction_to_b;
  obstacle.left = perpLeft(direction_to_b);
  obstacle.right = perpRight(direction_to_b);
  obstacle.relative_position = relative_position;
  obstacle.combined_radius = combined_radius;
  return obstacle;
}

// The two directions from the origin tangent to a disc.
struct Tangents {
  Vector2 left;   // counter-clockwise
  Vector2 right;
};

// Tangents to the disc D(centre, radius), |centre| > radius.
Tangents tangentsTo(const Vector2& centre, double radius) {
  const double distance = centre.norm();
  const Vector2 along = centre / distance;
  const double sin_alpha = radius / distance;
  const double cos_alpha = std::sqrt(std::max(0.0, 1.0 - sin_alpha * sin_alpha));
  return {cos_alpha * along + sin_alpha * perpLeft(along),
          cos_alpha * along + sin_alpha * perpRight(along)};
}

}  // namespace

VelocityObstacle makeVelocityObstacle(const DiscState& a, const DiscState& b, ObstacleKind kind,
                                      const ObstacleOptions& options) {
  const Vector2 p_AB = b.p_W - a.p_W;
  const double distance = p_AB.norm();
  // Section IV-C: radii grow by the position uncertainty of both robots.
  const double combined_radius =
      a.radius + b.radius + a.position_sigma + b.position_sigma + std::max(options.safety_margin, 0.0);
  const Vector2 vo_apex = b.v_W;
  const Vector2 rvo_apex = 0.5 * (a.v_W + b.v_W);
  const Vector2& base_apex = kind == ObstacleKind::kVo ? vo_apex : rvo_apex;
  // Section IV-C: VO* sides move out by sigma(V_B), RVO* sides by the mean of both sigmas.
  const double vo_offset = b.velocity_sigma;
  const double rvo_offset = 0.5 * (a.velocity_sigma + b.velocity_sigma);

  if (!(distance > combined_radius)) {
    // Already overlapping (or exactly coincident): push apart along the line of centres, as fast
    // as the bodies (radii and margin) overlap; an overlap of the uncertainty alone (a neighbour
    // unseen for a while: it is probably not here) only forbids approaching it.
    const Vector2 direction_to_b = distance > 0.0 ? Vector2(p_AB / distance) : Vector2::UnitX();
    const double bodies = a.radius + b.radius + std::max(options.safety_margin, 0.0);
    // Its one side moves out by the velocity uncertainty, as a cone's sides do (IV-C).
    const double offset = kind == ObstacleKind::kVo ? vo_offset : rvo_offset;
    VelocityObstacle obstacle =
        makeOverlapHalfPlane(base_apex - offset * direction_to_b, direction_to_b,
                             std::max(bodies - distance, 0.0), options, p_AB, combined_radius);
    obstacle.agent_velocity = a.v_W;
    obstacle.neighbor_velocity = b.v_W;
    obstacle.responsibility = kind == ObstacleKind::kVo ? 1.0 : 0.5;
    return obstacle;
  }

  // Section III: the sides are tangent to D(p_B - p_A, r_A + r_B), at +-alpha from the centreline.
  const Vector2 centre = p_AB / distance;
  const double sin_alpha = combined_radius / distance;
  const double cos_alpha = std::sqrt(std::max(0.0, 1.0 - sin_alpha * sin_alpha));
  const Vector2 left(cos_alpha * centre.x() - sin_alpha * centre.y(),
                     sin_alpha * centre.x() + cos_alpha * centre.y());
  const Vector2 right(cos_alpha * centre.x() + sin_alpha * centre.y(),
                      -sin_alpha * centre.x() + cos_alpha * centre.y());

  SideLine left_side;
  SideLine right_side;
  switch (kind) {
    case ObstacleKind::kVo:
      left_side = pushLeft(vo_apex, left, vo_offset);
      right_side = pushRight(vo_apex, right, vo_offset);
      break;
    case ObstacleKind::kRvo:
      left_side = pushLeft(rvo_apex, left, rvo_offset);
      right_side = pushRight(rvo_apex, right, rvo_offset);
      break;
    case ObstacleKind::kHrvo: {
      // v_A right of (or on) the RVO centreline: keep the RVO's right side, take the VO's left.
      const bool a_is_right = det(p_AB, a.v_W - b.v_W) <= 0.0;
      if (a_is_right) {
        left_side = pushLeft(vo_apex, left, vo_offset);
        right_side = pushRight(rvo_apex, right, rvo_offset);
      } else {
        left_side = pushLeft(rvo_apex, left, rvo_offset);
        right_side = pushRight(vo_apex, right, vo_offset);
      }
      break;
    }
  }

  VelocityObstacle obstacle;
  obstacle.left = left;
  obstacle.right = right;
  obstacle.relative_position = p_AB;
  obstacle.agent_velocity = a.v_W;
  obstacle.neighbor_velocity = b.v_W;
  obstacle.combined_radius = combined_radius;
  obstacle.responsibility = kind == ObstacleKind::kVo ? 1.0 : 0.5;
  if (det(right, left) > kParallelSine) {
    obstacle.apex = intersectSides(left_side, right_side);
  } else {
    // Sides (almost) parallel: just touching, the cone is a half-plane; its boundary is the
    // RVO's (or VO's) pushed side.
    obstacle.apex = right_side.point;
  }
  if (options.time_horizon > 0.0) {
    // Truncated where the gap closes only after the horizon, the agent's share of it.
    const double share = kind == ObstacleKind::kVo ? 1.0 : 0.5;
    const double offset = kind == ObstacleKind::kVo ? vo_offset : rvo_offset;
    obstacle.cut_normal = centre;
    obstacle.cut_offset = centre.dot(base_apex) +
                          share * (distance - combined_radius) / options.time_horizon - offset;
  }
  return obstacle;
}

bool facesWall(const DiscState& self, const WallSegment& wall) {
  return det(wall.b - wall.a, self.p_W - wall.a) >= 0.0;
}

VelocityObstacle makeWallObstacle(const DiscState& self, const WallSegment& wall,
                                  double time_horizon, const ObstacleOptions& options) {
  const double margin = std::max(options.safety_margin, 0.0);
  const double reach = self.radius + self.position_sigma + margin;
  const Vector2 a = wall.a - self.p_W;
  const Vector2 b = wall.b - self.p_W;
  const Vector2 along = b - a;
  const double length_squared = along.squaredNorm();
  const double t = length_squared > 0.0 ? std::clamp(-a.dot(along) / length_squared, 0.0, 1.0)
                                        : 0.0;
  const Vector2 nearest = a + t * along;
  const double distance = nearest.norm();

  VelocityObstacle obstacle;
  obstacle.is_static = true;
  obstacle.relative_position = nearest;
  obstacle.agent_velocity = self.v_W;
  obstacle.combined_radius = reach;
  if (!(distance > reach)) {
    // Touching the capsule already: only moving away from its nearest point is free, at the
    // separation speed of the bodies' overlap. On the segment itself, away is to its free side.
    Vector2 towards = Vector2::UnitX();
    if (distance > 0.0) {
      towards = nearest / distance;
    } else if (length_squared > 0.0) {
      towards = perpRight(along) / std::sqrt(length_squared);
    }
    const double bodies = self.radius + margin;
    const double recovery_time = std::max(options.overlap_recovery_time, 1e-3);
    const double separation_speed =
        std::clamp(std::max(bodies - distance, 0.0) / recovery_time, 0.0,
                   std::max(options.max_separation_speed, 0.0));
    obstacle.apex = -separation_speed * towards;
    obstacle.left = perpLeft(towards);
    obstacle.right = perpRight(towards);
    obstacle.cut_normal = towards;
    obstacle.cut_offset = -separation_speed;
    return obstacle;
  }

  // Tangent to the capsule: the outer tangents of its two end discs.
  const Tangents at_a = tangentsTo(a, reach);
  const Tangents at_b = tangentsTo(b, reach);
  obstacle.apex = Vector2::Zero();
  obstacle.left = det(at_a.left, at_b.left) > 0.0 ? at_b.left : at_a.left;
  obstacle.right = det(at_a.right, at_b.right) < 0.0 ? at_b.right : at_a.right;
  // Truncated where the capsule's nearest point is reached at the horizon.
  obstacle.cut_normal = nearest / distance;
  obstacle.cut_offset = (distance - reach) / std::max(time_horizon, 1e-3);
  return obstacle;
}

}  // namespace hrvo
