// SPDX-License-Identifier: Apache-2.0
#include "simulator_fuzz_checks.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <variant>

#include "delay_line.h"
#include "hrvo/config/scenario.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/fuzz/fuzz_input.h"
#include "hrvo/oi/command_parser.h"
#include "hrvo/oi/commands.h"
#include "simulator_config.h"
#include "simulator_core.h"

namespace hrvo::simulator::fuzz {
namespace {

using hrvo::fuzz::FuzzInput;
using hrvo::fuzz::Problem;

// Three Creates and a moving obstacle; max_time long enough that the mission never ends here.
constexpr const char* kScenario = R"(
name: fuzz
time_step: 0.0666667
max_time: 1000.0
kinematics: differential_drive
robots:
  - {id: 1, start: [-1.0, -1.0, 0.785398], goal: [1.0, 1.0]}
  - {id: 2, start: [1.0, -1.0, 2.356194], goal: [-1.0, 1.0]}
  - {id: 3, start: [0.0, 1.0, -1.570796], goal: [0.0, -1.0]}
  - {id: 9, start: [0.0, 2.0, 0.0], velocity: [0.1, 0.0], cooperative: false}
)";

// [m/s] the Create's top wheel speed (Open Interface: +-500 mm/s).
constexpr double kMaxWheelSpeed = oi::kMaxWheelSpeedMmS / 1000.0;

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): what broke, then in which field.
Problem problem(std::string_view what, std::string_view which, std::size_t index) {
  std::string text(what);
  text += ": ";
  text += which;
  text += " ";
  text += std::to_string(index);
  return text;
}

bool stopped(const kinematics::WheelSpeeds& w) { return w.left == 0.0 && w.right == 0.0; }

void appendInt16(std::vector<std::uint8_t>& bytes, std::int16_t value) {
  const auto bits = static_cast<std::uint16_t>(value);
  bytes.push_back(static_cast<std::uint8_t>(bits >> 8U));
  bytes.push_back(static_cast<std::uint8_t>(bits & 0xFFU));
}

std::int16_t speed(FuzzInput& in) {
  switch (in.index(6)) {
    case 0:
      return std::numeric_limits<std::int16_t>::min();
    case 1:
      return std::numeric_limits<std::int16_t>::max();
    case 2:
      return static_cast<std::int16_t>(in.flag() ? 501 : -501);
    case 3:
      return static_cast<std::int16_t>(in.u16());
    default:
      return static_cast<std::int16_t>(static_cast<int>(in.index(1001)) - 500);
  }
}

/// What a host might write: a whole command (mode changes, drives with hostile speeds and radii,
/// sensor requests, streams), a command cut short, or any bytes.
std::vector<std::uint8_t> hostBytes(FuzzInput& in) {
  std::vector<std::uint8_t> bytes;
  switch (in.index(10)) {
    case 0:
      bytes = {oi::opcode::kStart};
      break;
    case 1:
      bytes = {in.flag() ? oi::opcode::kSafe : oi::opcode::kFull};
      break;
    case 2:
      bytes = {oi::opcode::kDriveDirect};
      appendInt16(bytes, speed(in));
      appendInt16(bytes, speed(in));
      break;
    case 3: {
      bytes = {oi::opcode::kDrive};
      appendInt16(bytes, speed(in));
      const std::int16_t radii[] = {oi::kDriveRadiusStraight,
                                    oi::kDriveRadiusSpinClockwise,
                                    oi::kDriveRadiusSpinCounterClockwise,
                                    0,
                                    0x7FFF,
                                    2001,
                                    -2001,
                                    static_cast<std::int16_t>(in.u16())};
      appendInt16(bytes, radii[in.index(8)]);
      break;
    }
    case 4:
      bytes = {oi::opcode::kStream, static_cast<std::uint8_t>(in.index(4))};
      for (std::uint8_t k = 0; k < bytes[1]; ++k) bytes.push_back(in.byte());
      break;
    case 5:
      bytes = {in.flag() ? oi::opcode::kSensors : oi::opcode::kPauseResumeStream, in.byte()};
      break;
    case 6:  // a command cut short: the next bytes complete it
      bytes = {in.flag() ? oi::opcode::kDriveDirect : oi::opcode::kDrive};
      for (std::size_t k = in.index(4); k > 0; --k) bytes.push_back(in.byte());
      break;
    default:
      for (std::size_t k = in.index(24); k > 0; --k) bytes.push_back(in.byte());
      break;
  }
  return bytes;
}

/// The robot side's view of one link, kept beside the core: the same delay line and the Open
/// Interface parser, so that the commands each step delivers are known.
struct Mirror {
  explicit Mirror(double latency) : line(latency), parser(oi::Model::kCreate1) {}
  /// True if the chunks due by `t` complete a Drive or Drive Direct.
  bool deliverDrives(double t) {
    bool drive = false;
    for (const TimedBytes& chunk : line.pop(t)) {
      for (const oi::Command& command : parser.feed(chunk.bytes)) {
        drive = drive || std::holds_alternative<oi::cmd::Drive>(command) ||
                std::holds_alternative<oi::cmd::DriveDirect>(command);
      }
    }
    return drive;
  }
  DelayLine line;
  oi::CommandParser parser;
};

const config::Scenario& fuzzScenario() {
  static const config::Scenario scenario = config::parseScenario(kScenario, "fuzz.yaml");
  return scenario;
}

Problem checkWorld(const SimulatorCore& core) {
  for (const world::RobotTruth& robot : core.world().robots()) {
    const bool finite = std::isfinite(robot.pose.x) && std::isfinite(robot.pose.y) &&
                        std::isfinite(robot.pose.theta) && robot.v_W.allFinite() &&
                        std::isfinite(robot.wheels.left) && std::isfinite(robot.wheels.right);
    const auto id = static_cast<std::size_t>(robot.spec.id);
    if (!finite) return problem("a robot of the world is not finite", "robot", id);
    if (std::abs(robot.wheels.left) > kMaxWheelSpeed ||
        std::abs(robot.wheels.right) > kMaxWheelSpeed) {
      return problem("a robot of the world beyond the Create's wheel speed", "robot", id);
    }
  }
  return std::nullopt;
}

}  // namespace

Problem checkSimulatorHostBytes(std::span<const std::uint8_t> input) {
  FuzzInput in(input);
  SimulatorConfig config;
  // No frames are rendered here: the smallest camera, without the noise bank it would draw.
  config.camera.width = 64;
  config.camera.height = 64;
  config.camera.noise_sigma = 0.0;
  config.link.model = oi::Model::kCreate1;
  const double latencies[] = {0.0, 0.05, 0.013};
  config.link.latency = latencies[in.index(3)];
  // The mirror parses as the robot does only when partial commands never time out (as on the
  // real OI); with the timeout, a stopped robot that moves must at least have taken a command.
  const bool exact = in.flag();
  config.link.command_timeout = exact ? 0.0 : 0.25;
  SimulatorCore core(fuzzScenario(), config,
                     in.flag() ? SimulatorCore::Start::kNow : SimulatorCore::Start::kOnRequest);
  std::vector<Mirror> mirrors(core.linkCount(), Mirror(config.link.latency));
  for (int event = 0; event < 400 && !in.empty(); ++event) {
    switch (in.index(8)) {
      case 0:
        core.startMission();
        break;
      case 1: {
        const std::size_t link = in.index(core.linkCount());
        core.dropLink(link);
        mirrors[link].line.clear();
        break;
      }
      case 2:
      case 3:
      case 4: {
        const std::size_t link = in.index(core.linkCount());
        const std::vector<std::uint8_t> bytes = hostBytes(in);
        core.fromHost(link, bytes);
        mirrors[link].line.push(core.time(), bytes);
        break;
      }
      default:
        for (std::size_t steps = in.index(20) + 1; steps > 0; --steps) {
          std::vector<kinematics::WheelSpeeds> before;
          std::vector<std::uint64_t> commands;
          for (std::size_t i = 0; i < core.linkCount(); ++i) {
            before.push_back(core.link(i).robot().wheelSpeeds());
            commands.push_back(core.link(i).robot().stats().commands);
          }
          const double t0 = core.time();
          core.step();
          for (std::size_t i = 0; i < core.linkCount(); ++i) {
            // The core delivers at the clock before and after the step, so does the mirror.
            bool drive = mirrors[i].deliverDrives(t0);
            drive = mirrors[i].deliverDrives(core.time()) || drive;
            (void)core.toHost(i);
            const EmulatedRobot& robot = core.link(i).robot();
            const kinematics::WheelSpeeds& w = robot.wheelSpeeds();
            if (!std::isfinite(w.left) || !std::isfinite(w.right)) {
              return problem("wheel speeds that are not finite", "link", i);
            }
            if (std::abs(w.left) > kMaxWheelSpeed || std::abs(w.right) > kMaxWheelSpeed) {
              return problem("wheel speeds beyond the Create's +-0.5 m/s", "link", i);
            }
            if (stopped(before[i]) && !stopped(w)) {
              if (robot.mode() != oi::OiMode::kSafe && robot.mode() != oi::OiMode::kFull) {
                return problem("a stopped robot moved outside Safe and Full mode", "link", i);
              }
              if (exact ? !drive : robot.stats().commands == commands[i]) {
                return problem("a stopped robot moved without a drive command", "link", i);
              }
            }
          }
          if (Problem p = checkWorld(core)) return p;
        }
        break;
    }
  }
  return checkWorld(core);
}

hrvo::fuzz::Problem checkSimulatorConfigText(std::span<const std::uint8_t> input) {
  constexpr std::string_view kOrigin = "fuzz/simulator.yaml";
  return hrvo::fuzz::checkLoad<config::ConfigError>(kOrigin, [&] {
    (void)parseSimulatorConfig({reinterpret_cast<const char*>(input.data()), input.size()},
                               std::string(kOrigin), HRVO_CONFIG_DIR "/simulator");
  });
}

std::vector<std::string> simulatorConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/simulator/four_corners.yaml"),
          hrvo::fuzz::readText(HRVO_CONFIG_DIR "/simulator/lab_hd.yaml")};
}

}  // namespace hrvo::simulator::fuzz
