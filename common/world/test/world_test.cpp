// SPDX-License-Identifier: Apache-2.0
#include "hrvo/world/world.h"

#include <gtest/gtest.h>
#include <cmath>
#include <utility>

namespace hrvo::world {
namespace {

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then a start.
config::RobotSpec robot(int id, double x, double y, std::optional<Eigen::Vector2d> goal) {
  config::RobotSpec spec;
  spec.id = id;
  spec.start_W = {x, y};
  spec.goal_W = std::move(goal);
  return spec;
}

TEST(World, ArrivalIsWhereTheRobotIsNotWhereItWasOnce) {
  config::Scenario scenario;
  scenario.kinematics = config::Kinematics::kHolonomic;
  scenario.robots = {robot(1, 0.0, 0.0, Eigen::Vector2d(1.0, 0.0))};
  scenario.robots[0].goal_radius = 0.01;
  World world(scenario);
  world.setVelocity(0, {0.25, 0.0});
  for (int k = 0; k < 39; ++k) world.step(0.1);
  EXPECT_FALSE(world.allArrived());
  EXPECT_NEAR(world.robots()[0].pose.x, 0.975, 1e-9);
  world.step(0.1);  // x = 1.0: within goal_radius
  EXPECT_TRUE(world.allArrived());
  ASSERT_TRUE(world.robots()[0].arrival_time);
  EXPECT_NEAR(*world.robots()[0].arrival_time, 4.0, 1e-9);
  // An arrived robot still moves when commanded (it may give way); once outside goal_radius it
  // has not arrived, and its arrival time is that of its last return.
  world.step(0.1);  // x = 1.025
  EXPECT_FALSE(world.allArrived());
  EXPECT_FALSE(world.robots()[0].arrival_time);
  world.setVelocity(0, {-0.25, 0.0});
  world.step(0.1);  // x = 1.0 at 4.2 s
  EXPECT_TRUE(world.allArrived());
  ASSERT_TRUE(world.robots()[0].arrival_time);
  EXPECT_NEAR(*world.robots()[0].arrival_time, 4.2, 1e-9);
  world.setVelocity(0, {0.0, 0.0});
  world.step(0.1);
  EXPECT_NEAR(*world.robots()[0].arrival_time, 4.2, 1e-9);  // stayed: unchanged
}

TEST(World, ANewGoalMovesAnArrivedRobotAgain) {
  config::Scenario scenario;
  scenario.kinematics = config::Kinematics::kHolonomic;
  scenario.robots = {robot(1, 0.0, 0.0, Eigen::Vector2d(1.0, 0.0))};
  scenario.robots[0].goal_radius = 0.01;
  World world(scenario);
  world.setVelocity(0, {0.25, 0.0});
  for (int k = 0; k < 40; ++k) world.step(0.1);
  ASSERT_TRUE(world.allArrived());
  world.setVelocity(0, {0.0, 0.0});
  world.setGoal(0, {0.0, 0.0});  // back to the start: 1 m away
  EXPECT_FALSE(world.allArrived());
  world.setVelocity(0, {-0.25, 0.0});
  for (int k = 0; k < 40; ++k) world.step(0.1);
  EXPECT_TRUE(world.allArrived());
  EXPECT_NEAR(world.robots()[0].pose.x, 0.0, 1e-9);
  world.setGoal(0, {NAN, 0.0});  // ignored
  EXPECT_EQ(*world.robots()[0].spec.goal_W, Eigen::Vector2d(0.0, 0.0));
}

TEST(World, HolonomicVelocityIsClampedToMaxSpeed) {
  config::Scenario scenario;
  scenario.kinematics = config::Kinematics::kHolonomic;
  scenario.robots = {robot(1, 0.0, 0.0, Eigen::Vector2d(10.0, 0.0))};
  World world(scenario);
  world.setVelocity(0, {3.0, 4.0});
  EXPECT_NEAR(world.robots()[0].v_W.norm(), 0.5, 1e-12);
  world.setVelocity(0, {NAN, 0.0});  // ignored
  EXPECT_NEAR(world.robots()[0].v_W.norm(), 0.5, 1e-12);
}

TEST(World, MovingObstacleKeepsItsVelocityAndIgnoresCommands) {
  config::Scenario scenario;
  config::RobotSpec obstacle = robot(9, -3.0, 0.0, std::nullopt);
  obstacle.velocity_W = Eigen::Vector2d(0.3, 0.0);
  obstacle.cooperative = false;
  scenario.robots = {obstacle};
  World world(scenario);
  world.setWheelSpeeds(0, {0.5, -0.5});
  for (int k = 0; k < 10; ++k) world.step(0.1);
  EXPECT_NEAR(world.robots()[0].pose.x, -2.7, 1e-9);
  EXPECT_TRUE(world.allArrived());  // nothing has a goal
}

TEST(World, DifferentialDriveFollowsWheels) {
  config::Scenario scenario;
  scenario.robots = {robot(1, 0.0, 0.0, Eigen::Vector2d(5.0, 5.0))};
  World world(scenario);
  world.setWheelSpeeds(0, {0.2, 0.2});
  world.step(1.0);
  EXPECT_NEAR(world.robots()[0].pose.x, 0.2, 1e-12);
  EXPECT_NEAR(world.robots()[0].v_W.x(), 0.2, 1e-12);
}

}  // namespace
}  // namespace hrvo::world
