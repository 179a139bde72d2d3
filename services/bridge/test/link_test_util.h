// SPDX-License-Identifier: Apache-2.0
#pragma once

// Helpers of the bridge core tests: a fake clock origin, stream frames as a robot sends them,
// and the bridge's output decoded as the robot would read it.

#include <chrono>
#include <cstdint>
#include <vector>

#include "bridge_core.h"
#include "hrvo/oi/command_parser.h"
#include "hrvo/oi/commands.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/oi/stream.h"

namespace hrvo::bridge::test {

using namespace std::chrono_literals;

/// Fake clock origin: far from the epoch, so "open at the first tick" holds.
inline const Time kT0 = Time{} + std::chrono::hours(1);

inline RobotConfig testRobot(int id = 1, oi::Model model = oi::Model::kCreate2,
                             double max_wheel_speed = 0.5) {
  return RobotConfig{id, "/dev/null", model, nominalWheelBase(model), max_wheel_speed};
}

/// One stream frame for the bridge's id list.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the OI's packet order (right 41, left 42).
inline std::vector<std::uint8_t> frame(std::uint8_t oi_mode_raw, std::uint8_t bumps = 0,
                                       std::int16_t right_mm_s = 0, std::int16_t left_mm_s = 0) {
  oi::SensorData data;
  data.bumps_wheel_drops = bumps;
  data.oi_mode_raw = oi_mode_raw;
  data.voltage_mv = 15000;
  data.current_ma = -500;
  data.charge_mah = 2000;
  data.capacity_mah = 3000;
  data.requested_right_velocity_mm_s = right_mm_s;
  data.requested_left_velocity_mm_s = left_mm_s;
  return *oi::encodeStreamFrame(data, streamPacketIds());
}

/// Takes everything the link wants to write and decodes it as the robot would.
inline std::vector<oi::Command> drain(RobotLink& link, oi::CommandParser& robot) {
  std::vector<std::uint8_t> bytes(link.pendingOutput().begin(), link.pendingOutput().end());
  link.consumeOutput(bytes.size());
  return robot.feed(bytes);
}

inline std::vector<std::uint8_t> drainBytes(RobotLink& link) {
  std::vector<std::uint8_t> bytes(link.pendingOutput().begin(), link.pendingOutput().end());
  link.consumeOutput(bytes.size());
  return bytes;
}

inline oi::Command driveDirect(std::int16_t right, std::int16_t left) {
  return oi::cmd::DriveDirect{right, left};
}

/// Opens `link` at `t` and walks it to Safe with spec-encoded frames; returns the time after.
inline Time bringUp(RobotLink& link, Time t,
                    oi::OiModeEncoding encoding = oi::OiModeEncoding::kSpec) {
  link.tick(t);
  link.takeActions();
  link.onOpened(t);
  drainBytes(link);
  t += 20ms;
  link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kPassive, encoding)));
  if (!link.oiModeEncoding()) {
    t += kEncodingSettle;  // the first handshake learns the encoding from a settled mode byte
    link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kPassive, encoding)));
  }
  drainBytes(link);  // Safe
  t += 15ms;
  link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kSafe, encoding)));
  drainBytes(link);  // the stop sent on entering Safe (no command yet)
  link.takeTelemetry();
  link.takeMessages();
  return t;
}

}  // namespace hrvo::bridge::test
