// SPDX-License-Identifier: Apache-2.0
#include "bridge_fuzz_checks.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <string_view>

#include "bridge_config.h"
#include "bridge_core.h"
#include "hrvo/dds/error.h"
#include "hrvo/fuzz/fuzz_input.h"
#include "hrvo/oi/commands.h"
#include "link_test_util.h"

namespace hrvo::bridge::fuzz {
namespace {

using namespace std::chrono_literals;
using hrvo::fuzz::FuzzInput;
using hrvo::fuzz::Problem;

constexpr std::string_view kOrigin = "fuzz/bridge.yaml";

Problem problem(std::string_view what, int robot = -1) {
  std::string text(what);
  if (robot >= 0) {
    text += " (robot ";
    text += std::to_string(robot);
    text += ')';
  }
  return text;
}

/// A stamp the node can make from a DDS Time (int32 seconds): unset, recent, in the past, in the
/// future, near either end of the representable range, or repeated.
std::optional<WallTime> randomStamp(FuzzInput& in, WallTime wall_now,
                                    std::optional<WallTime> last) {
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<WallTime::duration>(std::chrono::duration<double>(s));
  };
  switch (in.index(8)) {
    case 0:
      return std::nullopt;
    case 1:
      return wall_now - seconds(in.uniform(1.0, 1e6));
    case 2:
      return wall_now + seconds(in.uniform(0.0, 1e8));
    case 3:
      return WallTime{} + seconds(in.flag() ? -2147483648.0 : 2147483647.0);
    case 4:
      return last ? *last : wall_now;
    default:
      return wall_now - seconds(in.uniform(-0.05, 0.5));
  }
}

}  // namespace

Problem checkBridgeCommands(std::span<const std::uint8_t> input) {
  FuzzInput in(input);
  const std::vector<RobotConfig> robots = {test::testRobot(1, oi::Model::kCreate2, 0.4),
                                           test::testRobot(2, oi::Model::kCreate1, 0.5)};
  LinkTiming timing;
  timing.link_timeout = std::chrono::hours(1);  // robot 1 stays up, robot 2 in its handshake
  timing.handshake_timeout = std::chrono::hours(1);
  BridgeCore core(robots, timing);
  Time now = test::kT0;
  WallTime wall_now = WallTime{} + std::chrono::seconds(1'700'000'000);
  core.tick(now);
  for (RobotLink& link : core.links()) {
    link.takeActions();
    link.onOpened(now);
  }
  now = test::bringUp(*core.link(1), now + 1ms);
  if (core.link(1)->phase() != Phase::kActive) return problem("robot 1 did not come up");

  std::array<oi::CommandParser, 2> wires{oi::CommandParser(oi::Model::kCreate2),
                                         oi::CommandParser(oi::Model::kCreate1)};
  std::array<std::optional<Setpoint>, 2> accepted;  // since the last emergency-stop change
  std::array<std::optional<WallTime>, 2> last_stamp;
  bool estop = false;
  for (int event = 0; event < 400 && !in.empty(); ++event) {
    switch (in.index(5)) {
      case 0:
      case 1: {
        const bool hostile = in.flag();
        CommandSample sample;
        sample.robot_id = hostile ? in.id(1, 2) : 1 + static_cast<int>(in.index(2));
        const std::size_t slot = sample.robot_id == 2 ? 1 : 0;
        sample.stamp = hostile ? randomStamp(in, wall_now, last_stamp[slot])
                               : wall_now - std::chrono::milliseconds(in.index(100));
        sample.sequence_number = in.u32();
        sample.left_speed = hostile ? in.number(-0.5, 0.5) : in.uniform(-0.6, 0.6);
        sample.right_speed = hostile ? in.number(-0.5, 0.5) : in.uniform(-0.6, 0.6);
        const InputCounters before = core.counters();
        const CommandVerdict verdict = core.onCommand(now, wall_now, sample);
        const InputCounters& after = core.counters();
        const bool known = sample.robot_id == 1 || sample.robot_id == 2;
        const bool finite = std::isfinite(sample.left_speed) && std::isfinite(sample.right_speed);
        if (after.samples_received != before.samples_received + 1) {
          return problem("a command was not counted");
        }
        if (verdict == CommandVerdict::kAccepted) {
          if (!known || !finite || !sample.stamp) {
            return problem("accepted an unknown robot, a non-finite speed or an unset stamp");
          }
          if (last_stamp[slot] && *sample.stamp <= *last_stamp[slot]) {
            return problem("accepted a stamp that does not move forward", sample.robot_id);
          }
          last_stamp[slot] = sample.stamp;
          accepted[slot] = Setpoint{sample.left_speed, sample.right_speed};
        } else {
          const std::uint64_t dropped_before = before.dropped_not_finite +
                                               before.dropped_out_of_range +
                                               before.dropped_unknown_id + before.dropped_stale +
                                               before.dropped_untimely;
          const std::uint64_t dropped_after = after.dropped_not_finite + after.dropped_out_of_range +
                                              after.dropped_unknown_id + after.dropped_stale +
                                              after.dropped_untimely;
          if (dropped_after != dropped_before + 1) {
            return problem("a dropped command was not counted");
          }
        }
        break;
      }
      case 2: {
        now += std::chrono::milliseconds(in.index(60));
        wall_now += std::chrono::milliseconds(in.index(60));
        core.link(1)->onBytes(now, test::frame(oi::encodeOiMode(oi::OiMode::kSafe,
                                                                oi::OiModeEncoding::kSpec)));
        core.tick(now);
        break;
      }
      case 3: {
        const bool engage = in.index(3) == 0;
        if (engage != estop) accepted = {};  // released: drive again only on a newer command
        estop = engage;
        core.setEmergencyStop(now, engage);
        break;
      }
      default:
        wall_now -= std::chrono::milliseconds(in.index(200));  // the wall clock steps back
        break;
    }
    for (std::size_t slot = 0; slot < 2; ++slot) {
      RobotLink& link = core.links()[slot];
      link.takeActions();
      link.takeTelemetry();
      link.takeMessages();
      const std::vector<std::uint8_t> bytes = test::drainBytes(link);
      const int robot = link.config().id;
      for (const oi::Command& command : wires[slot].feed(bytes)) {
        const auto* drive = std::get_if<oi::cmd::DriveDirect>(&command);
        if (drive == nullptr || (drive->right_mm_s == 0 && drive->left_mm_s == 0)) continue;
        const int limit = static_cast<int>(std::lround(link.config().max_wheel_speed * 1000.0));
        if (std::abs(drive->right_mm_s) > limit || std::abs(drive->left_mm_s) > limit) {
          return problem("a drive beyond max_wheel_speed", robot);
        }
        if (estop) return problem("a drive under emergency stop", robot);
        if (slot == 1) return problem("a drive to a robot that is not in Safe mode", robot);
        if (!accepted[slot]) return problem("a drive without an accepted command", robot);
        const auto expected = oi::encodeDriveDirect(accepted[slot]->right_speed,
                                                    accepted[slot]->left_speed,
                                                    link.config().max_wheel_speed);
        if (expected != oi::encodeDriveDirectMmS(drive->right_mm_s, drive->left_mm_s)) {
          return problem("a drive that is not the last accepted command", robot);
        }
      }
    }
  }
  return std::nullopt;
}

Problem checkBridgeConfigText(std::span<const std::uint8_t> input) {
  std::optional<BridgeConfig> config;
  if (Problem p = hrvo::fuzz::checkLoad<ConfigError, dds::DdsConfigError>(kOrigin, [&] {
        config = parseBridgeConfig({reinterpret_cast<const char*>(input.data()), input.size()},
                                   std::string(kOrigin), HRVO_CONFIG_DIR "/bridge");
      })) {
    return p;
  }
  if (!config) return std::nullopt;
  if (config->robots.empty()) return problem("loaded without robots");
  std::set<int> ids;
  std::set<std::string> devices;
  for (const RobotConfig& robot : config->robots) {
    if (robot.id < 0 || !ids.insert(robot.id).second || !devices.insert(robot.device).second) {
      return problem("loaded a negative or repeated id, or a repeated device");
    }
    if (!(robot.max_wheel_speed > 0.0 && robot.max_wheel_speed <= 0.5) ||
        !(robot.wheel_base > 0.0 && robot.wheel_base <= 1.0)) {
      return problem("loaded a max_wheel_speed or wheel_base out of range", robot.id);
    }
  }
  const LinkTiming& t = config->timing;
  if (t.command_period <= Duration::zero() || t.stale_after <= Duration::zero() ||
      t.link_timeout <= Duration::zero() || t.handshake_timeout <= Duration::zero() ||
      t.reconnect_backoff_min <= Duration::zero() ||
      t.reconnect_backoff_max < t.reconnect_backoff_min || t.max_command_age < Duration::zero()) {
    return problem("loaded a timing that is not positive");
  }
  return std::nullopt;
}

std::vector<std::string> bridgeConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/bridge/bridge.yaml")};
}

}  // namespace hrvo::bridge::fuzz
