#include "hrvo/world/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace hrvo::world {
namespace {

config::Scenario twoRobots(double gap) {
  config::Scenario scenario;
  scenario.name = "two";
  scenario.kinematics = config::Kinematics::kHolonomic;
  config::RobotSpec a;
  a.id = 1;
  a.start_W = {0.0, 0.0};
  a.goal_W = Eigen::Vector2d(4.0, 0.0);
  config::RobotSpec b = a;
  b.id = 2;
  b.start_W = {0.34 + gap, 0.0};
  b.goal_W = Eigen::Vector2d(0.34 + gap, 4.0);
  scenario.robots = {a, b};
  return scenario;
}

// Robot 1 drives into robot 2, which stands still: 2 cm of overlap is a collision.
TEST(Metrics, OverlapBeyondOneMillimetreIsACollision) {
  World world(twoRobots(0.01));
  MetricsRecorder recorder;
  recorder.observe(world);
  world.setVelocity(0, {0.3, 0.0});
  world.step(0.1);  // 3 cm closer: clearance 0.01 - 0.03 = -0.02
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.collisions, 1);
  ASSERT_EQ(metrics.collision_pairs.size(), 1u);
  EXPECT_EQ(metrics.collision_pairs[0], std::make_pair(1, 2));
  EXPECT_NEAR(metrics.min_clearance_m, -0.02, 1e-9);
}

TEST(Metrics, HalfMillimetreOverlapIsNotACollision) {
  World world(twoRobots(-0.0005));
  MetricsRecorder recorder;
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.collisions, 0);
  EXPECT_NEAR(metrics.min_clearance_m, -0.0005, 1e-12);
}

// A zigzag: headings 0, +0.38, -0.38, +0.38, -0.38, +0.38 rad: five turns of alternating sign.
TEST(Metrics, OscillationsCountSignChangesOfTurning) {
  config::Scenario scenario = twoRobots(2.0);
  World world(scenario);
  MetricsRecorder recorder;
  recorder.observe(world);
  for (const double vy : {0.1, -0.1, 0.1, -0.1, 0.1}) {
    world.setVelocity(0, {0.25, vy});
    world.step(0.1);
    recorder.observe(world);
  }
  const Metrics metrics = recorder.finish(world);
  // Robot 1: 5 alternating turns -> 4 sign changes; robot 2 never moved. Mean over 2 robots.
  EXPECT_DOUBLE_EQ(metrics.oscillations_per_robot, 2.0);
  EXPECT_FALSE(metrics.all_reached);
}

// Integrated at a 5 ms physics step and sampled every 0.1 s, the zigzag counts its 4 sign changes,
// while a collision that lasts 20 ms, between two motion samples, is still caught: clearance is
// checked at every snapshot.
TEST(Metrics, MotionIsSampledAtTheSensingPeriodCollisionsAtEveryStep) {
  World world(twoRobots(2.0));
  MetricsRecorder recorder(0.1);
  recorder.observe(world);
  for (const double vy : {0.1, -0.1, 0.1, -0.1, 0.1}) {
    world.setVelocity(0, {0.25, vy});
    for (int k = 0; k < 20; ++k) {
      world.step(0.005);
      recorder.observe(world);
    }
  }
  EXPECT_DOUBLE_EQ(recorder.finish(world).oscillations_per_robot, 2.0);

  World crossing(twoRobots(0.002));
  MetricsRecorder sampled(0.1);
  sampled.observe(crossing);
  crossing.setVelocity(0, {0.5, 0.0});  // 2.5 mm per step: overlap 3 mm after 2 steps
  for (int k = 0; k < 2; ++k) {
    crossing.step(0.005);
    sampled.observe(crossing);
  }
  crossing.setVelocity(0, {-0.5, 0.0});
  for (int k = 0; k < 4; ++k) {
    crossing.step(0.005);
    sampled.observe(crossing);
  }
  EXPECT_EQ(sampled.finish(crossing).collisions, 1);
}

TEST(Metrics, JsonHasTheRequiredKeys) {
  World world(twoRobots(1.0));
  MetricsRecorder recorder;
  recorder.observe(world);
  std::ostringstream out;
  writeMetricsJson(recorder.finish(world), out);
  for (const char* key : {"\"all_reached\"", "\"collisions\"", "\"min_clearance_m\"",
                          "\"makespan_s\"", "\"mean_time_ratio\"", "\"mean_path_ratio\"",
                          "\"oscillations_per_robot\"", "\"solver_ns_per_agent_step\""}) {
    EXPECT_NE(out.str().find(key), std::string::npos) << key;
  }
}

TEST(Json, NumbersAndStringsAreValidJsonWhateverTheirValue) {
  EXPECT_EQ(jsonNumber(0.25), "0.25");
  EXPECT_EQ(jsonNumber(std::nan("")), "null");
  EXPECT_EQ(jsonNumber(-std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(jsonString("four_corners"), "\"four_corners\"");
  EXPECT_EQ(jsonString("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

TEST(Metrics, AScenarioNameWithQuotesStaysOneJsonString) {
  World world(twoRobots(1.0));
  MetricsRecorder recorder;
  recorder.observe(world);
  Metrics metrics = recorder.finish(world);
  metrics.scenario = "say \"hi\"";
  std::ostringstream out;
  writeMetricsJson(metrics, out);
  EXPECT_NE(out.str().find("\"scenario\": \"say \\\"hi\\\"\",\n"), std::string::npos) << out.str();
}

TEST(Trace, HeaderAndOneRowPerRobot) {
  World world(twoRobots(1.0));
  std::ostringstream out;
  writeTraceHeader(out);
  writeTraceRows(world, out);
  EXPECT_EQ(out.str(),
            "t,id,x,y,theta,vx,vy\n"
            "0.0000,1,0.00000,0.00000,0.00000,0.00000,0.00000\n"
            "0.0000,2,1.34000,0.00000,0.00000,0.00000,0.00000\n");
}

}  // namespace
}  // namespace hrvo::world
