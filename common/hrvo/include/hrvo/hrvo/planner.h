// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "hrvo/hrvo/velocity_obstacle.h"
#include "hrvo/hrvo/velocity_solver.h"

namespace hrvo {

/// Scene-wide choice of the obstacle for cooperative neighbours (for comparisons); non-cooperative
/// neighbours always induce a plain VO (Section V-B).
enum class AvoidanceMode { kHrvo, kRvo, kVo };

/// The modes' names in settings and on command lines, in the order of AvoidanceMode.
inline constexpr std::array<std::string_view, 3> kAvoidanceModeNames = {"hrvo", "rvo", "vo"};
/// The mode called `name` (one of kAvoidanceModeNames), if any.
std::optional<AvoidanceMode> parseAvoidanceMode(std::string_view name);
std::string_view avoidanceModeName(AvoidanceMode mode);

/// A neighbour as the planner sees it.
struct NeighborDisc {
  DiscState state;
  bool cooperative = true;  ///< false: does not reciprocate, so the agent takes full responsibility
};

struct PlannerOptions {
  AvoidanceMode mode = AvoidanceMode::kHrvo;
  ObstacleOptions obstacle;
  VelocitySolver::Options solver;
  /// [s] The robot's response time: a new velocity is reached over about this long (tau of
  /// Section IV-B), during which everyone keeps moving as they do now. Obstacles are built from the
  /// positions predicted this far ahead at the current velocities, so the lag does not carry a
  /// robot into a cone it chose to leave (the first-order correction of acceleration-velocity
  /// obstacles). 0 builds them from the current positions, as the paper does.
  double response_time = 0.0;
  /// [s] Walls are avoided within this horizon (makeWallObstacle): a robot may head for a wall
  /// slowly enough not to reach it sooner, so that it can still drive along one and stop before
  /// one. > 0.
  double wall_time_horizon = 2.0;
};

/// One agent's decision (Fig. 3 of the paper): obstacles of all neighbours, then eq. (1).
/// Keeps scratch buffers: one instance per agent thread, reused every cycle.
class HrvoPlanner {
 public:
  explicit HrvoPlanner(const PlannerOptions& options = {})
      : options_(options), solver_(options.solver) {}

  /// Without a free velocity the choice (VelocitySolver's fallback) is no faster than
  /// obstacle.safety_margin / (2 * response_time), when both are > 0.
  /// @param self the agent, with its current velocity and uncertainties
  /// @param v_pref [m/s] preferred velocity
  /// @param max_speed [m/s]
  /// @param neighbors the neighbours to avoid (already limited by range and count)
  /// @param walls the static map's walls, free side on the left (all of them: those out of reach
  ///   within max_speed and the wall horizon, or seen from behind, are left out here)
  VelocityChoice plan(const DiscState& self, const Vector2& v_pref, double max_speed,
                      std::span<const NeighborDisc> neighbors,
                      std::span<const WallSegment> walls = {});

  /// Changes the response time of the next plans [s] (an agent measures its cycle from frame
  /// stamps).
  void setResponseTime(double seconds) { options_.response_time = seconds; }
  /// Changes the robots' time horizon of the next plans [s] (ObstacleOptions::time_horizon).
  void setTimeHorizon(double seconds) { options_.obstacle.time_horizon = seconds; }

  /// The obstacles built by the last plan() call, for inspection and tests.
  [[nodiscard]] std::span<const VelocityObstacle> lastObstacles() const { return obstacles_; }
  [[nodiscard]] const PlannerOptions& options() const { return options_; }

 private:
  PlannerOptions options_;
  VelocitySolver solver_;
  std::vector<VelocityObstacle> obstacles_;
};

/// The obstacle kind that `mode` gives a neighbour.
ObstacleKind obstacleKindFor(AvoidanceMode mode, bool neighbor_cooperative);

/// [m/s] Velocity towards the goal at the preferred speed, slowing so as not to overshoot within
/// one cycle of `time_step` [s].
Vector2 preferredVelocity(const Vector2& p_W, const Vector2& goal_W, double pref_speed,
                          double time_step);

}  // namespace hrvo
