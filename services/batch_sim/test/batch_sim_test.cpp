// SPDX-License-Identifier: Apache-2.0
#include "batch_sim_core.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace hrvo::batch_sim {
namespace {

config::Scenario headOn() {
  return config::parseScenario(R"(
name: headon
time_step: 0.0666667
max_time: 60.0
kinematics: differential_drive
robots:
  - {id: 1, start: [-2.0, 0.0, 0.0], goal: [2.0, 0.0]}
  - {id: 2, start: [2.0, 0.0, 3.141593], goal: [-2.0, 0.0]}
)",
                               "headon");
}

world::Metrics run(const config::Scenario& scenario, const BatchOptions& options,
                   std::string* trace = nullptr) {
  BatchSimulation simulation(scenario, options);
  std::ostringstream out;
  while (simulation.step()) world::writeTraceRows(simulation.world(), out);
  if (trace != nullptr) *trace = out.str();
  return simulation.metrics();
}

TEST(BatchSimulation, HeadOnPassesWithoutCollision) {
  const auto metrics = run(headOn(), {});
  EXPECT_TRUE(metrics.all_reached);
  EXPECT_EQ(metrics.collisions, 0);
  EXPECT_GT(metrics.min_clearance_m, 0.0);
  EXPECT_LT(metrics.mean_path_ratio, 1.1);
}

TEST(BatchSimulation, WithoutAvoidanceTheHeadOnRobotsCollide) {
  // The test can fail: robots that ignore each other (neighbour count 0) collide.
  config::Scenario scenario = headOn();
  for (auto& robot : scenario.robots) robot.max_neighbors = 0;
  const auto metrics = run(scenario, {});
  EXPECT_EQ(metrics.collisions, 1);
}

TEST(BatchSimulation, DeterministicForASeed) {
  config::Scenario scenario = headOn();
  scenario.sensing = config::SensingSpec{0.005, 0.05, 0.05, 15.0};
  BatchOptions options;
  options.seed = 42;
  std::string first, second, other;
  run(scenario, options, &first);
  run(scenario, options, &second);
  options.seed = 43;
  run(scenario, options, &other);
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
}

TEST(BatchSimulation, NoisyDelayedSensingStillAvoids) {
  config::Scenario scenario = headOn();
  scenario.sensing = config::SensingSpec{0.01, 0.05, 0.05, 15.0};
  for (const std::uint64_t seed : {1, 2, 3}) {
    BatchOptions options;
    options.seed = seed;
    const auto metrics = run(scenario, options);
    EXPECT_TRUE(metrics.all_reached) << seed;
    EXPECT_EQ(metrics.collisions, 0) << seed;
  }
}

// The paper's robustness run (5 Hz, 0.4 m/s) through a camera with 1 mm of noise and 50 ms of
// latency: each robot arrives instead of circling its goal (slowing for the goal over one cycle,
// a differential drive still turning towards it orbited it for a minute in 4 of these 5 seeds).
TEST(BatchSimulation, AtFiveHertzWithNoisyEstimatesTheRobotsStopAtTheirGoals) {
  config::Scenario scenario =
      config::loadScenario(HRVO_CONFIG_DIR "/scenarios/four_corners_5hz.yaml");
  scenario.sensing = config::SensingSpec{0.001, 0.0, 0.05, 5.0};
  for (const std::uint64_t seed : {1, 2, 3, 4, 5}) {
    BatchOptions options;
    options.seed = seed;
    const auto metrics = run(scenario, options);
    EXPECT_TRUE(metrics.all_reached) << seed;
    EXPECT_EQ(metrics.collisions, 0) << seed;
    EXPECT_LT(metrics.makespan_s, 20.0) << seed;  // exact sensing: 10.8 s
  }
}

/// headOn() seen through a near-perfect camera: 1 mm noise, 50 ms latency, 15 Hz.
config::Scenario headOnSensed() {
  config::Scenario scenario = headOn();
  scenario.sensing = config::SensingSpec{0.001, 0.05, 0.05, 15.0};
  return scenario;
}

TEST(BatchSimulation, ANeighbourInALongDropoutIsStillAvoided) {
  // Robot 2 (index 1) is not measured from 2 s to 30 s, the whole crossing: 0.5 s later it stops
  // where it is (x = 1.43 m), while its filter keeps predicting it at -0.25 m/s towards robot 1.
  // Robot 1 must avoid where robot 2 may be (its disc grows at 0.5 + 0.25 m/s), not where the
  // prediction says it is; once robot 2 is measured again both go on to their goals.
  BatchOptions options;
  options.scripted_dropouts = {{1, 2.0, 30.0}};
  const auto widened = run(headOnSensed(), options);
  EXPECT_EQ(widened.collisions, 0);
  EXPECT_TRUE(widened.all_reached);
  EXPECT_EQ(widened.dropouts, 1);
  EXPECT_GT(widened.unseen_neighbor_agent_steps, 0);
  EXPECT_GT(widened.stale_stop_agent_steps, 0);

  // The test can fail: trusting the prediction (no growth, reciprocating, never stopping), robot
  // 1 lets the predicted robot 2 pass and drives into the stopped one.
  options.unseen = UnseenPolicy{0.0, 1e9, 1e9, 1.0 / 15.0};
  const auto trusted = run(headOnSensed(), options);
  EXPECT_EQ(trusted.collisions, 1);
}

TEST(BatchSimulation, ARobotWhoseOwnMeasurementsDropOutStopsUntilMeasuredAgain) {
  BatchOptions options;
  options.scripted_dropouts = {{0, 3.0, 6.0}};
  BatchSimulation simulation(headOnSensed(), options);
  // The last capture before the dropout is at 2.93 s (15 Hz), so robot 1 plans on its predicted
  // state until 3.43 s and is stopped from the next step until the 6 s capture arrives at 6.05 s
  // (seen in the step at 6.07 s).
  bool moved_in_dropout = false, stopped = false, moved_after = false;
  while (simulation.step()) {
    const double t = simulation.world().time();
    const double speed = simulation.world().robots()[0].v_W.norm();
    if (t > 3.05 && t < 3.35) moved_in_dropout = moved_in_dropout || speed > 0.1;
    if (t > 3.55 && t < 6.0) {
      EXPECT_EQ(simulation.world().robots()[0].wheels.left, 0.0) << t;
      EXPECT_EQ(simulation.world().robots()[0].wheels.right, 0.0) << t;
      stopped = true;
    }
    if (t > 6.5 && t < 8.0) moved_after = moved_after || speed > 0.1;
  }
  EXPECT_TRUE(moved_in_dropout);
  EXPECT_TRUE(stopped);
  EXPECT_TRUE(moved_after);
  const auto metrics = simulation.metrics();
  EXPECT_TRUE(metrics.all_reached);
  EXPECT_EQ(metrics.collisions, 0);
  // Stopped in the steps from 3.47 s (the own state 0.53 s old) to 6.0 s: 39 steps of 1/15 s.
  EXPECT_EQ(metrics.stale_stop_agent_steps, 39);
}

TEST(BatchSimulation, DropoutsAreDeterministicForASeed) {
  config::Scenario scenario = headOnSensed();
  scenario.sensing->dropout_rate = 0.2;
  scenario.sensing->dropout_duration = 0.8;
  BatchOptions options;
  options.seed = 7;
  std::string first, second, other;
  const auto metrics = run(scenario, options, &first);
  run(scenario, options, &second);
  options.seed = 8;
  run(scenario, options, &other);
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
  EXPECT_GT(metrics.dropouts, 0);
  EXPECT_GT(metrics.unseen_neighbor_agent_steps, 0);
  EXPECT_EQ(metrics.collisions, 0);
}

TEST(BatchSimulation, DropoutsStartAtTheScenarioRatePerRobot) {
  // 0.5 dropouts per robot-second (0.1 s each, too short to stop anyone), 2 robots: the count is
  // Poisson with mean 0.5 * 2 * the simulated time.
  config::Scenario scenario = headOnSensed();
  scenario.sensing->dropout_rate = 0.5;
  scenario.sensing->dropout_duration = 0.1;
  const auto metrics = run(scenario, {});
  const double expected = 0.5 * 2 * metrics.sim_time_s;
  EXPECT_GT(expected, 10.0);
  EXPECT_NEAR(metrics.dropouts, expected, 4.0 * std::sqrt(expected));
  EXPECT_EQ(metrics.stale_stop_agent_steps, 0);
  EXPECT_EQ(metrics.collisions, 0);
}

TEST(BatchSimulation, WithoutDropoutsNothingIsUnseen) {
  const auto metrics = run(headOnSensed(), {});
  EXPECT_EQ(metrics.dropouts, 0);
  EXPECT_EQ(metrics.unseen_neighbor_agent_steps, 0);
  EXPECT_EQ(metrics.stale_stop_agent_steps, 0);
}

// A crowd of 40 on a circle, noisy sensing with dropouts (grown, unevenly uncertain discs), 5
// neighbours each: at every frame each agent's neighbours chosen from the index's preselection
// are exactly those it chooses from the whole frame.
TEST(BatchSimulation, PreselectedNeighboursAreTheAgentsOwnChoice) {
  config::Scenario scenario;
  scenario.name = "circle_40";
  scenario.time_step = 1.0 / 15.0;
  scenario.max_time = 6.0;
  scenario.kinematics = config::Kinematics::kHolonomic;
  for (int k = 0; k < 40; ++k) {
    const double angle = 2.0 * M_PI * k / 40.0;
    config::RobotSpec robot;
    robot.id = k + 1;
    robot.start_W = {4.0 * std::cos(angle), 4.0 * std::sin(angle)};
    robot.goal_W = -robot.start_W;
    robot.max_neighbors = 5;
    robot.neighbor_dist = 2.5;
    scenario.robots.push_back(robot);
  }
  scenario.sensing = config::SensingSpec{0.01, 0.05, 0.05, 15.0};
  scenario.sensing->dropout_rate = 0.3;
  scenario.sensing->dropout_duration = 0.6;
  BatchSimulation simulation(scenario, {});
  long compared = 0;
  std::uint64_t unseen = 0;
  while (simulation.step()) {
    const auto frame = simulation.lastFrame();
    const WallTime now = BatchSimulation::agentClock(simulation.world().time());
    for (int i = 0; i < 40; i += 3) {
      const auto own = std::find_if(frame.begin(), frame.end(), [&](const auto& state) {
        return state.robot_id == i + 1;
      });
      if (own == frame.end()) continue;
      const agent::AgentConfig config =
          agentConfigFor(scenario.robots[i], scenario, BatchOptions{});
      agent::AgentCore everyone(config), chosen(config);
      everyone.onGoal({i + 1, *scenario.robots[i].goal_W, 0.25});
      chosen.onGoal({i + 1, *scenario.robots[i].goal_W, 0.25});
      // `everyone` keeps the frame's states and selects as in the lab; `chosen` plans on the
      // batch run's preselection.
      for (const agent::ObservedState& state : frame) {
        if (state.robot_id != own->robot_id) everyone.onState(state, now);
      }
      ASSERT_TRUE(everyone.onState(*own, now));
      EXPECT_EQ(chosen.neighborPolicy().frame_allowance, everyone.neighborPolicy().frame_allowance);
      ASSERT_TRUE(chosen.onOwnState(*own, now, simulation.preselected(i)));
      ASSERT_EQ(everyone.lastNeighbors().size(), chosen.lastNeighbors().size());
      for (std::size_t k = 0; k < everyone.lastNeighbors().size(); ++k) {
        EXPECT_EQ(everyone.lastNeighbors()[k].state.p_W, chosen.lastNeighbors()[k].state.p_W);
        EXPECT_EQ(everyone.lastNeighbors()[k].state.position_sigma,
                  chosen.lastNeighbors()[k].state.position_sigma);
      }
      ++compared;
      unseen += everyone.counters().unseen_neighbor_plans;
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(unseen, 0U);  // grown discs were among the choices
}

TEST(BatchSimulation, ModeNamesRoundTrip) {
  for (const auto mode : {AvoidanceMode::kHrvo, AvoidanceMode::kRvo, AvoidanceMode::kVo}) {
    EXPECT_EQ(parseAvoidanceMode(avoidanceModeName(mode)), mode);
  }
  EXPECT_EQ(avoidanceModeName(AvoidanceMode::kRvo), "rvo");
  EXPECT_FALSE(parseAvoidanceMode("orca"));
  EXPECT_FALSE(parseAvoidanceMode("HRVO"));
}

}  // namespace
}  // namespace hrvo::batch_sim
