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

/// A velocity obstacle: the open cone {apex + a * left + b * right : a, b > 0} in velocity space.
/// `left` and `right` are unit directions of the sides, seen from the apex looking into the cone;
/// the angle from `right` to `left` (counter-clockwise) is in (0, pi], pi for a half-plane.
struct VelocityObstacle {
  Vector2 apex = Vector2::Zero();  ///< [m/s]
  Vector2 left = Vector2::UnitY();
  Vector2 right = -Vector2::UnitY();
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
    return det(right, w) > tolerance && det(w, left) > tolerance;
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

}  // namespace hrvo
