// SPDX-License-Identifier: Apache-2.0
#include "simulator_core.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#include <gtest/gtest.h>

#include "hrvo/oi/commands.h"
#include "hrvo/vision/tag_detector.h"

namespace hrvo::simulator {
namespace {

const char* const kFourCorners = R"(
name: four
time_step: 0.0666667
max_time: 2.0
kinematics: differential_drive
robots:
  - {id: 1, start: [-1.5, -1.5, 0.785398], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356194], goal: [-1.5, 1.5]}
  - {id: 3, start: [1.5, 1.5, -2.356194], goal: [-1.5, -1.5]}
  - {id: 4, start: [-1.5, 1.5, -0.785398], goal: [1.5, -1.5]}
  - {id: 9, start: [0.0, 2.5, 0.0], velocity: [0.1, 0.0], cooperative: false}
)";

config::Scenario fourCorners() { return config::parseScenario(kFourCorners, "four.yaml"); }

TEST(SimulatorCore, DefaultCameraSeesEveryRobotsTagAtItsPose) {
  SimulatorConfig config;
  config.appearance.tag_ids[4] = 40;
  SimulatorCore core(fourCorners(), config);
  EXPECT_EQ(core.linkCount(), 4U);  // the moving obstacle has no port
  ASSERT_TRUE(core.frameDue());
  cv::Mat frame;
  EXPECT_EQ(core.renderFrame(frame), 0U);
  vision::TagDetector detector;
  const std::vector<vision::TagDetection> detections = detector.detect(frame);
  ASSERT_EQ(detections.size(), 5U);
  EXPECT_EQ(detections[0].id, 1);
  EXPECT_EQ(detections[3].id, 9);
  EXPECT_EQ(detections[4].id, 40);
  const auto centre = core.camera().project(Eigen::Vector3d(-1.5, -1.5, 0.08));
  EXPECT_LT((detections[0].centre - *centre).norm(), 0.5);
}

// config/scenarios/lab_room.yaml: a 4 m x 4 m room with a table, six robots.
const char* const kLabRoom = R"(
name: lab_room
time_step: 0.0666667
max_time: 120.0
kinematics: differential_drive
arena: [[-2, -2], [2, -2], [2, 2], [-2, 2]]
obstacles:
  - [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
defaults: {radius: 0.17, pref_speed: 0.25, max_speed: 0.5, wheel_base: 0.26, goal_radius: 0.05}
robots:
  - {id: 1, start: [-1.08, 0.55, -0.181468], goal: [1.1, 0.15]}
  - {id: 2, start: [-0.56, -1.03, 1.753907], goal: [-1.01, 1.4]}
  - {id: 3, start: [0.59, 0.98, -1.337272], goal: [1.08, -1.08]}
  - {id: 4, start: [1.24, 1.51, -2.156781], goal: [-0.28, -0.78]}
  - {id: 5, start: [-1.68, 1.62, -1.357501], goal: [-1.21, -0.55]}
  - {id: 6, start: [1.44, -1.21, 1.814670], goal: [0.91, 0.92]}
)";

TEST(SimulatorCore, TheCameraSeesTheTableAndWallsAndNoTagButTheRobots) {
  const config::Scenario scenario = config::parseScenario(kLabRoom, "lab_room.yaml");
  SimulatorConfig config;
  config.appearance.tag_ids[3] = 300;
  // Robot 1 stands on the table's edge: its disc and tag are drawn over the table (the view,
  // fitted to the starts and goals, stays the same).
  config::Scenario on_table = scenario;
  on_table.robots[0].start_W = Eigen::Vector2d(-0.6, 0.2);
  for (const config::Scenario& scene : {scenario, on_table}) {
    SimulatorCore core(scene, config);
    ASSERT_TRUE(core.frameDue());
    cv::Mat frame;
    core.renderFrame(frame);
    // The table and the floor beyond the walls are in view (noise ~2 grey levels, blur 0.8 px).
    const auto grey = [&](double x, double y) {
      const auto pixel = core.camera().project(Eigen::Vector3d(x, y, 0.0));
      const bool in_view = pixel && pixel->x() >= 0.0 && pixel->y() >= 0.0 &&
                           pixel->x() <= frame.cols - 1.0 && pixel->y() <= frame.rows - 1.0;
      EXPECT_TRUE(in_view) << x << ", " << y;
      if (!in_view) return -1;
      return static_cast<int>(frame.at<std::uint8_t>(static_cast<int>(std::lround(pixel->y())),
                                                     static_cast<int>(std::lround(pixel->x()))));
    };
    EXPECT_NEAR(grey(0.3, -0.2), 60, 10);
    EXPECT_NEAR(grey(-2.2, 0.0), 120, 10);
    EXPECT_NEAR(grey(0.0, 2.2), 120, 10);
    EXPECT_NEAR(grey(1.0, -0.3), 150, 10);

    vision::TagDetector detector;
    std::vector<int> ids;
    for (const vision::TagDetection& detection : detector.detect(frame)) {
      ids.push_back(detection.id);
    }
    EXPECT_EQ(ids, (std::vector<int>{1, 2, 4, 5, 6, 300}));
  }
}

TEST(SimulatorCore, FramesAtTheFrameRateAndStallsLeaveSequenceGaps) {
  SimulatorConfig config;
  config.camera.noise_sigma = 0.0;
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kCameraStall, -1, 0.5, 0.2, 0.0});
  SimulatorCore core(fourCorners(), config);
  std::vector<std::uint32_t> sequence;
  std::vector<double> times;
  cv::Mat frame;
  while (core.time() < 1.0 - 1e-9) {
    if (core.frameDue()) {
      sequence.push_back(core.renderFrame(frame));
      times.push_back(core.lastFrameTime());
    }
    core.step();
  }
  // 15 Hz over 1 s: frames 0..14, minus those in [0.5, 0.7): 8, 9, 10 (0.533, 0.6, 0.667).
  const std::vector<std::uint32_t> expected = {0, 1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 14};
  EXPECT_EQ(sequence, expected);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(times[i], sequence[i] / 15.0, 0.005 + 1e-9);
  }
}

// A hidden tag: the body is still drawn, the tag is not; robots and moving obstacles alike, only
// while the fault lasts (mission time) and only once the mission runs.
TEST(SimulatorCore, AHiddenTagIsNotInTheFramesWhileTheFaultLasts) {
  SimulatorConfig config;
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kTagHidden, 9, 0.2, 0.3, 0.0});
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kTagHidden, 2, 0.2, 0.3, 0.0});
  SimulatorCore core(fourCorners(), config, SimulatorCore::Start::kOnRequest);
  vision::TagDetector detector;
  const auto ids_seen = [&] {
    cv::Mat frame;
    core.renderFrame(frame);
    std::vector<int> ids;
    for (const vision::TagDetection& detection : detector.detect(frame)) {
      ids.push_back(detection.id);
    }
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  while (core.time() < 0.3) core.step();  // before the mission: fault times are mission times
  EXPECT_EQ(ids_seen(), (std::vector<int>{1, 2, 3, 4, 9}));
  core.startMission();
  while (core.missionTime() < 0.25) core.step();
  EXPECT_TRUE(core.tagHidden(9));
  EXPECT_FALSE(core.tagHidden(1));
  EXPECT_EQ(ids_seen(), (std::vector<int>{1, 3, 4}));
  while (core.missionTime() < 0.55) core.step();
  EXPECT_FALSE(core.tagHidden(9));
  EXPECT_EQ(ids_seen(), (std::vector<int>{1, 2, 3, 4, 9}));
}

TEST(SimulatorCore, FaultsDropLinksChangeLatencyAndDropWheels) {
  SimulatorConfig config;
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kLinkDrop, 2, 0.1, 0.2, 0.0});
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kLatency, 3, 0.0, 1.0, 0.3});
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kWheelDrop, 1, 0.2, 1.0, 0.0});
  SimulatorCore core(fourCorners(), config);
  std::vector<std::uint8_t> start_safe;
  for (auto b : oi::encodeStart()) start_safe.push_back(b);
  for (auto b : oi::encodeSafe()) start_safe.push_back(b);
  core.fromHost(0, start_safe);
  EXPECT_DOUBLE_EQ(core.link(2).latency(), 0.3);
  bool link_2_went_down = false;
  while (core.time() < 0.5) {
    core.step();
    if (!core.linkUp(1)) {
      link_2_went_down = true;
      EXPECT_GE(core.time(), 0.1 - 1e-9);
      EXPECT_LT(core.time(), 0.3 + 1e-9);
    }
  }
  EXPECT_TRUE(link_2_went_down);
  EXPECT_TRUE(core.linkUp(1));
  EXPECT_EQ(core.link(0).robot().mode(), oi::OiMode::kPassive);
  EXPECT_EQ(core.link(0).robot().stats().safety_stops, 1U);
}

TEST(SimulatorCore, FinishesAtMaxTimeWithMetricsAndTrace) {
  SimulatorCore core(fourCorners(), SimulatorConfig{});
  while (!core.finished()) core.step();
  EXPECT_NEAR(core.time(), 2.0, 1e-6);
  const world::Metrics metrics = core.metrics();
  EXPECT_FALSE(metrics.all_reached);
  EXPECT_EQ(metrics.mode, "simulator");
  EXPECT_EQ(metrics.robots, 4);
  const std::string trace = core.trace();
  EXPECT_EQ(trace.rfind("t,id,x,y,theta,vx,vy\n", 0), 0U);
  // Rows at t = 0, every time step (0.0666667 s) before 2 s (29) and the final state at 2 s:
  // 31 times, 5 rows each, plus the header.
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 1 + 31 * 5);
  EXPECT_NE(trace.rfind("\n2.0000,"), std::string::npos);
}

TEST(SimulatorCore, TheWorldWaitsForTheMissionWhileTheCameraAndLinksRun) {
  SimulatorCore core(fourCorners(), SimulatorConfig{}, SimulatorCore::Start::kOnRequest);
  const auto obstacle_x = [&] { return core.world().robots().back().pose.x; };
  const double x0 = obstacle_x();
  int frames = 0;
  cv::Mat frame;
  while (core.time() < 1.0) {
    core.step();
    if (core.frameDue()) {
      core.renderFrame(frame);
      ++frames;
    }
  }
  EXPECT_EQ(frames, 16);                  // the camera runs on the clock: t = 0, 1/15, ..., 1
  EXPECT_FALSE(core.missionStarted());
  EXPECT_DOUBLE_EQ(core.missionTime(), 0.0);
  EXPECT_DOUBLE_EQ(obstacle_x(), x0);     // the moving obstacle waits too
  EXPECT_FALSE(core.finished());
  core.startMission();
  while (core.time() < 1.5) core.step();
  EXPECT_NEAR(core.missionTime(), 0.5, 0.0051);  // within one physics step
  EXPECT_GT(std::abs(obstacle_x() - x0), 0.01);
  // The trace starts at mission time 0.
  const std::string trace = core.trace();
  EXPECT_EQ(trace.find("\n0.0000,"), std::string("t,id,x,y,theta,vx,vy").size());
}

TEST(SimulatorCore, AnEndlessRunOutlivesMaxTimeAndTakesNewGoals) {
  const config::Scenario scenario = fourCorners();
  SimulatorCore core(scenario, SimulatorConfig{}, SimulatorCore::Start::kOnRequest);
  core.startMission();
  core.runEndlessly();
  while (core.missionTime() < scenario.max_time + 1.0) core.step();
  EXPECT_FALSE(core.finished());
  const int robot_id = scenario.robots.front().id;
  EXPECT_TRUE(core.setGoal(robot_id, {0.5, -0.5}));
  EXPECT_EQ(*core.world().robots().front().spec.goal_W, Eigen::Vector2d(0.5, -0.5));
  EXPECT_FALSE(core.setGoal(robot_id, {INFINITY, 0.0}));
  EXPECT_FALSE(core.setGoal(9999, {0.0, 0.0}));                   // no such robot
  EXPECT_FALSE(core.setGoal(scenario.robots.back().id, {0.0, 0.0}));  // the moving obstacle
}

TEST(SimulatorCore, RejectsHolonomicScenariosAndUnknownFaultRobots) {
  config::Scenario holonomic = fourCorners();
  holonomic.kinematics = config::Kinematics::kHolonomic;
  EXPECT_THROW(SimulatorCore(holonomic, SimulatorConfig{}), ScenarioMismatchError);
  SimulatorConfig config;
  config.faults.push_back(FaultSpec{FaultSpec::Kind::kLinkDrop, 77, 0.0, 1.0, 0.0});
  try {
    SimulatorCore core(fourCorners(), config);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioMismatchError& error) {
    EXPECT_STREQ(error.what(), "faults: robot 77 is not a robot of the scenario (got '77')");
  }
}

}  // namespace
}  // namespace hrvo::simulator
