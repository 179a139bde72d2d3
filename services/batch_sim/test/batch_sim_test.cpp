#include "batch_sim_core.h"

#include <gtest/gtest.h>

#include <cmath>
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
  if (trace) *trace = out.str();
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

  // The test can fail: trusting the prediction, robot 1 lets the predicted robot 2 pass and
  // drives into the stopped one.
  options.widen_unseen = false;
  const auto trusted = run(headOnSensed(), options);
  EXPECT_EQ(trusted.collisions, 1);
  EXPECT_EQ(trusted.unseen_neighbor_agent_steps, 0);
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

TEST(BatchSimulation, ModeNamesRoundTrip) {
  for (const auto mode : {AvoidanceMode::kHrvo, AvoidanceMode::kRvo, AvoidanceMode::kVo}) {
    EXPECT_EQ(parseMode(modeName(mode)), mode);
  }
  EXPECT_FALSE(parseMode("orca"));
}

}  // namespace
}  // namespace hrvo::batch_sim
