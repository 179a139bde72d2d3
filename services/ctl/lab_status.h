// SPDX-License-Identifier: Apache-2.0
#pragma once

// What `hrvo-ctl status` shows: the latest RobotState, RobotTelemetry and Health heard from a
// lab, and the table made of them. Pure: samples and times in, text out.

#include <hrvo_msgs/msg/Health.h>
#include <hrvo_msgs/msg/RobotState.h>
#include <hrvo_msgs/msg/RobotTelemetry.h>

#include <map>
#include <optional>
#include <string>

#include "hrvo/dds/status.h"

namespace hrvo::ctl {

class LabStatus {
 public:
  template <typename Sample>
  struct Heard {
    Sample sample;
    hrvo::WallTime arrival;
  };
  struct Robot {
    std::optional<Heard<hrvo_msgs::msg::RobotState>> state;
    std::optional<Heard<hrvo_msgs::msg::RobotTelemetry>> telemetry;
  };

  void add(const hrvo_msgs::msg::RobotState& state, hrvo::WallTime arrival);
  void add(const hrvo_msgs::msg::RobotTelemetry& telemetry, hrvo::WallTime arrival);
  void add(const hrvo_msgs::msg::Health& health, hrvo::WallTime arrival);

  /// Nothing heard at all: no lab answered.
  [[nodiscard]] bool empty() const { return robots_.empty() && services_.empty(); }
  [[nodiscard]] const std::map<int, Robot>& robots() const { return robots_; }
  [[nodiscard]] const std::map<std::string, Heard<hrvo_msgs::msg::Health>>& services() const {
    return services_;
  }

 private:
  std::map<int, Robot> robots_;
  std::map<std::string, Heard<hrvo_msgs::msg::Health>> services_;
};

/// "up", "stale", "down", "not obeying", "unknown" (RobotTelemetry.link_state).
std::string linkName(std::uint8_t link_state);
/// "off", "passive", "safe", "full", "unknown" (RobotTelemetry.oi_mode).
std::string oiModeName(std::uint8_t oi_mode);

/// The table of every robot (state age by its capture stamp, position, speed, track, link, OI
/// mode, battery, bumps and wheel drops) and of every service's Health (age, samples, drops,
/// losses, deadline misses, extra writers, last error), at `now`. A robot or service heard longer
/// than `silent_after` ago is marked SILENT.
std::string formatStatus(const LabStatus& status, hrvo::WallTime now, double silent_after = 3.0);

}  // namespace hrvo::ctl
