// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "hrvo/hrvo/half_plane_program.h"
#include "hrvo/hrvo/vector2.h"
#include "hrvo/hrvo/velocity_obstacle.h"

namespace hrvo {

/// Outcome of the velocity selection.
struct VelocityChoice {
  Vector2 velocity = Vector2::Zero();  ///< [m/s], always finite and within max speed
  /// True when `velocity` is outside every obstacle: eq. (1) had a solution. False when the
  /// obstacles cover the whole max-speed disc and the fallback chose.
  bool feasible = true;
};

/// Eq. (1) of the paper: the velocity within max speed closest to the preferred velocity and
/// outside the union of all obstacles, by the ClearPath geometric method.
///
/// The free set is the max-speed disc minus the open cones, so its closest point to v_pref is
/// v_pref itself, or lies on its boundary: on a cone side or on the max-speed circle. Along one
/// side the distance to v_pref grows both ways from v_pref's projection, and each other cone
/// blocks the side on one open interval; so the side's nearest free point is the projection, or
/// an end of the blocked stretch around it, found by walking out from the cone that holds the
/// projection through the cones that hold each end. Those ends are ClearPath's candidates (an
/// apex, two sides crossing, a side leaving the disc), reached without testing every pair of
/// sides. Sides are visited nearest first and skipped once no point of theirs can beat the best so
/// far; on the circle only the radial point needs testing (an end of a free arc is also the end
/// of a side's stretch).
///
/// When no free velocity exists (the cones cover the whole disc, as in a dense crowd where every
/// collision, however far in the future, counts), the fallback keeps every neighbour in the problem
/// and asks less of each: only collisions within `fallback_time_horizon` must be avoided, through
/// the reciprocal half-plane of each neighbour (its share 1/2, or 1 for a plain VO), and where
/// even that is infeasible the velocity minimising the largest violation is taken
/// (HalfPlaneProgram), no faster than `fallback_speed` (HrvoPlanner: half the safety margin per
/// response time). Robots slow down and spread instead of ignoring a neighbour. Walls
/// (static obstacles) are not traded: each keeps its truncation half-plane, and where the minimax
/// still crosses one the velocity is shortened until it does not (standing still always does,
/// unless the robot already overlaps the wall).
///
/// Owns scratch buffers: reuse one instance per thread to avoid allocations.
class VelocitySolver {
 public:
  struct Options {
    double fallback_time_horizon = 10.0;  ///< [s]
    double time_step = 0.1;              ///< [s] cycle; overlapping discs separate within it
  };

  VelocitySolver() = default;
  explicit VelocitySolver(const Options& options) : options_(options) {}

  /// @param obstacles velocity obstacles of all neighbours
  /// @param v_pref [m/s] preferred velocity (finite)
  /// @param max_speed [m/s] radius of the admissible disc, >= 0
  /// @param fallback_speed [m/s] the fallback's speed limit (at most max_speed is used)
  VelocityChoice solve(std::span<const VelocityObstacle> obstacles, const Vector2& v_pref,
                       double max_speed, double fallback_speed = INFINITY);

 private:
  struct Ray {
    Vector2 origin;
    Vector2 direction;  // unit
    double t_min;       // the stretch origin + t * direction, t in [t_min, t_max], within max speed
    double t_max;
    double squared_distance;  // from v_pref to the stretch's closest point
    int obstacle;
  };

  // Within max speed and outside every obstacle but `skip` (-1: none); sets last_blocker_.
  bool isFree(const Vector2& v, std::span<const VelocityObstacle> obstacles, double max_speed,
              int skip);
  // The free point of `ray` nearest to v_pref, if the ray has one within max speed.
  bool nearestFreeOnRay(const Ray& ray, std::span<const VelocityObstacle> obstacles,
                        const Vector2& v_pref, double max_speed, Vector2& point);
  VelocityChoice fallback(std::span<const VelocityObstacle> obstacles, const Vector2& v_pref,
                          double max_speed);

  Options options_;
  std::vector<Ray> rays_;
  std::vector<std::pair<double, int>> ray_order_;  // (squared_distance, index into rays_)
  std::vector<HalfPlane> half_planes_;
  HalfPlaneProgram half_plane_program_;
  std::vector<Vector2> overlap_directions_;
  std::vector<bool> overlapping_;
  int last_blocker_ = 0;  // obstacle that rejected the last candidate
};

}  // namespace hrvo
