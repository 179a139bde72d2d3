// SPDX-License-Identifier: Apache-2.0
#include "hrvo/kinematics/differential_drive.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hrvo::kinematics {
namespace {

// [m/s] Below this commanded speed the robot stops instead of turning towards a meaningless heading.
constexpr double kStopSpeed = 1e-6;
// [rad/s] Below this turn rate the motion is integrated as a straight line.
constexpr double kStraightTurnRate = 1e-9;

}  // namespace

double wrapAngle(double angle) {
  if (!std::isfinite(angle)) return angle;
  double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);  // [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): heading [rad], then tau [s].
WheelCommandResult wheelSpeedsFor(const Eigen::Vector2d& v_new, double theta, double tau,
                                  const DifferentialDriveParams& params) {
  const double speed = v_new.norm();
  if (!(speed > kStopSpeed) || !std::isfinite(speed)) return {{0.0, 0.0}, WheelBranch::kStopped};

  const double v_max = params.max_wheel_speed;
  const double delta_theta = wrapAngle(std::atan2(v_new.y(), v_new.x()) - theta);
  // A heading nobody knows gives no direction to drive in.
  if (!std::isfinite(delta_theta)) return {{0.0, 0.0}, WheelBranch::kStopped};
  const double difference = params.wheel_base * delta_theta / tau;  // eq. (6)
  const double sum = 2.0 * speed;                                   // eq. (7)

  if (std::abs(difference) > 2.0 * v_max) {
    // The turn alone needs more than both wheels can give: spin at full speed.
    const double sign = difference > 0.0 ? 1.0 : -1.0;
    return {{-sign * v_max, sign * v_max}, WheelBranch::kRotateInPlace};
  }
  WheelSpeeds wheels{0.5 * (sum - difference), 0.5 * (sum + difference)};
  const double high = std::max(wheels.left, wheels.right);
  const double low = std::min(wheels.left, wheels.right);
  double shift = 0.0;
  if (high > v_max) {
    shift = v_max - high;
  } else if (low < -v_max) {
    shift = -v_max - low;
  }
  if (shift == 0.0) return {wheels, WheelBranch::kDirect};
  wheels.left += shift;
  wheels.right += shift;
  return {wheels, WheelBranch::kShifted};
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a length [m], then a step [s].
Pose2 integrate(const Pose2& pose, const WheelSpeeds& wheels, double wheel_base, double dt) {
  // Eq. (2): v = (v_r + v_l) / 2; eq. (4): omega = (v_r - v_l) / L.
  const double v = 0.5 * (wheels.right + wheels.left);
  const double omega = (wheels.right - wheels.left) / wheel_base;
  Pose2 next = pose;
  if (std::abs(omega) < kStraightTurnRate) {
    next.x += v * std::cos(pose.theta) * dt;
    next.y += v * std::sin(pose.theta) * dt;
  } else {
    // Exact solution of eq. (3) for constant v and omega: an arc of radius v / omega.
    const double theta_end = pose.theta + omega * dt;
    next.x += v / omega * (std::sin(theta_end) - std::sin(pose.theta));
    next.y -= v / omega * (std::cos(theta_end) - std::cos(pose.theta));
    next.theta = theta_end;
  }
  next.theta = wrapAngle(next.theta);
  return next;
}

Eigen::Vector2d holonomicVelocityFor(const Eigen::Vector2d& v, const Eigen::Vector2d& v_new,
                                     double dt, double tau) {
  const double gain = tau > dt ? dt / tau : 1.0;
  return v + gain * (v_new - v);
}

Eigen::Vector2d bodyVelocity(const WheelSpeeds& wheels, double theta) {
  const double v = 0.5 * (wheels.right + wheels.left);
  return {v * std::cos(theta), v * std::sin(theta)};
}

}  // namespace hrvo::kinematics
