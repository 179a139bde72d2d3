// SPDX-License-Identifier: Apache-2.0
#include "lab_status.h"

#include <hrvo_msgs/msg/RobotTelemetry.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "hrvo/dds/time.h"

namespace hrvo::ctl {
namespace {

namespace K = hrvo_msgs::msg::RobotTelemetry_Constants;

double secondsBetween(hrvo::WallTime from, hrvo::WallTime to) {
  return std::chrono::duration<double>(to - from).count();
}

std::string format(const char* pattern, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

std::string age(double seconds) {
  return seconds < 10.0 ? format("%.2f s", seconds) : format("%.0f s", seconds);
}

std::string trackName(std::uint8_t track) {
  switch (track) {
    case 0: return "measured";
    case 1: return "predicted";
    case 2: return "left view";
    default: return "track " + std::to_string(track);
  }
}

}  // namespace

void LabStatus::add(const hrvo_msgs::msg::RobotState& state, hrvo::WallTime arrival) {
  robots_[state.robot_id()].state = Heard<hrvo_msgs::msg::RobotState>{state, arrival};
}

void LabStatus::add(const hrvo_msgs::msg::RobotTelemetry& telemetry, hrvo::WallTime arrival) {
  robots_[telemetry.robot_id()].telemetry = Heard<hrvo_msgs::msg::RobotTelemetry>{telemetry, arrival};
}

void LabStatus::add(const hrvo_msgs::msg::Health& health, hrvo::WallTime arrival) {
  services_[health.instance()] = Heard<hrvo_msgs::msg::Health>{health, arrival};
}

std::string linkName(std::uint8_t link_state) {
  switch (link_state) {
    case K::LINK_UP: return "up";
    case K::LINK_STALE: return "stale";
    case K::LINK_DOWN: return "down";
    case K::LINK_NOT_OBEYING: return "not obeying";
    default: return "unknown";
  }
}

std::string oiModeName(std::uint8_t oi_mode) {
  switch (oi_mode) {
    case K::OI_MODE_OFF: return "off";
    case K::OI_MODE_PASSIVE: return "passive";
    case K::OI_MODE_SAFE: return "safe";
    case K::OI_MODE_FULL: return "full";
    default: return "unknown";
  }
}

std::string formatStatus(const LabStatus& status, hrvo::WallTime now, double silent_after) {
  std::string out = format("%-6s %-9s %-17s %-9s %-10s %-12s %-8s %-8s %s\n", "robot",
                           "state age", "x, y [m]", "speed", "track", "link", "mode", "battery",
                           "bumps/drops");
  for (const auto& [id, robot] : status.robots()) {
    std::string state_age = "-", position = "-", speed = "-", track = "-";
    bool silent = false;
    if (robot.state) {
      const auto& s = robot.state->sample;
      state_age = dds::isValidStamp(s.capture_stamp())
                      ? age(secondsBetween(dds::fromStamp(s.capture_stamp()), now))
                      : "no stamp";
      position = format("%.3f, %.3f", s.x(), s.y());
      speed = format("%.3f m/s", std::hypot(s.vx(), s.vy()));
      track = trackName(s.track_status());
      silent = secondsBetween(robot.state->arrival, now) > silent_after;
    }
    std::string link = "-", mode = "-", battery = "-", bumps = "-";
    if (robot.telemetry) {
      const auto& t = robot.telemetry->sample;
      link = linkName(t.link_state());
      mode = oiModeName(t.oi_mode());
      battery = t.battery_capacity() > 0.0F
                    ? format("%.0f %%", 100.0 * t.battery_charge() / t.battery_capacity())
                    : "-";
      bumps = t.bumps_wheel_drops() == 0 ? "none" : format("0x%02x", t.bumps_wheel_drops());
      silent = silent || secondsBetween(robot.telemetry->arrival, now) > silent_after;
    }
    out += format("%-6d %-9s %-17s %-9s %-10s %-12s %-8s %-8s %s%s\n", id, state_age.c_str(),
                  position.c_str(), speed.c_str(), track.c_str(), link.c_str(), mode.c_str(),
                  battery.c_str(), bumps.c_str(), silent ? "  SILENT" : "");
  }
  out += format("\n%-14s %-13s %-8s %-10s %-8s %-6s %-7s %-6s %s\n", "service", "kind", "age",
                "received", "dropped", "lost", "missed", "extra", "last error");
  for (const auto& [instance, heard] : status.services()) {
    const auto& h = heard.sample;
    const unsigned long long dropped = h.dropped_not_finite() + h.dropped_out_of_range() +
                                       h.dropped_unknown_id() + h.dropped_stale() +
                                       h.dropped_untimely();
    const double since = secondsBetween(heard.arrival, now);
    out += format("%-14s %-13s %-8s %-10llu %-8llu %-6llu %-7llu %-6u %s%s\n", instance.c_str(),
                  h.service().c_str(), age(since).c_str(),
                  static_cast<unsigned long long>(h.samples_received()), dropped,
                  static_cast<unsigned long long>(h.samples_lost()),
                  static_cast<unsigned long long>(h.deadline_misses()), h.extra_writers(),
                  h.last_error().empty() ? "-" : h.last_error().c_str(),
                  since > silent_after ? "  SILENT" : "");
  }
  return out;
}

}  // namespace hrvo::ctl
