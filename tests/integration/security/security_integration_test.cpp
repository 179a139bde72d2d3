// SPDX-License-Identifier: Apache-2.0
// DDS Security with real processes: the secured hrvo-bridge drives emulated robots; legitimate
// agents (security_probe with their lab identity) move them; intruders (no security, a foreign
// CA, another robot's agent, the read-only monitor) neither move a robot nor receive a sample.
// Lab material comes from deploy/security/hrvo-security, made fresh per test process.
//
// Absence is asserted against a legitimate stream running at the same time: the intruder starts
// first, and by the time the legitimate agent's commands have reached the robot the intruder has
// been writing for at least as long.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "child_process.h"
#include "pty_emulated_robot.h"
#include "hrvo/dds/dds.h"

namespace hrvo::security::test {
namespace {

using namespace std::chrono_literals;
using bridge::test::EmulatedRobot;
using dds::test::ChildProcess;
using Env = std::map<std::string, std::string>;
namespace msg = hrvo_msgs::msg;

/// One DDS domain per test: HRVO_SECURITY_TEST_DOMAIN_BASE (default 180) + offset 0..9 (dds
/// 100..120, agent 140.., lab 150..165, simulator 170.., bridge 200..).
int securityTestDomain(int offset) {
  int base = 180;
  if (const char* text = std::getenv("HRVO_SECURITY_TEST_DOMAIN_BASE")) base = std::atoi(text);
  return base + offset;
}

/// Any Drive Direct (right, left) in what the robot received.
bool drove(const EmulatedRobot& robot, std::int16_t right, std::int16_t left) {
  for (const auto& received : robot.commands()) {
    const auto* drive = std::get_if<oi::cmd::DriveDirect>(&received.command);
    if (drive != nullptr && drive->right_mm_s == right && drive->left_mm_s == left) return true;
  }
  return false;
}

auto drives(std::int16_t right, std::int16_t left) {
  return [=](const std::vector<EmulatedRobot::Received>& received) {
    for (const auto& r : received) {
      const auto* drive = std::get_if<oi::cmd::DriveDirect>(&r.command);
      if (drive != nullptr && drive->right_mm_s == right && drive->left_mm_s == left) return true;
    }
    return false;
  };
}

/// Runs hrvo-security; fails the test on a non-zero exit.
void runTool(const std::vector<std::string>& args) {
  std::vector<std::string> argv{HRVO_SECURITY_TOOL};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess tool(argv, {});
  while (tool.readLine(30s)) {
  }
  ASSERT_EQ(tool.waitExit(30s), 0) << "hrvo-security " << args.front();
}

class SecurityIntegration : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("hrvo_security_it_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    lab_ = dir_ / "lab";
    foreign_ = dir_ / "foreign";
    ASSERT_NO_FATAL_FAILURE(
        runTool({"init", lab_.string(), "--robots", "1,2", "--monitor", "--operator"}));
    ASSERT_NO_FATAL_FAILURE(runTool({"init", foreign_.string(), "--robots", "1", "--monitor"}));
  }

  void TearDown() override {
    probes_.clear();
    bridge_.reset();
    telemetry_reader_.reset();
    command_reader_.reset();
    health_reader_.reset();
    monitor_.reset();
    robots_.clear();
    std::error_code error;
    std::filesystem::remove_all(dir_, error);
  }

  [[nodiscard]] dds::ParticipantConfig secured(const std::filesystem::path& lab,
                                               const std::string& identity) const {
    dds::ParticipantConfig config{HRVO_DDS_QOS_FILE, "hrvo_default", domain_};
    config.security = dds::SecurityConfig{true, lab, identity};
    return config;
  }

  static Env securedEnv(const std::filesystem::path& lab, const std::string& identity) {
    return {{"HRVO_DDS_SECURITY_DIR", lab.string()}, {"HRVO_DDS_IDENTITY", identity}};
  }

  /// The secured bridge on robots 1 and 2 (emulated), and the test's read-only monitor reading
  /// telemetry and health; returns once the bridge reports both robots in Safe mode.
  void startBridge(int domain_offset) {
    domain_ = securityTestDomain(domain_offset);
    std::string yaml = "dds: {profiles_file: " + std::string(HRVO_DDS_QOS_FILE) +
                       ", domain_id: " + std::to_string(domain_) +
                       ", security: {enabled: true, dir: " + lab_.string() +
                       ", identity: bridge}}\nrobots:\n";
    for (int id : {1, 2}) {
      const auto link = dir_ / ("robot" + std::to_string(id));
      robots_.push_back(std::make_unique<EmulatedRobot>(link, oi::Model::kCreate2));
      yaml += "  - {id: " + std::to_string(id) + ", device: " + link.string() +
              ", model: create2, max_wheel_speed: 0.5}\n";
    }
    const auto config = dir_ / "bridge.yaml";
    std::ofstream(config) << yaml;

    monitor_ = std::make_unique<dds::Participant>(secured(lab_, "monitor"), "monitor");
    telemetry_reader_ = std::make_unique<dds::Reader<msg::RobotTelemetry>>(
        *monitor_, [this](const msg::RobotTelemetry& t, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          if (t.oi_mode() == msg::RobotTelemetry_Constants::OI_MODE_SAFE) {
            safe_.insert(t.robot_id());
          }
          changed_.notify_all();
        });
    dds::ReaderOptions all_robots;
    all_robots.partitions = {std::string(dds::kAllRobotsPartition)};
    command_reader_ = std::make_unique<dds::Reader<msg::WheelCommand>>(
        *monitor_,
        [this](const msg::WheelCommand& c, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          commands_seen_.insert(
              {c.robot_id(), static_cast<int>(std::lround(c.left_speed() * 1000))});
          changed_.notify_all();
        },
        dds::ReaderEvents{}, all_robots);
    health_reader_ = std::make_unique<dds::Reader<msg::Health>>(
        *monitor_, [this](const msg::Health& h, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          if (h.service() == "bridge") bridge_dropped_unknown_id_ = h.dropped_unknown_id();
          changed_.notify_all();
        });
    bridge_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{HRVO_BRIDGE_PATH, "--config", config.string()}, Env{});
    ASSERT_TRUE(telemetry_reader_->waitForMatch(1, 20s)) << "the bridge's telemetry writer";
    std::unique_lock lock(mutex_);
    ASSERT_TRUE(changed_.wait_for(lock, 20s, [&] { return safe_.size() == 2; }))
        << "the bridge never reported both robots in Safe";
  }

  /// Starts security_probe on the test's domain; `env` adds the identity (none: unsecured).
  ChildProcess& startProbe(std::vector<std::string> args, Env env) {
    std::vector<std::string> argv{SECURITY_PROBE_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    env["HRVO_DDS_DOMAIN"] = std::to_string(domain_);
    env["HRVO_DDS_PROFILES_FILE"] = HRVO_DDS_QOS_FILE;
    probes_.push_back(std::make_unique<ChildProcess>(argv, env));
    return *probes_.back();
  }

  /// Waits for the probe's first status line (WRITING, LISTENING or DENIED) and expects it to be
  /// `expected`. Fast DDS logs to the same stdout from its own thread, so a status may follow
  /// the start of one of its lines (its error on the denied writer is written just before).
  static void expectLine(ChildProcess& probe, const std::string& expected) {
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto line = probe.readLine(20s);
      if (!line) {
        // Say how the probe ended: a crash (128 + signal) is not a denial.
        const std::optional<int> code = probe.waitExit(5s);
        FAIL() << "no status line from the probe; it "
               << (code ? "exited with " + std::to_string(*code) : std::string("still runs"));
      }
      for (const char* status : {"WRITING", "LISTENING", "DENIED"}) {
        const std::size_t at = line->find(status);
        if (at != std::string::npos) {
          ASSERT_EQ(line->substr(at, expected.size()), expected) << *line;
          return;
        }
      }
    }
    FAIL() << "no status line from the probe within 20 s";
  }

  /// Starts the legitimate agent `identity` writing `speed` for `robot` in its partition, and waits
  /// until the robot receives that Drive Direct. Fast DDS 2.9 with Security sometimes leaves one
  /// endpoint pair unmatched for good (the lab starts such a run again, lab_runner); so does this:
  /// a probe whose commands have not arrived after 15 s is replaced by a new participant, three
  /// attempts at most. Returns the attempts used, 0 if the robot was never driven.
  int driveAs(const std::string& identity, int robot, double speed) {
    const auto mm_s = static_cast<std::int16_t>(std::lround(speed * 1000));
    for (int attempt = 1; attempt <= 3; ++attempt) {
      ChildProcess& agent =
          startProbe({"command", "--robot", std::to_string(robot), "--speed", std::to_string(speed),
                      "--partition", dds::robotPartition(robot)},
                     securedEnv(lab_, identity));
      expectLine(agent, "WRITING");
      if (::testing::Test::HasFatalFailure()) return 0;
      if (robots_[robot - 1]->waitFor(drives(mm_s, mm_s), 15s)) {
        if (attempt > 1) RecordProperty("handshake_retries", attempt - 1);
        return attempt;
      }
      const std::lock_guard lock(mutex_);
      std::cout << identity << " attempt " << attempt << ": robot " << robot
                << " not driven within 15 s; the monitor "
                << (commands_seen_.contains({robot, mm_s}) ? "saw" : "did not see")
                << " its commands\n";
    }
    return 0;
  }

  /// Stops a `listen` probe and returns how many samples it received.
  static long stopListener(ChildProcess& probe) {
    probe.signal(SIGTERM);
    while (const auto line = probe.readLine(10s)) {
      const std::size_t at = line->find("RECEIVED ");  // after a Fast DDS log, as above
      if (at != std::string::npos) return std::stol(line->substr(at + 9));
    }
    ADD_FAILURE() << "the listener printed no RECEIVED line";
    return -1;
  }

  /// The intruders write robot 1 at 0.3 m/s (in its partition and the default one) and listen;
  /// then agent-1 drives robot 1 at 0.1 m/s. Robot 1 must see only 0.1 m/s; the intruders'
  /// listeners must have received nothing, while the monitor saw the bridge's telemetry.
  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): who writes, then who listens.
  void expectIntrudersIgnored(const Env& writer_env, const Env& listener_env) {
    ChildProcess& in_partition = startProbe(
        {"command", "--robot", "1", "--speed", "0.3", "--partition", "robot_1"}, writer_env);
    ChildProcess& in_default =
        startProbe({"command", "--robot", "1", "--speed", "0.3"}, writer_env);
    ChildProcess& listener = startProbe({"listen"}, listener_env);
    ASSERT_NO_FATAL_FAILURE(expectLine(in_partition, "WRITING"));
    ASSERT_NO_FATAL_FAILURE(expectLine(in_default, "WRITING"));
    ASSERT_NO_FATAL_FAILURE(expectLine(listener, "LISTENING"));

    // Left and right 0.1 m/s -> Drive Direct (100, 100) mm/s.
    ASSERT_GT(driveAs("agent-1", 1, 0.1), 0) << "agent-1 never drove robot 1";
    EXPECT_FALSE(drove(*robots_[0], 300, 300)) << "an intruder drove robot 1";
    EXPECT_FALSE(drove(*robots_[1], 300, 300)) << "an intruder drove robot 2";
    {
      // The monitor reads every robot's partition: it sees agent-1, never an intruder.
      std::unique_lock lock(mutex_);
      EXPECT_TRUE(changed_.wait_for(lock, 10s, [&] {
        return commands_seen_.contains({1, 100});
      })) << "the monitor never saw agent-1's commands";
      EXPECT_EQ(commands_seen_.count({1, 300}), 0U) << "the monitor saw an intruder's command";
    }
    EXPECT_EQ(stopListener(listener), 0) << "an intruder received samples";
  }

  std::filesystem::path dir_;
  std::filesystem::path lab_;
  std::filesystem::path foreign_;
  int domain_ = 0;
  std::vector<std::unique_ptr<EmulatedRobot>> robots_;
  std::unique_ptr<dds::Participant> monitor_;
  std::unique_ptr<dds::Reader<msg::RobotTelemetry>> telemetry_reader_;
  std::unique_ptr<dds::Reader<msg::WheelCommand>> command_reader_;
  std::unique_ptr<dds::Reader<msg::Health>> health_reader_;
  std::unique_ptr<ChildProcess> bridge_;
  std::vector<std::unique_ptr<ChildProcess>> probes_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::set<int> safe_;
  std::set<std::pair<int, int>> commands_seen_;  // (robot_id, left speed [mm/s])
  std::uint64_t bridge_dropped_unknown_id_ = 0;
};

TEST_F(SecurityIntegration, UnauthenticatedParticipantMovesNoRobotAndReceivesNothing) {
  ASSERT_NO_FATAL_FAILURE(startBridge(0));
  expectIntrudersIgnored(Env{}, Env{});
}

TEST_F(SecurityIntegration, ForeignCaParticipantMovesNoRobotAndReceivesNothing) {
  ASSERT_NO_FATAL_FAILURE(startBridge(1));
  expectIntrudersIgnored(securedEnv(foreign_, "agent-1"), securedEnv(foreign_, "monitor"));
}

TEST_F(SecurityIntegration, AgentOneCannotCommandRobotTwo) {
  ASSERT_NO_FATAL_FAILURE(startBridge(2));
  // Robot 2's partition is not granted to agent-1: its writer is refused.
  ChildProcess& denied =
      startProbe({"command", "--robot", "2", "--speed", "0.3", "--partition", "robot_2"},
                 securedEnv(lab_, "agent-1"));
  ASSERT_NO_FATAL_FAILURE(expectLine(denied, "DENIED"));
  EXPECT_EQ(denied.waitExit(10s), 4);
  // Robot 2's id in agent-1's own partition, and in the default partition: the bridge reads only
  // robot_<id> partitions and drops an id that is not the partition's robot.
  ChildProcess& wrong_id =
      startProbe({"command", "--robot", "2", "--speed", "0.3", "--partition", "robot_1"},
                 securedEnv(lab_, "agent-1"));
  ChildProcess& default_partition =
      startProbe({"command", "--robot", "2", "--speed", "0.3"}, securedEnv(lab_, "agent-1"));
  ASSERT_NO_FATAL_FAILURE(expectLine(wrong_id, "WRITING"));
  ASSERT_NO_FATAL_FAILURE(expectLine(default_partition, "WRITING"));
  {
    std::unique_lock lock(mutex_);
    ASSERT_TRUE(changed_.wait_for(lock, 20s, [&] { return bridge_dropped_unknown_id_ > 0; }))
        << "the bridge never counted agent-1's commands for robot 2 as dropped";
  }
  ASSERT_GT(driveAs("agent-2", 2, 0.1), 0) << "agent-2 never drove robot 2";
  EXPECT_FALSE(drove(*robots_[1], 300, 300)) << "agent-1 drove robot 2";
}

TEST_F(SecurityIntegration, ReadOnlyMonitorCannotPublish) {
  domain_ = securityTestDomain(3);
  ChildProcess& command =
      startProbe({"command", "--robot", "1", "--speed", "0.3", "--partition", "robot_1"},
                 securedEnv(lab_, "monitor"));
  ASSERT_NO_FATAL_FAILURE(expectLine(command, "DENIED"));
  EXPECT_EQ(command.waitExit(10s), 4);
  // In process as well, on every topic of the lab.
  dds::Participant monitor(secured(lab_, "monitor"), "monitor");
  dds::WriterOptions robot_1;
  robot_1.partitions = {dds::robotPartition(1)};
  EXPECT_THROW(dds::Writer<msg::WheelCommand>(monitor, {}, robot_1), dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::WheelCommand>{monitor}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::RobotState>{monitor}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::Goal>{monitor}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::CameraFrame>{monitor}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::RobotTelemetry>{monitor}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::Health>{monitor}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::EmergencyStop>{monitor}, dds::DdsError);
  // It may read everything, WheelCommand of all robots included.
  dds::ReaderOptions all_robots;
  all_robots.partitions = {std::string(dds::kAllRobotsPartition)};
  EXPECT_NO_THROW(dds::Reader<msg::WheelCommand>(
      monitor, [](const msg::WheelCommand&, const dds::SampleInfo&) {}, {}, all_robots));
  EXPECT_NO_THROW(
      dds::Reader<msg::RobotState>(monitor, [](const msg::RobotState&, const dds::SampleInfo&) {}));
}

// hrvo-ctl under the operator identity: the secured bridge takes its e-stop; the monitor's
// identity may not write one (one line, exit 1); the operator may not drive a robot.
TEST_F(SecurityIntegration, TheOperatorMayStopTheRobotsButNotDriveThem) {
  ASSERT_NO_FATAL_FAILURE(startBridge(6));
  const auto config = dir_ / "ctl.yaml";
  std::ofstream(config) << "dds: {profiles_file: " << HRVO_DDS_QOS_FILE
                        << ", domain_id: " << domain_ << ", security: {enabled: true, dir: "
                        << lab_.string() << ", identity: operator}}\n";
  const auto ctl = [&](const std::string& identity) {
    // Its own lines, stderr too, among Fast DDS's log lines.
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{"/bin/sh", "-c", R"(exec "$0" "$@" 2>&1)", HRVO_CTL_PATH,
                                 "--config", config.string(), "--timeout", "20", "estop", "engage"},
        Env{{"HRVO_DDS_IDENTITY", identity}});
  };
  const auto ctl_line = [](ChildProcess& process) {
    std::string said;
    while (const auto line = process.readLine(30s)) {
      if (line->rfind("hrvo-ctl: ", 0) == 0) said = *line;
    }
    return said;
  };
  auto operator_ctl = ctl("operator");
  const std::string engaged = ctl_line(*operator_ctl);
  EXPECT_EQ(operator_ctl->waitExit(10s), 0) << engaged;
  EXPECT_NE(engaged.find("emergency stop engaged: acknowledged by 1 reader(s) on domain " +
                         std::to_string(domain_) + " (secured)"),
            std::string::npos)
      << engaged;
  auto monitor_ctl = ctl("monitor");
  const std::string refused = ctl_line(*monitor_ctl);
  EXPECT_EQ(monitor_ctl->waitExit(10s), 1) << refused;
  EXPECT_NE(refused.find("cannot create a data writer on rt/hrvo/emergency_stop"),
            std::string::npos)
      << refused;

  dds::Participant operator_participant(secured(lab_, "operator"), "operator");
  dds::WriterOptions robot_1;
  robot_1.partitions = {dds::robotPartition(1)};
  EXPECT_THROW(dds::Writer<msg::WheelCommand>(operator_participant, {}, robot_1), dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::RobotState>{operator_participant}, dds::DdsError);
  EXPECT_NO_THROW(dds::Writer<msg::Goal>{operator_participant});
  EXPECT_NO_THROW(dds::Writer<msg::EmergencyStop>{operator_participant});
}

TEST_F(SecurityIntegration, AgentWritesOnlyInItsOwnPartition) {
  domain_ = securityTestDomain(5);
  dds::Participant agent(secured(lab_, "agent-1"), "agent_1");
  const auto in = [](const std::string& partition) {
    dds::WriterOptions options;
    options.partitions = {partition};
    return options;
  };
  EXPECT_NO_THROW(dds::Writer<msg::WheelCommand>(agent, {}, in("robot_1")));
  // A pattern would match every robot's partition at the bridge: refused like another robot's.
  for (const char* partition : {"robot_2", "robot_*", "robot_?", "*", "robot_[12]"}) {
    EXPECT_THROW(dds::Writer<msg::WheelCommand>(agent, {}, in(partition)), dds::DdsError)
        << partition;
  }
  EXPECT_THROW(dds::Writer<msg::RobotState>{agent}, dds::DdsError);
  EXPECT_THROW(dds::Writer<msg::Goal>{agent}, dds::DdsError);
  EXPECT_NO_THROW(dds::Writer<msg::Health>{agent});
}

TEST_F(SecurityIntegration, MissingIdentityFilesAreNamed) {
  domain_ = securityTestDomain(4);
  try {
    dds::Participant participant(secured(lab_, "agent-7"), "agent_7");
    FAIL() << "no error";
  } catch (const dds::DdsError& error) {
    std::string expected = "security: identity 'agent-7': missing ";
    expected += (lab_ / "identities" / "agent-7" / "cert.pem").string();
    expected += " (create it with deploy/security/hrvo-security)";
    EXPECT_EQ(error.what(), expected);
  }
}

}  // namespace
}  // namespace hrvo::security::test
