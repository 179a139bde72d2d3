// SPDX-License-Identifier: Apache-2.0
// The launcher's mission and soak loop on made-up snapshots: no DDS, no processes, no clock.
#include "mission_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <string>

namespace hrvo::lab {
namespace {

using std::chrono::milliseconds;

config::Scenario twoRobotsAndAnObstacle() {
  config::Scenario scenario;
  scenario.name = "test";
  scenario.max_time = 30.0;
  config::RobotSpec a;
  a.id = 1;
  a.start_W = {0.0, 0.0};
  a.goal_W = Eigen::Vector2d(2.0, 0.0);
  config::RobotSpec b = a;
  b.id = 2;
  b.start_W = {0.0, 1.0};
  b.goal_W = Eigen::Vector2d(2.0, 1.0);
  config::RobotSpec obstacle;
  obstacle.id = 3;
  obstacle.start_W = {1.0, 3.0};
  obstacle.cooperative = false;
  obstacle.velocity_W = Eigen::Vector2d(0.0, -0.1);
  scenario.robots = {a, b, obstacle};
  return scenario;
}

class MissionLoopTest : public ::testing::Test {
 protected:
  // The lab at mission time t: robots at their starts, links up, every service fresh.
  [[nodiscard]] LabSnapshot at(double t) const {
    LabSnapshot lab;
    lab.t = t;
    lab.now = epoch_ + milliseconds(static_cast<long>(std::lround(t * 1000)));
    for (const config::RobotSpec& spec : scenario_.robots) {
      RobotView view;
      view.x = spec.start_W.x();
      view.y = spec.start_W.y();
      view.link_state = kLinkUp;
      view.telemetry_arrival = lab.now;
      view.states = 10;
      view.commands = 5;
      lab.robots[spec.id] = view;
    }
    for (const char* instance : {"localization", "bridge", "agent_1", "agent_2"}) {
      lab.health[instance].arrival = lab.now;
    }
    return lab;
  }

  config::Scenario scenario_ = twoRobotsAndAnObstacle();
  LabClock::time_point epoch_ = LabClock::time_point() + std::chrono::hours(1);
};

TEST_F(MissionLoopTest, AMissionPrintsEveryPeriodAndEndsWithTheSimulator) {
  MissionSettings settings;
  settings.progress_period = 1.0;
  MissionLoop loop(scenario_, settings);
  MissionStep step = loop.step(at(0.0));
  EXPECT_FALSE(step.done);
  EXPECT_FALSE(step.progress);
  EXPECT_DOUBLE_EQ(step.wait, 1.0);
  step = loop.step(at(0.4));
  EXPECT_FALSE(step.progress);
  EXPECT_NEAR(step.wait, 0.6, 1e-12);
  step = loop.step(at(1.0));
  ASSERT_TRUE(step.progress);
  EXPECT_EQ(*step.progress,
            "[   1.0 s] arrived 0/2  closest gap 0.66 m  links up 2/2  states 30  commands 10");
  EXPECT_DOUBLE_EQ(step.wait, 1.0);
  EXPECT_TRUE(step.goals.empty());
  LabSnapshot ended = at(12.0);
  ended.simulator_running = false;
  EXPECT_TRUE(loop.step(ended).done);
}

TEST_F(MissionLoopTest, AMissionTheSimulatorDoesNotEndFails) {
  MissionSettings settings;
  settings.max_time = 30.0;
  settings.end_grace = 5.0;
  MissionLoop loop(scenario_, settings);
  EXPECT_FALSE(loop.step(at(35.0)).failure);
  const MissionStep step = loop.step(at(35.1));
  ASSERT_TRUE(step.failure);
  EXPECT_EQ(*step.failure, "the simulator did not end the run by max_time");
}

TEST_F(MissionLoopTest, ASilentServiceFailsTheRunButAKilledAgentMayBeSilent) {
  MissionSettings settings;
  settings.health_silence = 5.0;
  settings.progress_period = 10.0;
  settings.kill_agents = {{2, 3.0}};
  MissionLoop loop(scenario_, settings);
  LabSnapshot lab = at(2.0);
  EXPECT_DOUBLE_EQ(loop.step(lab).wait, 1.0) << "woken for the kill at 3 s";
  lab = at(3.0);
  const MissionStep kill = loop.step(lab);
  EXPECT_EQ(kill.kill_agents, std::vector<int>{2});
  EXPECT_TRUE(loop.step(at(3.5)).kill_agents.empty()) << "killed once";
  EXPECT_EQ(loop.expectedExits().count("agent_2"), 1u);
  // The killed agent's Health is 10 s old: expected. The bridge's 5.5 s: dead or hung.
  lab = at(13.0);
  lab.health["agent_2"].arrival = lab.now - std::chrono::seconds(10);
  EXPECT_FALSE(loop.step(lab).failure);
  lab.health["bridge"].arrival = lab.now - milliseconds(5500);
  const MissionStep step = loop.step(lab);
  ASSERT_TRUE(step.failure);
  EXPECT_EQ(*step.failure,
            "bridge has published no Health for 5.5 s: dead or hung (a --prefix wrapper may hide "
            "its exit)");
}

TEST_F(MissionLoopTest, ASoakShuttlesEachRobotBetweenStartAndGoalAndSamplesMemory) {
  MissionSettings settings;
  settings.soak_duration = 100.0;
  settings.soak_sample_period = 20.0;
  settings.progress_period = 1.0;  // a soak prints at most every 10 s
  MissionLoop loop(scenario_, settings);
  EXPECT_DOUBLE_EQ(loop.step(at(0.0)).wait, 10.0);
  LabSnapshot lab = at(5.0);
  lab.robots[1].x = 2.05;  // within goal_radius + 2 cm of (2, 0)
  MissionStep step = loop.step(lab);
  ASSERT_EQ(step.goals.size(), 1u);
  EXPECT_EQ(step.goals[0].robot_id, 1);
  EXPECT_EQ(step.goals[0].goal_W, Eigen::Vector2d(0.0, 0.0)) << "back to its start";
  EXPECT_TRUE(loop.step(lab).goals.empty()) << "still at the goal: no second order";
  lab = at(8.0);  // robot 1 back at its start
  step = loop.step(lab);
  ASSERT_EQ(step.goals.size(), 1u);
  EXPECT_EQ(step.goals[0].goal_W, Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(loop.legs().at(1), 2);
  EXPECT_EQ(loop.legs().at(2), 0);
  EXPECT_EQ(loop.legs().count(3), 0u) << "the obstacle has no goal";
  step = loop.step(at(10.0));
  ASSERT_TRUE(step.progress);
  EXPECT_EQ(step.progress->rfind("[   10.0 s of 100] goals reached 2  closest gap 0.66 m", 0), 0u)
      << *step.progress;
  EXPECT_FALSE(step.sample_memory);
  EXPECT_TRUE(loop.step(at(20.0)).sample_memory);
  EXPECT_FALSE(loop.step(at(21.0)).sample_memory);
  EXPECT_TRUE(loop.step(at(100.0)).done);
}

TEST_F(MissionLoopTest, ALinkIsUpOnlyOnFreshTelemetryThatObeys) {
  LabSnapshot lab = at(1.0);
  lab.robots[1].telemetry_arrival = lab.now - milliseconds(800);
  lab.robots[2].link_state = kLinkNotObeying;
  lab.foreign = {42, 77};
  EXPECT_EQ(progressLine(scenario_, lab, {}, 0.5, std::nullopt),
            "[   1.0 s] arrived 0/2  closest gap 0.66 m  links up 0/2  states 30  commands 10  "
            "robot 1: telemetry 0.8 s old  robot 2: NOT OBEYING  42 states of ids not in the lab "
            "(last: 77)");
}

TEST(EstimateReached, WithinTheGoalRadiusPlusTheEstimatesNoise) {
  config::RobotSpec spec;
  spec.goal_radius = 0.05;
  RobotView view;
  view.x = 1.069;
  EXPECT_TRUE(estimateReached(view, spec, {1.0, 0.0}));
  view.x = 1.071;
  EXPECT_FALSE(estimateReached(view, spec, {1.0, 0.0}));
}

TEST(LabSnapshot, ACopyReusesTheNodesItHas) {
  std::map<std::string, HealthView> from;
  from["agent_1"].service = "agent";
  from["bridge"].service = "bridge";
  std::map<std::string, HealthView> to;
  to["gone"].service = "x";
  copyReusingNodes(from, to);
  ASSERT_EQ(to.size(), 2u);
  EXPECT_EQ(to.at("agent_1").service, "agent");
  EXPECT_EQ(to.at("bridge").service, "bridge");
  const HealthView* agent_node = &to.at("agent_1");
  from["agent_1"].samples_received = 7;
  from["agent_1"].last_error = "a longer error than the small-string buffer holds, on the heap";
  copyReusingNodes(from, to);
  EXPECT_EQ(&to.at("agent_1"), agent_node) << "the node is the one it had";
  EXPECT_EQ(to.at("agent_1").samples_received, 7u);
  EXPECT_EQ(to.at("agent_1").last_error, from.at("agent_1").last_error);
  from.erase("bridge");
  copyReusingNodes(from, to);
  EXPECT_EQ(to.size(), 1u);
}

}  // namespace
}  // namespace hrvo::lab
