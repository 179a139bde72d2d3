// SPDX-License-Identifier: Apache-2.0
#include "hrvo/world/world.h"

#include <algorithm>
#include <cmath>

namespace hrvo::world {
namespace {

// [m/s] Above this speed a holonomic robot's heading follows its velocity.
constexpr double kHeadingSpeed = 1e-3;

}  // namespace

World::World(const config::Scenario& scenario)
    : kinematics_(scenario.kinematics), map_(scenario.map) {
  robots_.reserve(scenario.robots.size());
  for (const config::RobotSpec& spec : scenario.robots) {
    RobotTruth robot;
    robot.spec = spec;
    robot.pose = {spec.start_W.x(), spec.start_W.y(), spec.start_heading};
    if (spec.velocity_W) robot.v_W = *spec.velocity_W;
    robots_.push_back(robot);
  }
  markArrivals();
}

void World::setWheelSpeeds(int index, const kinematics::WheelSpeeds& wheels) {
  RobotTruth& robot = robots_.at(index);
  if (robot.spec.velocity_W) return;
  robot.wheels = wheels;
  robot.v_W = kinematics::bodyVelocity(wheels, robot.pose.theta);
}

void World::setVelocity(int index, const Eigen::Vector2d& v_W) {
  RobotTruth& robot = robots_.at(index);
  if (robot.spec.velocity_W || !v_W.allFinite()) return;
  const double speed = v_W.norm();
  robot.v_W = speed > robot.spec.max_speed ? Eigen::Vector2d(v_W * (robot.spec.max_speed / speed))
                                           : v_W;
}

void World::setGoal(int index, const Eigen::Vector2d& goal_W) {
  RobotTruth& robot = robots_.at(index);
  if (robot.spec.velocity_W || !robot.spec.goal_W || !goal_W.allFinite()) return;
  robot.spec.goal_W = goal_W;
  markArrivals();
}

void World::step(double dt) {
  for (RobotTruth& robot : robots_) {
    const bool moves_holonomically =
        robot.spec.velocity_W || kinematics_ == config::Kinematics::kHolonomic;
    if (moves_holonomically) {
      robot.pose.x += robot.v_W.x() * dt;
      robot.pose.y += robot.v_W.y() * dt;
      if (robot.v_W.norm() > kHeadingSpeed) {
        robot.pose.theta = std::atan2(robot.v_W.y(), robot.v_W.x());
      }
    } else {
      robot.pose = kinematics::integrate(robot.pose, robot.wheels, robot.spec.wheel_base, dt);
      robot.v_W = kinematics::bodyVelocity(robot.wheels, robot.pose.theta);
    }
  }
  time_ += dt;
  markArrivals();
}

void World::markArrivals() {
  for (RobotTruth& robot : robots_) {
    if (!robot.spec.goal_W) continue;
    const Eigen::Vector2d p(robot.pose.x, robot.pose.y);
    if ((p - *robot.spec.goal_W).norm() > robot.spec.goal_radius) {
      robot.arrival_time.reset();
    } else if (!robot.arrival_time) {
      robot.arrival_time = time_;
    }
  }
}

bool World::allArrived() const {
  return std::ranges::all_of(
      robots_, [](const RobotTruth& robot) { return !robot.spec.goal_W || robot.arrived(); });
}

}  // namespace hrvo::world
