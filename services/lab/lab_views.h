// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string>

#include "hrvo/base/time.h"

namespace hrvo::lab {

using LabClock = SteadyClock;

/// RobotTelemetry.link_state values the launcher acts on (idl/RobotTelemetry.idl; lab_node.cpp
/// checks they match the generated constants).
inline constexpr std::uint8_t kLinkUp = 1;
inline constexpr std::uint8_t kLinkNotObeying = 4;

/// What the launcher knows of one robot from the topics.
struct RobotView {
  std::uint64_t states = 0;         ///< RobotState samples received
  std::uint64_t unseen_states = 0;  ///< of those, of the robot unseen by the camera (not measured)
  double x = 0.0, y = 0.0;          ///< [m] last estimate
  std::uint64_t commands = 0;       ///< WheelCommand samples seen by the launcher
  std::uint64_t bridge_commands = 0;  ///< RobotTelemetry.commands_received: taken by the bridge
  std::uint8_t link_state = 0;        ///< RobotTelemetry.link_state (0: none yet)
  std::uint8_t oi_mode = 255;         ///< RobotTelemetry.oi_mode (255: unknown)
  /// When the last RobotTelemetry arrived (the bridge sends one per sensor frame).
  std::optional<LabClock::time_point> telemetry_arrival;
};

/// The last Health sample of one service instance.
struct HealthView {
  std::string service;
  std::uint64_t samples_received = 0;
  std::uint64_t dropped = 0;  ///< not finite + out of range + unknown id + stale
  std::uint64_t samples_lost = 0;
  std::uint64_t deadline_misses = 0;
  std::string last_error;
  LabClock::time_point arrival;  ///< when this sample arrived
};

/// RobotStates of ids that are not the lab's robots (phantoms, another lab's).
struct ForeignStates {
  std::uint64_t count = 0;
  int last_id = -1;
};

/// Makes `to` equal to `from` (std::map or the like) in the nodes `to` already has: once it holds
/// every key, which the scenario's robots and the services' instances soon are, a copy allocates
/// nothing (a value's strings keep their buffers when they fit).
template <typename Map>
void copyReusingNodes(const Map& from, Map& to) {
  for (auto it = to.begin(); it != to.end();) {
    it = from.count(it->first) != 0 ? std::next(it) : to.erase(it);
  }
  for (const auto& [key, value] : from) to[key] = value;
}

}  // namespace hrvo::lab
