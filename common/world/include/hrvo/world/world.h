// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "hrvo/arena/static_map.h"
#include "hrvo/config/scenario.h"
#include "hrvo/kinematics/differential_drive.h"

namespace hrvo::world {

/// Ground truth of one robot or moving obstacle.
struct RobotTruth {
  config::RobotSpec spec;
  kinematics::Pose2 pose;                            ///< [m], [rad] in W
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();     ///< [m/s]
  kinematics::WheelSpeeds wheels;                    ///< [m/s], differential drive only
  /// [s] When it last came within goal_radius and has stayed since (absent while outside).
  std::optional<double> arrival_time;
  /// Within goal_radius of its goal now.
  [[nodiscard]] bool arrived() const { return arrival_time.has_value(); }
};

/// The world a scenario describes: true poses integrated from the last command of each robot
/// (eqs. (2)-(4) exactly for differential drive), moving obstacles at constant velocity.
/// A robot within goal_radius of its goal has arrived; it still obeys its commands (it may step
/// aside for others and come back), so arrival is a state, not an end.
class World {
 public:
  explicit World(const config::Scenario& scenario);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] const std::vector<RobotTruth>& robots() const { return robots_; }
  [[nodiscard]] config::Kinematics kinematics() const { return kinematics_; }
  /// The scenario's walls and static obstacles (robots are not stopped by them: touching one is
  /// a collision the metrics count).
  [[nodiscard]] const arena::StaticMap& map() const { return map_; }

  /// Commands a differential-drive robot's wheels [m/s] (ignored for moving obstacles).
  void setWheelSpeeds(int index, const kinematics::WheelSpeeds& wheels);
  /// Commands a holonomic robot's velocity [m/s], clamped to its max speed.
  void setVelocity(int index, const Eigen::Vector2d& v_W);

  /// Gives robot `index` a new goal (a soak run cycles goals).
  /// Ignored for obstacles, robots without a goal and non-finite goals.
  void setGoal(int index, const Eigen::Vector2d& goal_W);

  /// Advances the world by dt [s].
  void step(double dt);

  /// True when every robot with a goal is within goal_radius of it.
  [[nodiscard]] bool allArrived() const;

 private:
  void markArrivals();

  config::Kinematics kinematics_;
  arena::StaticMap map_;
  double time_ = 0.0;
  std::vector<RobotTruth> robots_;
};

}  // namespace hrvo::world
