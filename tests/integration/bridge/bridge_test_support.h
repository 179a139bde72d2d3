// SPDX-License-Identifier: Apache-2.0
#pragma once

// Fixture of the bridge integration tests: emulated robots on ptys, a YAML pointing at them,
// the real hrvo-bridge process, and the test's DDS endpoints (an agent's WheelCommand writer, an
// operator's EmergencyStop writer, a RobotTelemetry reader).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <thread>

#include "child_process.h"
#include "pty_emulated_robot.h"
#include "hrvo/dds/dds.h"

namespace hrvo::bridge::test {

using namespace std::chrono_literals;
namespace msg = hrvo_msgs::msg;
using Clock = std::chrono::steady_clock;

/// One DDS domain per test (base HRVO_BRIDGE_TEST_DOMAIN_BASE, default 200, offsets 0..9, 20..22; the
/// other integration tests use 100..120 (dds), 140.. (agent), 170.. (simulator)), so that
/// `ctest -j` can run them side by side.
inline int bridgeTestDomain(int offset) {
  int base = 200;
  if (const char* text = std::getenv("HRVO_BRIDGE_TEST_DOMAIN_BASE")) base = std::atoi(text);
  return base + offset;
}

inline double msBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

/// Every RobotTelemetry sample with its arrival time, and a bounded wait.
class TelemetryLog {
 public:
  struct Entry {
    msg::RobotTelemetry sample;
    Clock::time_point arrival;
  };
  void add(const msg::RobotTelemetry& sample) {
    {
      const std::lock_guard lock(mutex_);
      entries_.push_back({sample, Clock::now()});
    }
    changed_.notify_all();
  }
  /// Waits for a sample of `robot_id`, arrived at or after `since`, that satisfies `match`.
  std::optional<Entry> waitFor(int robot_id,
                               const std::function<bool(const msg::RobotTelemetry&)>& match,
                               std::chrono::milliseconds timeout,
                               Clock::time_point since = Clock::time_point{}) {
    std::unique_lock lock(mutex_);
    std::optional<Entry> found;
    changed_.wait_for(lock, timeout, [&] {
      for (const Entry& e : entries_) {
        if (e.sample.robot_id() == robot_id && e.arrival >= since && match(e.sample)) {
          found = e;
          return true;
        }
      }
      return false;
    });
    return found;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Entry> entries_;
};

/// The bridge's latest Health sample, read on the test's participant, and a bounded wait.
class LatestHealth {
 public:
  explicit LatestHealth(dds::Participant& participant)
      : reader_(participant, [this](const msg::Health& sample, const dds::SampleInfo&) {
          {
            const std::lock_guard lock(mutex_);
            latest_ = sample;
          }
          changed_.notify_all();
        }) {}
  /// The first sample that satisfies `match` within `timeout`.
  std::optional<msg::Health> waitFor(const std::function<bool(const msg::Health&)>& match,
                                     std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    const bool found = changed_.wait_for(lock, timeout, [&] { return latest_ && match(*latest_); });
    return found ? latest_ : std::nullopt;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<msg::Health> latest_;
  dds::Reader<msg::Health> reader_;  // last: its callback uses the members above
};

/// An agent publishing WheelCommands for one robot at 15 Hz on its own thread (pacing, not
/// synchronisation).
class Agent {
 public:
  Agent(dds::Writer<msg::WheelCommand>& writer, int robot_id) : writer_(writer), id_(robot_id) {}
  ~Agent() { stop(); }
  void start(double left, double right) {
    stop();
    longest_gap_ = {};
    last_publish_ = {};
    running_ = true;
    thread_ = std::thread([this, left, right] {
      auto next = Clock::now();
      while (running_) {
        publish(left, right);
        next += std::chrono::microseconds(66'667);
        std::this_thread::sleep_until(next);
      }
    });
  }
  /// Stops publishing; returns when the last command was written.
  Clock::time_point stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    return last_publish_;
  }
  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): left, then right, as WheelCommand.
  void publish(double left, double right) {
    msg::WheelCommand c;
    c.robot_id(id_);
    c.stamp(dds::nowStamp());
    c.sequence_number(sequence_++);
    c.left_speed(left);
    c.right_speed(right);
    writer_.write(c);
    const Clock::time_point now = Clock::now();
    if (last_publish_ != Clock::time_point{}) longest_gap_ = std::max(longest_gap_, now - last_publish_);
    last_publish_ = now;
  }
  /// The longest pause between two commands since start(): on a loaded machine this thread can be
  /// descheduled for longer than the bridge's deadline, and then an early stop is right.
  [[nodiscard]] Clock::duration longestGap() const { return longest_gap_; }

 private:
  dds::Writer<msg::WheelCommand>& writer_;
  int id_;
  std::uint32_t sequence_ = 0;
  std::atomic<bool> running_{false};
  std::thread thread_;
  Clock::time_point last_publish_{};
  Clock::duration longest_gap_{};
};

struct RobotSpec {
  int id;
  oi::Model model;
  double max_wheel_speed = 0.5;
  oi::OiModeEncoding encoding = oi::OiModeEncoding::kSpec;
};

class BridgeFixture : public ::testing::Test {
 protected:
  /// Creates the robots, writes the YAML, starts hrvo-bridge and the test's endpoints.
  void start(int domain_offset, const std::vector<RobotSpec>& robots,
             const std::string& extra_yaml = "") {
    domain_ = bridgeTestDomain(domain_offset);
    dir_ = std::filesystem::temp_directory_path() /
           ("hrvo_bridge_it_" + std::to_string(getpid()) + "_" + std::to_string(domain_));
    std::filesystem::create_directories(dir_);
    std::string yaml = "dds: {profiles_file: " + std::string(HRVO_DDS_QOS_FILE) +
                       ", domain_id: " + std::to_string(domain_) + "}\n" + extra_yaml +
                       "robots:\n";
    for (const RobotSpec& r : robots) {
      const auto link = dir_ / ("robot" + std::to_string(r.id));
      robots_.push_back(std::make_unique<EmulatedRobot>(link, r.model, r.encoding));
      yaml += "  - {id: " + std::to_string(r.id) + ", device: " + link.string() + ", model: " +
              (r.model == oi::Model::kCreate1 ? "create1" : "create2") +
              ", max_wheel_speed: " + std::to_string(r.max_wheel_speed) + "}\n";
    }
    config_path_ = dir_ / "bridge.yaml";
    std::ofstream(config_path_) << yaml;

    participant_ = std::make_unique<dds::Participant>(
        dds::ParticipantConfig{HRVO_DDS_QOS_FILE, "hrvo_default", domain_}, "bridge_test");
    commands_ = std::make_unique<dds::Writer<msg::WheelCommand>>(*participant_);
    estop_ = std::make_unique<dds::Writer<msg::EmergencyStop>>(*participant_);
    telemetry_reader_ = std::make_unique<dds::Reader<msg::RobotTelemetry>>(
        *participant_,
        [this](const msg::RobotTelemetry& s, const dds::SampleInfo&) { telemetry_.add(s); });
    for (const RobotSpec& r : robots) agents_.push_back(std::make_unique<Agent>(*commands_, r.id));

    bridge_ = std::make_unique<dds::test::ChildProcess>(
        std::vector<std::string>{HRVO_BRIDGE_PATH, "--config", config_path_.string()},
        std::map<std::string, std::string>{});
    ASSERT_TRUE(commands_->waitForMatch(1, 15s)) << "the bridge's WheelCommand reader";
    ASSERT_TRUE(telemetry_reader_->waitForMatch(1, 15s)) << "the bridge's telemetry writer";
  }

  void TearDown() override {
    agents_.clear();
    bridge_.reset();
    telemetry_reader_.reset();
    estop_.reset();
    commands_.reset();
    participant_.reset();
    robots_.clear();
    std::error_code error;
    std::filesystem::remove_all(dir_, error);
  }

  /// Waits until robot `index` is in Safe mode per telemetry.
  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a slot of robots_, then its robot id.
  void waitUntilSafe(std::size_t index, int robot_id) {
    ASSERT_TRUE(telemetry_.waitFor(robot_id, [](const msg::RobotTelemetry& t) {
      return t.oi_mode() == msg::RobotTelemetry_Constants::OI_MODE_SAFE &&
             t.link_state() == msg::RobotTelemetry_Constants::LINK_UP;
    }, 10s)) << "robot " << robot_id << " never reported Safe";
    ASSERT_EQ(robots_[index]->mode(), oi::OiMode::kSafe);
  }

  /// Starts the bridge with robots 1 (Create 2) and 2 (Create 1), both in Safe and driving:
  /// robot 1 at 0.2 m/s, robot 2 at 0.3 m/s on both wheels.
  void startTwoRobotsDriving(int domain_offset);

  void setEmergencyStop(bool engaged) {
    msg::EmergencyStop s;
    s.engaged(engaged);
    s.reason("bridge_test");
    s.stamp(dds::nowStamp());
    estop_->write(s);
  }

  int domain_ = 0;
  std::filesystem::path dir_;
  std::filesystem::path config_path_;
  std::vector<std::unique_ptr<EmulatedRobot>> robots_;
  TelemetryLog telemetry_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Writer<msg::WheelCommand>> commands_;
  std::unique_ptr<dds::Writer<msg::EmergencyStop>> estop_;
  std::unique_ptr<dds::Reader<msg::RobotTelemetry>> telemetry_reader_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::unique_ptr<dds::test::ChildProcess> bridge_;
};

/// When Drive Direct (right, left) arrived at or after `since`, in order of arrival.
inline std::vector<Clock::time_point> driveTimes(
    const std::vector<EmulatedRobot::Received>& received, std::int16_t right, std::int16_t left,
    Clock::time_point since) {
  std::vector<Clock::time_point> times;
  for (const auto& r : received) {
    const auto* d = std::get_if<oi::cmd::DriveDirect>(&r.command);
    if (d != nullptr && r.time >= since && d->right_mm_s == right && d->left_mm_s == left) {
      times.push_back(r.time);
    }
  }
  return times;
}

/// A predicate on received commands: some Drive Direct (right, left) arrived after `since`.
inline auto driveAfter(std::int16_t right, std::int16_t left, Clock::time_point since = {}) {
  return [=](const std::vector<EmulatedRobot::Received>& received) {
    return !driveTimes(received, right, left, since).empty();
  };
}

/// The time of the first Drive Direct (right, left) after `since`.
inline std::optional<Clock::time_point> firstDrive(const EmulatedRobot& robot, std::int16_t right,
                                                   std::int16_t left, Clock::time_point since) {
  const std::vector<Clock::time_point> times = driveTimes(robot.commands(), right, left, since);
  return times.empty() ? std::nullopt : std::optional(times.front());
}

/// The time of the last Drive Direct (right, left) after `since`.
inline std::optional<Clock::time_point> lastDrive(const EmulatedRobot& robot, std::int16_t right,
                                                  std::int16_t left, Clock::time_point since) {
  const std::vector<Clock::time_point> times = driveTimes(robot.commands(), right, left, since);
  return times.empty() ? std::nullopt : std::optional(times.back());
}

inline void BridgeFixture::startTwoRobotsDriving(int domain_offset) {
  start(domain_offset, {{1, oi::Model::kCreate2}, {2, oi::Model::kCreate1}});
  ASSERT_NO_FATAL_FAILURE(waitUntilSafe(0, 1));
  ASSERT_NO_FATAL_FAILURE(waitUntilSafe(1, 2));
  agents_[0]->start(0.2, 0.2);
  agents_[1]->start(0.3, 0.3);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200), 5s));
  ASSERT_TRUE(robots_[1]->waitFor(driveAfter(300, 300), 5s));
}

}  // namespace hrvo::bridge::test
