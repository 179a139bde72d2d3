// SPDX-License-Identifier: Apache-2.0
// Real hrvo-agent processes, no camera: the test publishes RobotStates of scripted scenes, goals
// and the emergency stop, and checks the WheelCommands (and Health) that come back over DDS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include "test_support.h"

namespace hrvo::dds::test {
namespace {

using namespace std::chrono_literals;
using hrvo_msgs::msg::EmergencyStop;
using hrvo_msgs::msg::Goal;
using hrvo_msgs::msg::Health;
using hrvo_msgs::msg::RobotState;
using hrvo_msgs::msg::WheelCommand;

// Domains 140-149 (dds tests use 100-120, the simulator's from 170).
int agentDomain(int offset) {
  int base = 140;
  if (const char* text = std::getenv("HRVO_AGENT_TEST_DOMAIN_BASE")) base = std::atoi(text);
  return base + offset;
}

std::filesystem::path writeAgentConfig(const std::string& name) {
  auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << "dds: {profiles_file: " << HRVO_DDS_QOS_FILE << "}\n"
                      << "timing: {command_period: 0.0667, stale_after: 0.5}\n";
  return path;
}

std::unique_ptr<ChildProcess> startAgent(int robot_id, int domain, const std::string& config) {
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{HRVO_AGENT_PATH, "--robot-id", std::to_string(robot_id),
                               "--config", config},
      std::map<std::string, std::string>{{"HRVO_DDS_DOMAIN", std::to_string(domain)}});
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the RobotState fields' order.
RobotState stateOf(int id, WallTime capture, double x, double y, double heading, double vx,
                   double vy, bool cooperative = true) {
  RobotState state;
  state.robot_id(id);
  state.capture_stamp(toStamp(capture));
  state.x(x);
  state.y(y);
  state.heading(heading);
  state.vx(vx);
  state.vy(vy);
  std::array<double, 16> covariance{};
  for (std::size_t i = 0; i < 4; ++i) covariance[i * 5] = 1e-6;
  state.covariance(covariance);
  state.heading_variance(1e-6);
  state.radius(0.17);
  state.cooperative(cooperative);
  return state;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then a point.
Goal goalOf(int id, double x, double y) {
  Goal goal;
  goal.robot_id(id);
  goal.stamp(nowStamp());
  goal.x(x);
  goal.y(y);
  goal.preferred_speed(0.25);
  return goal;
}

bool sameStamp(const builtin_interfaces::msg::Time& a, const builtin_interfaces::msg::Time& b) {
  return a.sec() == b.sec() && a.nanosec() == b.nanosec();
}

// The scripted lab: one publisher of states, goals and the emergency stop, one collector of wheel
// commands.
struct Lab {
  explicit Lab(int domain)
      : participant(testConfig(domain), "agent_test"),
        states(participant),
        goals(participant),
        estop(participant),
        commands_reader(participant, commands.callback()),
        health_reader(participant, health.callback()) {}

  Participant participant;
  Writer<RobotState> states;
  Writer<Goal> goals;
  Writer<EmergencyStop> estop;
  Collector<WheelCommand> commands;
  Reader<WheelCommand> commands_reader;
  Collector<Health> health;
  Reader<Health> health_reader;

  // True once `agents` agents have matched the state, goal and emergency-stop writers and the
  // command reader.
  [[nodiscard]] bool matched(int agents) const {
    return states.waitForMatch(agents, 20s) && commands_reader.waitForMatch(agents, 20s) &&
           goals.waitForMatch(agents, 20s) && estop.waitForMatch(agents, 20s);
  }

  // When the first all-zero command after the first `since` commands arrived, if one came in time.
  std::optional<std::chrono::steady_clock::time_point> firstStopAfter(
      std::size_t since, std::chrono::milliseconds timeout) {
    std::optional<std::chrono::steady_clock::time_point> arrival;
    commands.waitUntil(
        [&](const auto& entries) {
          for (std::size_t i = since; i < entries.size(); ++i) {
            if (entries[i].sample.left_speed() == 0.0 && entries[i].sample.right_speed() == 0.0) {
              arrival = entries[i].arrival;
              return true;
            }
          }
          return false;
        },
        timeout);
    return arrival;
  }

  // The command of robot `id` computed from the frame with `capture`, if it came in time.
  std::optional<WheelCommand> commandFor(int id, const builtin_interfaces::msg::Time& capture,
                                         std::chrono::milliseconds timeout) {
    std::optional<WheelCommand> found;
    commands.waitUntil(
        [&](const auto& entries) {
          for (const auto& entry : entries) {
            if (entry.sample.robot_id() == id &&
                sameStamp(entry.sample.state_capture_stamp(), capture)) {
              found = entry.sample;
              return true;
            }
          }
          return false;
        },
        timeout);
    return found;
  }
};

// Two agents exactly head-on: each turns to its own right (right wheel slower than left).
TEST(AgentProcesses, HeadOnAgentsBothTurnRight) {
  const int domain = agentDomain(0);
  const auto config = writeAgentConfig("agent_headon.yaml");
  Lab lab(domain);
  auto agent1 = startAgent(1, domain, config);
  auto agent2 = startAgent(2, domain, config);
  ASSERT_TRUE(lab.matched(2));
  lab.goals.write(goalOf(1, 2.0, 0.0));
  lab.goals.write(goalOf(2, -2.0, 0.0));

  // Frames until both agents drive (their goals have arrived); the first such frame may still be
  // computed before the other robot's first state arrived; the next 10 must all turn both right.
  bool primed = false;
  int driving_frames = 0;
  int both_right = 0;
  for (int frame = 0; frame < 60 && driving_frames < 10; ++frame) {
    const WallTime capture = std::chrono::system_clock::now();
    lab.states.write(stateOf(1, capture, -1.0, 0.0, 0.0, 0.25, 0.0));
    lab.states.write(stateOf(2, capture, 1.0, 0.0, std::numbers::pi, -0.25, 0.0));
    const auto stamp = toStamp(capture);
    const auto c1 = lab.commandFor(1, stamp, 2s);
    const auto c2 = lab.commandFor(2, stamp, 2s);
    ASSERT_TRUE(c1 && c2) << "frame " << frame;
    std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
    const bool driving = c1->left_speed() != 0.0 && c2->left_speed() != 0.0;
    if (!driving) continue;
    if (!primed) {
      primed = true;
      continue;
    }
    ++driving_frames;
    if (c1->right_speed() < c1->left_speed() && c2->right_speed() < c2->left_speed()) {
      ++both_right;
    } else {
      ADD_FAILURE() << "frame " << frame << ": robot 1 (l, r) = (" << c1->left_speed() << ", "
                    << c1->right_speed() << "), robot 2 = (" << c2->left_speed() << ", "
                    << c2->right_speed() << ")";
    }
  }
  EXPECT_EQ(driving_frames, 10);
  EXPECT_EQ(both_right, 10);
}

// A non-cooperative robot crossing from the right: the agent turns away from it.
TEST(AgentProcesses, NonCooperativeObstacleIsAvoided) {
  const int domain = agentDomain(1);
  const auto config = writeAgentConfig("agent_obstacle.yaml");
  Lab lab(domain);
  auto agent = startAgent(1, domain, config);
  ASSERT_TRUE(lab.matched(1));
  lab.goals.write(goalOf(1, 3.0, 0.0));
  // Frames until the agent drives (its goal has arrived); like the head-on test, the first driving
  // frame may precede the obstacle's first state, so the check is on the third one after it.
  std::optional<WheelCommand> last;
  int driving_frames = 0;
  for (int frame = 0; frame < 60 && driving_frames < 3; ++frame) {
    const WallTime capture = std::chrono::system_clock::now();
    lab.states.write(stateOf(9, capture, 0.8, -0.8, std::numbers::pi / 2, 0.0, 0.25, false));
    lab.states.write(stateOf(1, capture, 0.0, 0.0, 0.0, 0.25, 0.0));
    last = lab.commandFor(1, toStamp(capture), 2s);
    ASSERT_TRUE(last) << "frame " << frame;
    if (last->left_speed() != 0.0) ++driving_frames;
    std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
  }
  ASSERT_EQ(driving_frames, 3);
  // Without the obstacle both wheels would be 0.25: it turns (the wheels differ clearly).
  EXPECT_GT(std::abs(last->right_speed() - last->left_speed()), 0.05);
}

// States stop: within stale_after (0.5 s) plus a command period the wheels are zero. Then the
// emergency stop: zero within one command period of being engaged, and driving again once
// released.
TEST(AgentProcesses, StopsOnStaleStateAndOnEmergencyStop) {
  const int domain = agentDomain(2);
  const auto config = writeAgentConfig("agent_stale.yaml");
  Lab lab(domain);
  auto agent = startAgent(1, domain, config);
  ASSERT_TRUE(lab.matched(1));
  lab.goals.write(goalOf(1, 3.0, 0.0));

  auto drive = [&](int frames) {
    std::optional<WheelCommand> last;
    for (int frame = 0; frame < frames; ++frame) {
      const WallTime capture = std::chrono::system_clock::now();
      lab.states.write(stateOf(1, capture, 0.0, 0.0, 0.0, 0.25, 0.0));
      last = lab.commandFor(1, toStamp(capture), 2s);
      std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
    }
    return last;
  };
  auto driving = drive(5);
  ASSERT_TRUE(driving);
  ASSERT_GT(driving->left_speed(), 0.1);

  // Stale: measured from the last state written.
  const auto last_state = std::chrono::steady_clock::now();
  const auto stopped = lab.firstStopAfter(lab.commands.entries().size(), 3s);
  ASSERT_TRUE(stopped);
  const double stop_after_ms = millisecondsBetween(last_state, *stopped);
  std::printf("stale state -> stop after %.0f ms\n", stop_after_ms);
  EXPECT_LT(stop_after_ms, 500.0 + 67.0 + 100.0);
  EXPECT_GT(stop_after_ms, 400.0);

  // Fresh states again: it drives.
  driving = drive(3);
  ASSERT_TRUE(driving);
  EXPECT_GT(driving->left_speed(), 0.1);

  // Emergency stop engaged while states keep coming.
  EmergencyStop engage;
  engage.engaged(true);
  engage.reason("test");
  engage.stamp(nowStamp());
  const auto engaged_at = std::chrono::steady_clock::now();
  const std::size_t before = lab.commands.entries().size();
  lab.estop.write(engage);
  const auto estopped = lab.firstStopAfter(before, 2s);
  ASSERT_TRUE(estopped);
  const double estop_ms = millisecondsBetween(engaged_at, *estopped);
  std::printf("emergency stop -> stop after %.0f ms\n", estop_ms);
  EXPECT_LT(estop_ms, 67.0 + 50.0);
  const auto held = drive(3);
  ASSERT_TRUE(held);
  EXPECT_EQ(held->left_speed(), 0.0);
  EXPECT_EQ(held->right_speed(), 0.0);

  EmergencyStop release;
  release.engaged(false);
  release.stamp(nowStamp());
  lab.estop.write(release);
  // Frames until the release has arrived: the wheels must turn again within a second.
  std::optional<WheelCommand> resumed;
  for (int frame = 0; frame < 15; ++frame) {
    resumed = drive(1);
    ASSERT_TRUE(resumed);
    if (resumed->left_speed() != 0.0) break;
  }
  EXPECT_GT(resumed->left_speed(), 0.1);
}

// One state of the agent's own robot stamped an hour ahead and placing it at its goal: refused
// against the agent's clock and counted; the true states after it keep driving the robot (without
// the bound, the agent believed it had arrived and ignored every true state for the hour).
TEST(AgentProcesses, AStateFromTheFutureDoesNotTakeControl) {
  const int domain = agentDomain(4);
  const auto config = writeAgentConfig("agent_future.yaml");
  Lab lab(domain);
  auto agent = startAgent(1, domain, config);
  ASSERT_TRUE(lab.matched(1));
  lab.goals.write(goalOf(1, 3.0, 0.0));

  // Frames until the agent drives (its goal has arrived).
  std::optional<WheelCommand> last;
  for (int frame = 0; frame < 30 && !(last && last->left_speed() > 0.1); ++frame) {
    const WallTime capture = std::chrono::system_clock::now();
    lab.states.write(stateOf(1, capture, 0.0, 0.0, 0.0, 0.25, 0.0));
    last = lab.commandFor(1, toStamp(capture), 2s);
    std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
  }
  ASSERT_TRUE(last && last->left_speed() > 0.1);

  lab.states.write(stateOf(1, std::chrono::system_clock::now() + std::chrono::hours(1), 3.0, 0.0,
                           0.0, 0.0, 0.0));
  for (int frame = 0; frame < 5; ++frame) {
    std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
    const WallTime capture = std::chrono::system_clock::now();
    lab.states.write(stateOf(1, capture, 0.02 * frame, 0.0, 0.0, 0.25, 0.0));
    const auto command = lab.commandFor(1, toStamp(capture), 2s);
    ASSERT_TRUE(command) << "no command for the true state of frame " << frame;
    EXPECT_GT(command->left_speed(), 0.1) << "frame " << frame;
  }
  // Reported in the next Health, while true states keep coming (once they end, Health reports the
  // robot stopping instead).
  const auto reported = [&] {
    return std::ranges::any_of(lab.health.entries(), [](const auto& entry) {
      return entry.sample.dropped_untimely() == 1 &&
             entry.sample.last_error().find("s ahead of this clock") != std::string::npos;
    });
  };
  for (int frame = 0; frame < 60 && !reported(); ++frame) {
    lab.states.write(stateOf(1, std::chrono::system_clock::now(), 0.1, 0.0, 0.0, 0.25, 0.0));
    std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
  }
  EXPECT_TRUE(reported());
  EXPECT_EQ(lab.health.entries().back().sample.dropped_untimely(), 1U);
}

// A second RobotState writer (another localization, a tool placing phantom robots): the agent
// says so in Health (extra_writers, last_error).
TEST(AgentProcesses, AnExtraRobotStateWriterIsReported) {
  const int domain = agentDomain(5);
  const auto config = writeAgentConfig("agent_extra_writer.yaml");
  Lab lab(domain);
  auto agent = startAgent(1, domain, config);
  ASSERT_TRUE(lab.matched(1));
  Participant intruder(testConfig(domain), "intruder");
  Writer<RobotState> phantom(intruder);
  ASSERT_TRUE(phantom.waitForMatch(1, 20s));
  const auto reports = [&](const std::string& error) {
    return [error](const auto& entries) {
      return std::any_of(entries.begin(), entries.end(), [&](const auto& entry) {
        return entry.sample.extra_writers() == 1 && entry.sample.last_error() == error;
      });
    };
  };
  // Why the wheels stand still comes first: first no state, then no goal.
  ASSERT_TRUE(
      lab.health.waitUntil(reports("robot 1 is not in the states: waiting, wheels stopped"), 5s));
  // Frames at the camera's rate until Health tells the next reason (at most 10 s of them).
  const auto frames_until = [&](const std::string& error) {
    for (int frame = 0; frame < 150; ++frame) {
      lab.states.write(stateOf(1, std::chrono::system_clock::now(), 0.0, 0.0, 0.0, 0.0, 0.0));
      if (lab.health.waitUntil(reports(error), 66ms)) return true;
    }
    return false;
  };
  ASSERT_TRUE(frames_until("robot 1 has no goal (1 Goal writer matched): waiting, wheels stopped"));
  lab.goals.write(goalOf(1, 3.0, 0.0));
  ASSERT_TRUE(frames_until(
      "2 RobotState writers on the domain: another localization or a tool publishes states"));
}

// A stranger floods goals for 1,024 other ids, as many as a reader holds instances
// (max_instances 1024), before the agent starts and all the while: its own goal still gets
// through (its Goal reader keeps only its id) and it drives.
TEST(AgentProcesses, AFloodOfStrangeGoalsDoesNotHideItsOwn) {
  const int domain = agentDomain(6);
  const auto config = writeAgentConfig("agent_goal_flood.yaml");
  Participant stranger(testConfig(domain), "stranger");
  Writer<Goal> strange_goals(stranger);
  const auto flood = [&] {
    for (std::int32_t id = 1000; id < 2024; ++id) strange_goals.write(goalOf(id, 100.0, 100.0));
  };
  flood();
  Lab lab(domain);
  auto agent = startAgent(1, domain, config);
  ASSERT_TRUE(lab.matched(1));
  ASSERT_TRUE(strange_goals.waitForMatch(1, 20s));
  std::atomic<bool> stop{false};
  std::thread flooding([&] {
    while (!stop.load()) flood();
  });
  lab.goals.write(goalOf(1, 3.0, 0.0));
  bool driving = false;
  for (int frame = 0; frame < 75 && !driving; ++frame) {
    const WallTime capture = std::chrono::system_clock::now();
    lab.states.write(stateOf(1, capture, 0.0, 0.0, 0.0, 0.0, 0.0));
    const auto command = lab.commandFor(1, toStamp(capture), 2s);
    driving = command && command->left_speed() > 0.0;
    std::this_thread::sleep_for(66ms);  // the camera's frame period, not synchronisation
  }
  stop.store(true);
  flooding.join();
  EXPECT_TRUE(driving) << "robot 1 never drove towards its goal";
  // None of the strangers' goals reached the agent: they cannot take the place of its own.
  ASSERT_TRUE(lab.health.waitUntil(
      [](const auto& entries) {
        return !entries.empty() && entries.back().sample.samples_received() > 0;
      },
      5s));
  EXPECT_EQ(lab.health.entries().back().sample.dropped_unknown_id(), 0U);
}

// An agent whose robot is not in the states: it publishes zero wheels and says so in Health.
TEST(AgentProcesses, UnknownRobotIdWaitsQuietlyAndReportsIt) {
  const int domain = agentDomain(3);
  const auto config = writeAgentConfig("agent_unknown.yaml");
  Lab lab(domain);
  auto agent = startAgent(42, domain, config);
  ASSERT_TRUE(lab.states.waitForMatch(1, 20s));
  lab.states.write(stateOf(1, std::chrono::system_clock::now(), 0.0, 0.0, 0.0, 0.0, 0.0));
  ASSERT_TRUE(lab.health.waitUntil(
      [](const auto& entries) {
        return std::ranges::any_of(entries, [](const auto& entry) {
          return entry.sample.instance() == "agent_42" &&
                 entry.sample.last_error().find("robot 42 is not in the states") !=
                     std::string::npos &&
                 entry.sample.samples_received() >= 1;
        });
      },
      10s));
  ASSERT_TRUE(lab.commands.waitUntil(
      [](const auto& entries) { return entries.size() >= 3; }, 5s));
  for (const auto& entry : lab.commands.entries()) {
    EXPECT_EQ(entry.sample.robot_id(), 42);
    EXPECT_EQ(entry.sample.left_speed(), 0.0);
    EXPECT_EQ(entry.sample.right_speed(), 0.0);
  }
  EXPECT_FALSE(agent->waitExit(0ms).has_value());  // still running
}

}  // namespace
}  // namespace hrvo::dds::test
