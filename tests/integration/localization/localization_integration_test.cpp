// SPDX-License-Identifier: Apache-2.0
// The real hrvo-localization with a DDS source: the test renders CameraFrames of robots at known
// poses (hrvo::vision::FrameRenderer, noise 2, blur 0.8, the simulator's default camera), publishes
// them and checks the RobotStates that come back (values, capture stamps, sequence numbers) and the
// Health counters for bad frames.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "test_scenes.h"
#include "test_support.h"

namespace hrvo::dds::test {
namespace {

using namespace std::chrono_literals;
using hrvo_msgs::msg::CameraFrame;
using hrvo_msgs::msg::Health;
using hrvo_msgs::msg::RobotState;
namespace loc = hrvo::localization;

// Domains 210-219 (dds tests 100-120, agent 140-149, simulator 170+, others up to 208).
int localizationDomain(int offset) {
  int base = 210;
  if (const char* text = std::getenv("HRVO_LOCALIZATION_TEST_DOMAIN_BASE")) base = std::atoi(text);
  return base + offset;
}

// Tags 1..4 on robots 11..14 (robot 14 a moving obstacle), the simulator's default camera.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a file name, then the source's YAML.
std::filesystem::path writeConfig(const std::string& name, const std::string& source =
                                                                 "source: {kind: dds, camera_id: 0}\n") {
  const vision::CameraModel camera = loc::test::simulatorCamera();
  const auto& k = camera.intrinsics();
  const auto p = camera.X_FloorCamera().translation();
  auto path = std::filesystem::path(::testing::TempDir()) / name;
  char camera_block[512];
  std::snprintf(camera_block, sizeof camera_block,
                "camera:\n  width: %d\n  height: %d\n"
                "  intrinsics: {fx: %.17g, fy: %.17g, cx: %.17g, cy: %.17g}\n"
                "  position: [%.17g, %.17g, %.17g]\n  yaw: 0.0\n",
                camera.width(), camera.height(), k.fx, k.fy, k.cx, k.cy, p.x(), p.y(), p.z());
  std::ofstream(path) << "dds: {profiles_file: " << HRVO_DDS_QOS_FILE << "}\n"
                      << "instance: localization_test\nhealth_period: 0.2\n"
                      << source
                      << camera_block
                      << "tags:\n"
                      << "  - {tag_id: 1, robot_id: 11}\n"
                      << "  - {tag_id: 2, robot_id: 12}\n"
                      << "  - {tag_id: 3, robot_id: 13, radius: 0.2}\n"
                      << "  - {tag_id: 4, robot_id: 14, cooperative: false}\n"
                      << "filter: {lost_after: 0.4}\n";
  return path;
}

/// `with_log`: its log (stderr) comes through readLine() too; only for a test that reads it all,
/// or the pipe fills.
std::unique_ptr<ChildProcess> startLocalization(int domain, const std::filesystem::path& config,
                                                bool with_log = false) {
  std::vector<std::string> argv{HRVO_LOCALIZATION_PATH, "--config", config.string()};
  if (with_log) argv.insert(argv.begin(), {"/bin/sh", "-c", R"(exec "$0" "$@" 2>&1)"});
  return std::make_unique<ChildProcess>(
      argv, std::map<std::string, std::string>{{"HRVO_DDS_DOMAIN", std::to_string(domain)}});
}

bool sameStamp(const builtin_interfaces::msg::Time& a, const builtin_interfaces::msg::Time& b) {
  return a.sec() == b.sec() && a.nanosec() == b.nanosec();
}

CameraFrame frameOf(const cv::Mat& image, std::uint32_t sequence, WallTime capture,
                    int camera_id = 0) {
  CameraFrame frame;
  frame.camera_id(camera_id);
  frame.capture_stamp(toStamp(capture));
  frame.sequence_number(sequence);
  frame.width(static_cast<std::uint32_t>(image.cols));
  frame.height(static_cast<std::uint32_t>(image.rows));
  frame.step(static_cast<std::uint32_t>(image.step[0]));
  frame.encoding("mono8");
  frame.data(std::vector<std::uint8_t>(image.data, image.data + image.step[0] * image.rows));
  return frame;
}

struct Lab {
  explicit Lab(int domain)
      : participant(cameraConfig(domain), "localization_test"),
        frames(participant),
        states_reader(participant, states.callback()),
        health_reader(participant, health.callback()) {}

  [[nodiscard]] bool matched() const {
    return frames.waitForMatch(1, 20s) && states_reader.waitForMatch(1, 20s) &&
           health_reader.waitForMatch(1, 20s);
  }

  // The states computed from the frame with `capture`, once `count` of them arrived.
  std::vector<RobotState> statesFor(const builtin_interfaces::msg::Time& capture, std::size_t count,
                                    std::chrono::milliseconds timeout) {
    std::vector<RobotState> found;
    states.waitUntil(
        [&](const auto& entries) {
          found.clear();
          for (const auto& entry : entries) {
            if (sameStamp(entry.sample.capture_stamp(), capture)) found.push_back(entry.sample);
          }
          return found.size() >= count;
        },
        timeout);
    return found;
  }

  Participant participant;
  Writer<CameraFrame> frames;
  Collector<RobotState> states;
  Reader<RobotState> states_reader;
  Collector<Health> health;
  Reader<Health> health_reader;
};

// Four robots driving at 0.25 m/s: every frame gives one RobotState per robot with that frame's
// capture stamp, within 3 mm and 0.5 deg of the truth, consecutive sequence numbers, the
// configured radius and cooperative flag, and after the filter settles the velocity within
// 30 mm/s.
TEST(LocalizationProcess, RobotStatesCarryFrameStampsAndTruePoses) {
  const int domain = localizationDomain(0);
  Lab lab(domain);
  auto process = startLocalization(domain, writeConfig("localization_poses.yaml"));
  ASSERT_TRUE(lab.matched());

  const vision::CameraModel camera = loc::test::simulatorCamera();
  vision::FrameStyle style;
  vision::FrameRenderer renderer(camera, style);
  std::vector<vision::RobotAppearance> robots = loc::test::gridScene(4, 3);
  for (int i = 0; i < 4; ++i) robots[static_cast<std::size_t>(i)].tag_id = i + 1;
  const double dt = 1.0 / 15.0;
  std::map<int, std::uint32_t> last_sequence;
  double worst_position = 0.0;
  double worst_heading = 0.0;
  double worst_velocity = 0.0;
  cv::Mat image;
  // Capture stamps exactly one frame period apart, as a camera's are; frames are written at those
  // times (the robots move 0.25 m/s x dt between them).
  const WallTime start = std::chrono::system_clock::now();
  for (std::uint32_t k = 0; k < 30; ++k) {
    renderer.render(robots, image);
    const WallTime capture =
        start + std::chrono::duration_cast<WallTime::duration>(std::chrono::duration<double>(k * dt));
    std::this_thread::sleep_until(capture);
    lab.frames.write(frameOf(image, k, capture));
    const auto states = lab.statesFor(toStamp(capture), 4, 2s);
    ASSERT_EQ(states.size(), 4U) << "frame " << k;
    for (const RobotState& state : states) {
      const int index = state.robot_id() - 11;
      ASSERT_GE(index, 0);
      ASSERT_LT(index, 4);
      const auto& truth = robots[static_cast<std::size_t>(index)];
      const double position = std::hypot(state.x() - truth.x, state.y() - truth.y);
      const double heading = std::abs(hrvo::kinematics::wrapAngle(state.heading() - truth.heading));
      worst_position = std::max(worst_position, position);
      worst_heading = std::max(worst_heading, heading);
      EXPECT_LT(position, 0.003) << "robot " << state.robot_id() << " frame " << k;
      EXPECT_LT(heading, 0.5 * std::numbers::pi / 180.0) << "robot " << state.robot_id();
      EXPECT_DOUBLE_EQ(state.radius(), index == 2 ? 0.2 : 0.17);
      EXPECT_EQ(state.cooperative(), index != 3);
      EXPECT_GT(state.covariance()[0], 0.0);
      EXPECT_GT(state.heading_variance(), 0.0);
      if (last_sequence.contains(state.robot_id())) {
        EXPECT_EQ(state.sequence_number(), last_sequence[state.robot_id()] + 1);
      }
      last_sequence[state.robot_id()] = state.sequence_number();
      if (k >= 15) {
        const double v = std::hypot(state.vx() - 0.25 * std::cos(truth.heading),
                                    state.vy() - 0.25 * std::sin(truth.heading));
        worst_velocity = std::max(worst_velocity, v);
        EXPECT_LT(v, 0.03) << "robot " << state.robot_id() << " frame " << k;
      }
    }
    for (auto& robot : robots) {
      robot.x += 0.25 * std::cos(robot.heading) * dt;
      robot.y += 0.25 * std::sin(robot.heading) * dt;
    }
  }
  std::printf("30 frames: worst position error %.2f mm, heading %.3f deg, velocity (settled) %.1f "
              "mm/s\n",
              1e3 * worst_position, worst_heading * 180.0 / std::numbers::pi, 1e3 * worst_velocity);
}

// Bad frames (wrong size, wrong encoding, data of the wrong length, another camera, a stamp
// going backwards) give no states, are counted on Health, and the process keeps working; a robot
// whose tag disappears inside the view is still published.
TEST(LocalizationProcess, BadFramesAreCountedAndUnseenRobotsStayPublished) {
  const int domain = localizationDomain(1);
  Lab lab(domain);
  auto process = startLocalization(domain, writeConfig("localization_bad.yaml"));
  ASSERT_TRUE(lab.matched());

  const vision::CameraModel camera = loc::test::simulatorCamera();
  vision::FrameRenderer renderer(camera);
  std::vector<vision::RobotAppearance> robots = loc::test::gridScene(4, 4);
  for (int i = 0; i < 4; ++i) robots[static_cast<std::size_t>(i)].tag_id = i + 1;
  cv::Mat image;
  renderer.render(robots, image);
  std::uint32_t sequence = 0;
  const WallTime t0 = std::chrono::system_clock::now();
  lab.frames.write(frameOf(image, sequence++, t0));
  ASSERT_EQ(lab.statesFor(toStamp(t0), 4, 2s).size(), 4U);

  const auto send_bad = [&](const CameraFrame& frame) {
    lab.frames.write(frame);
    std::this_thread::sleep_for(100ms);  // one at a time: none supersedes another
  };
  const cv::Mat small(480, 640, CV_8UC1, cv::Scalar(150));
  const WallTime t1 = t0 + 100ms;
  send_bad(frameOf(small, sequence++, t1));  // wrong size
  CameraFrame rgb = frameOf(image, sequence++, t1 + 1ms);
  rgb.encoding("rgb8");
  send_bad(rgb);  // wrong encoding
  CameraFrame truncated = frameOf(image, sequence++, t1 + 2ms);
  auto data = truncated.data();
  data.resize(data.size() / 2);
  truncated.data(data);
  send_bad(truncated);                                // data shorter than step * height
  send_bad(frameOf(image, sequence++, t1 + 3ms, 5));  // another camera
  const WallTime backwards = t0 - 100ms;
  send_bad(frameOf(image, sequence++, backwards));  // stamp going backwards
  CameraFrame unset = frameOf(image, sequence++, t1 + 4ms);
  unset.capture_stamp(builtin_interfaces::msg::Time{});
  send_bad(unset);  // unset stamp

  // Still working; robot 12's tag disappears: it stays published as estimated when last
  // measured, with the stamp of that frame, also past lost_after (0.4 s).
  robots[1].tag_id = -1;
  std::vector<double> xs_12;
  for (int k = 0; k < 12; ++k) {
    renderer.render(robots, image);
    const WallTime capture = t1 + 100ms + k * 67ms;
    lab.frames.write(frameOf(image, sequence++, capture));
    const auto states = lab.statesFor(toStamp(capture), 4, 2s);
    ASSERT_EQ(states.size(), 4U) << "frame " << k;
    const auto state_12 = std::find_if(states.begin(), states.end(),
                                       [](const RobotState& s) { return s.robot_id() == 12; });
    ASSERT_NE(state_12, states.end()) << "frame " << k;
    EXPECT_EQ(state_12->track_status(), hrvo_msgs::msg::RobotState_Constants::TRACK_PREDICTED);
    EXPECT_TRUE(sameStamp(state_12->last_seen_stamp(), toStamp(t0))) << "frame " << k;
    for (const RobotState& s : states) {
      if (s.robot_id() == 12) continue;
      EXPECT_EQ(s.track_status(), hrvo_msgs::msg::RobotState_Constants::TRACK_MEASURED);
      EXPECT_TRUE(sameStamp(s.last_seen_stamp(), toStamp(capture)));
    }
    xs_12.push_back(state_12->x());
    std::this_thread::sleep_for(60ms);
  }
  EXPECT_EQ(xs_12.back(), xs_12.front());  // not predicted: the agents do that

  const auto states = lab.states.entries();
  for (const auto& entry : states) {
    EXPECT_FALSE(sameStamp(entry.sample.capture_stamp(), toStamp(backwards)));
  }
  const bool counted = lab.health.waitUntil(
      [](const auto& entries) {
        if (entries.empty()) return false;
        const Health& h = entries.back().sample;
        return h.dropped_out_of_range() >= 3 && h.dropped_unknown_id() >= 1 &&
               h.dropped_stale() >= 1 && h.dropped_not_finite() >= 1 &&
               h.samples_received() >= 1 + 6 + 12;
      },
      5s);
  ASSERT_TRUE(counted);
  const Health health = lab.health.entries().back().sample;
  EXPECT_EQ(health.service(), "localization");
  EXPECT_EQ(health.instance(), "localization_test");
  EXPECT_EQ(health.dropped_out_of_range(), 3U);
  EXPECT_EQ(health.dropped_unknown_id(), 1U);
  EXPECT_GE(health.dropped_stale(), 1U);  // + frames superseded if the test outran it
  EXPECT_EQ(health.dropped_not_finite(), 1U);
  EXPECT_FALSE(health.last_error().empty());
  std::printf("health: received %llu, out of range %llu, unknown id %llu, stale %llu, not finite "
              "%llu, last error '%s'\n",
              static_cast<unsigned long long>(health.samples_received()),
              static_cast<unsigned long long>(health.dropped_out_of_range()),
              static_cast<unsigned long long>(health.dropped_unknown_id()),
              static_cast<unsigned long long>(health.dropped_stale()),
              static_cast<unsigned long long>(health.dropped_not_finite()),
              health.last_error().c_str());
  process->signal(SIGTERM);
  EXPECT_EQ(process->waitExit(10s), 0);
}

// A blank frame stamped an hour ahead, and one an hour old, between true frames: each is dropped
// against the localization's own clock and counted; the true frames after them still give every
// robot's state (without the bound, the frame from the future made every later one stale).
TEST(LocalizationProcess, FramesFromAnotherTimeAreDroppedAndTrueFramesStillCount) {
  const int domain = localizationDomain(4);
  Lab lab(domain);
  auto process = startLocalization(domain, writeConfig("localization_untimely.yaml"));
  ASSERT_TRUE(lab.matched());

  vision::FrameRenderer renderer(loc::test::simulatorCamera());
  std::vector<vision::RobotAppearance> robots = loc::test::gridScene(4, 4);
  for (int i = 0; i < 4; ++i) robots[static_cast<std::size_t>(i)].tag_id = i + 1;
  cv::Mat image;
  renderer.render(robots, image);
  const cv::Mat blank(image.size(), CV_8UC1, cv::Scalar(0));
  std::uint32_t sequence = 0;
  const WallTime t0 = std::chrono::system_clock::now();
  lab.frames.write(frameOf(image, sequence++, t0));
  ASSERT_EQ(lab.statesFor(toStamp(t0), 4, 2s).size(), 4U);

  for (const auto offset : {std::chrono::hours(1), -std::chrono::hours(1)}) {
    lab.frames.write(frameOf(blank, sequence++, std::chrono::system_clock::now() + offset));
    std::this_thread::sleep_for(100ms);  // one at a time: a true frame must not supersede it
  }
  for (int k = 0; k < 5; ++k) {
    const WallTime capture = std::chrono::system_clock::now();
    lab.frames.write(frameOf(image, sequence++, capture));
    EXPECT_EQ(lab.statesFor(toStamp(capture), 4, 2s).size(), 4U) << "frame " << k;
  }
  const bool counted = lab.health.waitUntil(
      [](const auto& entries) {
        return !entries.empty() && entries.back().sample.dropped_untimely() >= 2 &&
               entries.back().sample.samples_received() >= 8;
      },
      5s);
  ASSERT_TRUE(counted);
  const Health health = lab.health.entries().back().sample;
  EXPECT_EQ(health.dropped_untimely(), 2U);
  EXPECT_NE(health.last_error().find("s behind this clock"), std::string::npos)
      << health.last_error();
  std::printf("health: untimely %llu, last error '%s'\n",
              static_cast<unsigned long long>(health.dropped_untimely()),
              health.last_error().c_str());
  process->signal(SIGTERM);
  EXPECT_EQ(process->waitExit(10s), 0);
}

// A second CameraFrame writer (another camera, or a tool feeding a fake scene): reported in
// Health (extra_writers, last_error).
TEST(LocalizationProcess, AnExtraCameraFrameWriterIsReported) {
  const int domain = localizationDomain(5);
  Lab lab(domain);
  auto process = startLocalization(domain, writeConfig("localization_extra_writer.yaml"));
  ASSERT_TRUE(lab.matched());
  Participant intruder(cameraConfig(domain), "intruder");
  Writer<CameraFrame> fake_camera(intruder);
  ASSERT_TRUE(fake_camera.waitForMatch(1, 20s));
  ASSERT_TRUE(lab.health.waitUntil(
      [](const auto& entries) {
        return std::any_of(entries.begin(), entries.end(), [](const auto& entry) {
          return entry.sample.extra_writers() == 1 &&
                 entry.sample.last_error() ==
                     "2 CameraFrame writers on the domain: another camera or a tool publishes "
                     "frames";
        });
      },
      5s));
  process->signal(SIGTERM);
  EXPECT_EQ(process->waitExit(10s), 0);
}

// A recorded session replayed from an image sequence (source kind `file`): every frame gives the
// states of its robots, stamped at the replay rate, and the process exits 0 at the end.
TEST(LocalizationProcess, ReplaysAnImageSequence) {
  const int domain = localizationDomain(2);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "localization_replay";
  std::filesystem::create_directories(dir);
  vision::FrameRenderer renderer(loc::test::simulatorCamera());
  std::vector<vision::RobotAppearance> robots = loc::test::gridScene(4, 6);
  for (int i = 0; i < 4; ++i) robots[static_cast<std::size_t>(i)].tag_id = i + 1;
  cv::Mat image;
  constexpr int kFrames = 10;
  for (int k = 0; k < kFrames; ++k) {
    renderer.render(robots, image);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%02d.png", k);
    ASSERT_TRUE(cv::imwrite((dir / name).string(), image));
  }
  Lab lab(domain);
  // Started only once the test's reader is up, so that no replayed state is missed.
  auto process = startLocalization(
      domain,
      writeConfig(
          "localization_replay.yaml",
          "source: {kind: file, path: " + (dir / "frame_%02d.png").string() + ", frame_rate: 5}\n"),
      /*with_log=*/true);
  ASSERT_TRUE(lab.states_reader.waitForMatch(1, 20s));
  EXPECT_EQ(process->waitExit(30s), 0);
  // The summary at exit, a line of its log: every frame processed, the first whole, the others
  // in windows.
  const std::regex summary_line(
      R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z hrvo-localization \[info\] frames: .*)");
  std::optional<std::string> summary;
  while (const auto line = process->readLine(5s)) {
    if (std::regex_match(*line, summary_line)) summary = line;
  }
  ASSERT_TRUE(summary) << "no summary line";
  EXPECT_NE(summary->find("frames: 10 received, 10 processed (1 whole, 9 in windows)"),
            std::string::npos)
      << *summary;
  const auto entries = lab.states.entries();
  std::map<int, int> per_robot;
  for (const auto& entry : entries) {
    const int index = entry.sample.robot_id() - 11;
    ASSERT_GE(index, 0);
    ASSERT_LT(index, 4);
    ++per_robot[entry.sample.robot_id()];
    const auto& truth = robots[static_cast<std::size_t>(index)];
    EXPECT_LT(std::hypot(entry.sample.x() - truth.x, entry.sample.y() - truth.y), 0.003);
  }
  // The first frames may go out before discovery completes; most of the replay must arrive.
  for (int id = 11; id <= 14; ++id) EXPECT_GE(per_robot[id], kFrames / 2) << "robot " << id;
}

// The shipped pair of configs end to end: the real hrvo-simulator renders the four-corners lab
// (no agents run, so the robots stay at their starts) and hrvo-localization with
// config/localization/four_corners.yaml finds every robot at its start pose.
TEST(LocalizationProcess, FindsTheSimulatorsRobotsAtTheirStarts) {
  const int domain = localizationDomain(3);
  const std::map<std::string, std::string> env{{"HRVO_DDS_DOMAIN", std::to_string(domain)}};
  const auto run_dir = std::filesystem::path(::testing::TempDir()) / "localization_sim_run";
  Lab lab(domain);
  ChildProcess simulator({HRVO_SIMULATOR_PATH, "--config",
                          std::string(HRVO_CONFIG_DIR) + "/simulator/four_corners.yaml",
                          "--run-dir", run_dir.string(), "--quiet"},
                         env);
  ChildProcess localization(
      {HRVO_LOCALIZATION_PATH, "--config", std::string(HRVO_CONFIG_DIR) + "/localization/four_corners.yaml"},
      env);
  ASSERT_TRUE(lab.states_reader.waitForMatch(1, 20s));
  // Robot id -> start (x, y, heading) of config/scenarios/four_corners.yaml.
  const std::map<int, std::array<double, 3>> starts{{1, {-1.5, -1.5, 0.785398}},
                                                    {2, {1.5, -1.5, 2.356194}},
                                                    {3, {1.5, 1.5, -2.356194}},
                                                    {4, {-1.5, 1.5, -0.785398}}};
  ASSERT_TRUE(lab.states.waitUntil([](const auto& entries) { return entries.size() >= 40; }, 20s));
  double worst_position = 0.0;
  double worst_heading = 0.0;
  for (const auto& entry : lab.states.entries()) {
    const auto found = starts.find(entry.sample.robot_id());
    ASSERT_NE(found, starts.end()) << "robot " << entry.sample.robot_id();
    const auto& [x, y, heading] = found->second;
    worst_position = std::max(worst_position, std::hypot(entry.sample.x() - x, entry.sample.y() - y));
    worst_heading = std::max(
        worst_heading, std::abs(hrvo::kinematics::wrapAngle(entry.sample.heading() - heading)));
  }
  std::printf("simulator -> localization: %zu states, worst position error %.2f mm, heading %.3f "
              "deg\n",
              lab.states.entries().size(), 1e3 * worst_position,
              worst_heading * 180.0 / std::numbers::pi);
  EXPECT_LT(worst_position, 0.003);
  EXPECT_LT(worst_heading, 0.5 * std::numbers::pi / 180.0);
}

}  // namespace
}  // namespace hrvo::dds::test
