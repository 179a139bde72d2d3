// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

namespace hrvo::kinematics {

/// Planar pose in the floor frame W.
struct Pose2 {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad], counter-clockwise from +x
};

/// Wheel speeds of a differential-drive robot, [m/s] along the floor, forward positive.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

struct DifferentialDriveParams {
  double wheel_base = 0.26;       ///< [m] distance L between the wheels, > 0
  double max_wheel_speed = 0.5;   ///< [m/s] v_max of each wheel, > 0
};

/// Which branch of Section IV-B produced the wheel speeds (for tests and diagnostics).
enum class WheelBranch { kDirect, kShifted, kRotateInPlace, kStopped };

struct WheelCommandResult {
  WheelSpeeds wheels;
  WheelBranch branch = WheelBranch::kDirect;
};

/// Section IV-B: wheel speeds that turn the robot towards v_new [m/s] within tau [s] while driving
/// at |v_new|:
///   target heading atan2(v_y, v_x), dtheta = wrap(target - theta) in [-pi, pi],
///   eq. (6): v_r - v_l = L * dtheta / tau,  eq. (7): v_r + v_l = 2 |v_new|.
/// If a wheel exceeds v_max both are shifted keeping v_r - v_l; if |v_r - v_l| > 2 v_max the
/// wheels are clamped to +-v_max and the robot rotates in place. A (near) zero v_new stops the robot
/// rather than turning it to heading 0.
WheelCommandResult wheelSpeedsFor(const Eigen::Vector2d& v_new, double theta, double tau,
                                  const DifferentialDriveParams& params);

/// Eqs. (2)-(4) integrated exactly over dt [s] for constant wheel speeds: a circular arc, or a
/// straight segment when the wheels are equal.
Pose2 integrate(const Pose2& pose, const WheelSpeeds& wheels, double wheel_base, double dt);

/// [m/s] Velocity of the robot's centre in W for the given wheels and heading.
Eigen::Vector2d bodyVelocity(const WheelSpeeds& wheels, double theta);

/// The holonomic analogue of Section IV-B: a robot that can move in any direction still reaches the
/// new velocity over tau [s], not within one cycle of dt [s]: v + (v_new - v) * min(1, dt / tau).
/// Without it every robot re-plans from velocities that all jumped at once, and a crowd settles
/// into the period-two speed oscillation of reciprocal velocity obstacles.
Eigen::Vector2d holonomicVelocityFor(const Eigen::Vector2d& v, const Eigen::Vector2d& v_new,
                                     double dt, double tau);

/// Angle wrapped to (-pi, pi]; a non-finite angle stays what it is (the one wrap of the
/// project: headings of the controller, the localization and the metrics).
double wrapAngle(double angle);

}  // namespace hrvo::kinematics
