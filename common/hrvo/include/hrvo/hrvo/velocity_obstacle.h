// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "hrvo/hrvo/vector2.h"

namespace hrvo {

/// What an agent knows of itself or of a neighbour, in the floor frame W. SI units.
struct DiscState {
  Vector2 p_W = Vector2::Zero();  ///< [m] centre
  Vector2 v_W = Vector2::Zero();  ///< [m/s] velocity
  double radius = 0.0;            ///< [m]
  double position_sigma = 0.0;    ///< [m] std-dev of p_W (Section IV-C); 0 when exact
  double velocity_sigma = 0.0;    ///< [m/s] std-dev of v_W (Section IV-C); 0 when exact
};

/// Which obstacle a neighbour induces (Section III; Section V-B for non-cooperative ones).
enum class ObstacleKind { kVo, kRvo, kHrvo };

/// A velocity obstacle: the open cone {apex + a * left + b * right : a, b > 0} in velocity space,
/// possibly truncated: only its velocities v with cut_normal . v > cut_offset (a static obstacle
/// within a time horizon, makeWallObstacle). `left` and `right` are unit directions of the sides,
/// seen from the apex looking into the cone; the angle from `right` to `left` (counter-clockwise)
/// is in (0, pi], pi for a half-plane.
struct VelocityObstacle {
  Vector2 apex = Vector2::Zero();  ///< [m/s]
  Vector2 left = Vector2::UnitY();
  Vector2 right = -Vector2::UnitY();
  /// The truncation: unit normal and offset [m/s]. A zero normal (offset -1) cuts nothing.
  Vector2 cut_normal = Vector2::Zero();
  double cut_offset = -1.0;
  /// A wall rather than a robot: the fallback keeps out of its truncation half-plane
  /// {cut_normal . v > cut_offset} whole instead of a reciprocal half-plane.
  bool is_static = false;
  /// What the fallback of the velocity selection needs when no velocity is outside every cone: the
  /// neighbour's position relative to the agent [m], both velocities [m/s], the combined (grown)
  /// radius [m], and the agent's share of the avoidance (1/2 reciprocal, 1 for a plain VO).
  Vector2 relative_position = Vector2::Zero();
  Vector2 agent_velocity = Vector2::Zero();
  Vector2 neighbor_velocity = Vector2::Zero();
  double combined_radius = 0.0;
  double responsibility = 1.0;

  /// True when v is inside the cone by more than `tolerance` [m/s] from both sides: velocities on
  /// the boundary (grazing) are outside.
  [[nodiscard]] bool contains(const Vector2& v, double tolerance = kBoundaryTolerance) const {
    const Vector2 w = v - apex;
    return det(right, w) > tolerance && det(w, left) > tolerance &&
           cut_normal.dot(v) - cut_offset > tolerance;
  }

  /// [m/s] Tolerance below which a velocity counts as on the boundary.
  static constexpr double kBoundaryTolerance = 1e-9;
};

/// Options of the obstacle construction that are not in the paper.
struct ObstacleOptions {
  /// [s] When two discs already overlap, the obstacle becomes the half-plane of velocities that do
  /// not separate them at (penetration / overlap_recovery_time); see makeVelocityObstacle.
  double overlap_recovery_time = 0.5;
  /// [m/s] Upper bound of that separation speed.
  double max_separation_speed = 0.2;
  /// [m] Added to the combined radius: room for what the model leaves out (the other robot not
  /// reciprocating exactly, a differential-drive robot not turning instantly, one cycle of delay).
  double safety_margin = 0.0;
  /// [s] Collisions further ahead than this are not avoided (0: all, as in the paper): each cone
  /// is truncated where the gap between the discs would close only after this long. See
  /// makeVelocityObstacle.
  double time_horizon = 0.0;
};

/// Builds the obstacle that neighbour b induces on agent a (Sections III and IV-C).
///
/// - kVo: VO_A|B, apex v_B, sides tangent to the disc D(p_B - p_A, r_A + r_B).
/// - kRvo: RVO_A|B, the VO translated to apex (v_A + v_B) / 2.
/// - kHrvo: if v_A is right of the RVO's centreline, the RVO's right side and the VO's left side,
///   with the apex at their intersection; mirrored when v_A is left. When v_A is exactly on the
///   centreline (head-on symmetric input) the right case is taken; since the test
///   det(p_B - p_A, v_A - v_B) is the same number for both robots, both pass each other the same
///   way (each keeps the other on its left).
///
/// Uncertainty (HRVO*, Section IV-C): the combined radius grows by sigma(P_A) + sigma(P_B); VO
/// sides move outwards by sigma(V_B), RVO sides by (sigma(V_A) + sigma(V_B)) / 2.
///
/// Time horizon tau (options.time_horizon > 0): with n the unit direction from A to B, d the
/// distance and r the combined radius, a relative velocity u with n . u <= (d - r) / tau keeps
/// the discs apart for tau at least (the disc D(p_AB, r) lies in n . x >= d - r). The cone is
/// cut there: for kVo at n . (v - v_B) > (d - r) / tau; for kRvo and kHrvo each robot takes half,
/// n . (v - (v_A + v_B) / 2) > (d - r) / (2 tau), so that two robots that both keep out of their
/// cuts close at most (d - r) / tau. The cut moves outwards by the same velocity offset as the
/// sides. A robot standing in a crowd at rest can then still creep towards its goal instead of
/// being boxed in by cones of neighbours it would reach only after minutes.
///
/// Overlap: when |p_B - p_A| <= the combined radius the cone degenerates to the half-plane of
/// velocities approaching b: {v : (v - apex) . n > -s}, n the unit direction to b, apex as above
/// for the kind, s = min(penetration / overlap_recovery_time, max_separation_speed), penetration
/// counted between the bodies (radii and safety margin, not the position sigmas: where only the
/// uncertainty overlaps, s = 0), and the apex moved back along n by the same velocity offset as
/// the cone's sides (sigma(V_B) for kVo, the mean of both for kRvo/kHrvo). Choosing
/// outside it separates the discs (each robot takes half for kRvo/kHrvo). Exactly coincident
/// centres use n = +x. The result is always finite.
VelocityObstacle makeVelocityObstacle(const DiscState& a, const DiscState& b, ObstacleKind kind,
                                      const ObstacleOptions& options = {});

/// A straight piece of a static wall in W [m], from `a` to `b`, with the free side on its left
/// (an arena's edges counter-clockwise, an obstacle's edges clockwise).
struct WallSegment {
  Vector2 a = Vector2::Zero();
  Vector2 b = Vector2::Zero();
};

/// The velocities with which disc `self` touches `wall` within `time_horizon` [s] (> 0): a plain
/// velocity obstacle, the wall being static and not reciprocating.
///
/// Let K be the capsule of points within R = radius + position_sigma + safety_margin of the
/// segment, p = self.p_W. The disc touches the wall at time t > 0 moving at v iff p + t v is in
/// K, so the obstacle is the union over 0 < t <= time_horizon of (K - p) / t. Its closure:
/// - the cone from the origin tangent to K - p. K is the convex hull of the discs D(a, R) and
///   D(b, R), so each side is the outer of the two discs' tangents on that side;
/// - truncated: with d the distance from p to the segment and n the unit direction from p to its
///   nearest point, every point x of K - p has n . x >= d - R (K is convex and n . x = d - R at
///   its nearest point), so (K - p) / t lies in {n . v >= (d - R) / t} within
///   {n . v >= (d - R) / time_horizon}. The obstacle is the cone cut there (cut_normal n,
///   cut_offset (d - R) / time_horizon): it holds the true one, and velocities of this size
///   across it would reach the wall only after the horizon.
/// Apex at the origin: stopping is always outside. When the disc already overlaps the capsule
/// (d <= R) the obstacle is the half-plane of velocities approaching the wall's nearest point,
/// {n . v > -s}, with s from the bodies' penetration as for two discs (makeVelocityObstacle). A
/// degenerate segment (a = b) is a post of radius R. Always finite.
VelocityObstacle makeWallObstacle(const DiscState& self, const WallSegment& wall,
                                  double time_horizon, const ObstacleOptions& options = {});

/// True when the centre of `self` is on the free side of the wall's line or on it (a wall seen
/// from behind is hidden by the walls in front: they are met first).
bool facesWall(const DiscState& self, const WallSegment& wall);

}  // namespace hrvo
