// SPDX-License-Identifier: Apache-2.0
#include "probe_samples.h"

namespace hrvo::dds::probe {
namespace {

builtin_interfaces::msg::Time stampFor(std::uint32_t index) {
  builtin_interfaces::msg::Time stamp;
  stamp.sec(kStampBase + static_cast<std::int32_t>(index));
  stamp.nanosec(1000u * index + 7u);
  return stamp;
}

std::optional<std::uint32_t> indexFromStamp(const builtin_interfaces::msg::Time& stamp) {
  if (stamp.sec() < kStampBase) {
    return std::nullopt;
  }
  return static_cast<std::uint32_t>(stamp.sec() - kStampBase);
}

}  // namespace

template <>
hrvo_msgs::msg::RobotState makeSample(std::uint32_t index) {
  hrvo_msgs::msg::RobotState s;
  s.robot_id(static_cast<std::int32_t>(1 + index % 3));
  s.capture_stamp(stampFor(index));
  s.sequence_number(index);
  s.x(0.5 + index);
  s.y(-1.25 * index);
  s.heading(0.01 * index - 3.0);
  s.vx(0.1 + 0.001 * index);
  s.vy(-0.2);
  for (std::size_t k = 0; k < s.covariance().size(); ++k) {
    s.covariance()[k] = static_cast<double>(k) + 0.5 * index;
  }
  s.heading_variance(0.003);
  s.radius(0.17);
  s.cooperative(index % 2 == 0);
  return s;
}

template <>
hrvo_msgs::msg::WheelCommand makeSample(std::uint32_t index) {
  hrvo_msgs::msg::WheelCommand s;
  s.robot_id(2);
  s.stamp(stampFor(index));
  s.sequence_number(index);
  s.state_capture_stamp(stampFor(index + 100));
  s.left_speed(0.1 + 0.001 * index);
  s.right_speed(-0.1 - 0.002 * index);
  return s;
}

template <>
hrvo_msgs::msg::Goal makeSample(std::uint32_t index) {
  hrvo_msgs::msg::Goal s;
  s.robot_id(static_cast<std::int32_t>(index % 4));
  s.stamp(stampFor(index));
  s.x(2.0 + index);
  s.y(-3.5);
  s.preferred_speed(0.25);
  return s;
}

template <>
hrvo_msgs::msg::CameraFrame makeSample(std::uint32_t index) {
  hrvo_msgs::msg::CameraFrame s;
  s.camera_id(0);
  s.capture_stamp(stampFor(index));
  s.sequence_number(index);
  s.width(1024);
  s.height(768);
  s.step(1024);
  s.encoding("mono8");
  s.data().resize(std::size_t{1024} * 768);
  for (std::size_t k = 0; k < s.data().size(); ++k) {
    s.data()[k] = static_cast<std::uint8_t>((k * 31 + index) & 0xffu);
  }
  return s;
}

template <>
hrvo_msgs::msg::RobotTelemetry makeSample(std::uint32_t index) {
  hrvo_msgs::msg::RobotTelemetry s;
  s.robot_id(3);
  s.stamp(stampFor(index));
  s.sequence_number(index);
  s.link_state(hrvo_msgs::msg::RobotTelemetry_Constants::LINK_UP);
  s.oi_mode(hrvo_msgs::msg::RobotTelemetry_Constants::OI_MODE_FULL);
  s.battery_charge(9000.0f - static_cast<float>(index));
  s.battery_capacity(10000.0f);
  s.bumps_wheel_drops(static_cast<std::uint8_t>(index & 0x1fu));
  s.packets_total(1000 + index);
  s.packets_corrupt(index / 10);
  s.commands_received(2 * index);
  return s;
}

template <>
hrvo_msgs::msg::Health makeSample(std::uint32_t index) {
  hrvo_msgs::msg::Health s;
  s.instance("probe_" + std::to_string(index % 2));
  s.service("probe");
  s.stamp(stampFor(index));
  s.samples_received(100ull * index);
  s.dropped_not_finite(index);
  s.dropped_out_of_range(2ull * index);
  s.dropped_unknown_id(3ull * index);
  s.dropped_stale(4ull * index);
  s.samples_lost(5ull * index);
  s.deadline_misses(6ull * index);
  s.last_error("sample " + std::to_string(index) + ": \"quoted\", non-ASCII \xc3\xbc");
  s.last_error_stamp(stampFor(index + 1));
  s.dropped_untimely(7ull * index);
  return s;
}

template <>
hrvo_msgs::msg::EmergencyStop makeSample(std::uint32_t index) {
  hrvo_msgs::msg::EmergencyStop s;
  s.engaged(index % 2 == 1);
  s.reason("reason " + std::to_string(index));
  s.stamp(stampFor(index));
  return s;
}

template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::RobotState& s) {
  return indexFromStamp(s.capture_stamp());
}
template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::WheelCommand& s) {
  return indexFromStamp(s.stamp());
}
template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::Goal& s) {
  return indexFromStamp(s.stamp());
}
template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::CameraFrame& s) {
  return indexFromStamp(s.capture_stamp());
}
template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::RobotTelemetry& s) {
  return indexFromStamp(s.stamp());
}
template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::Health& s) {
  return indexFromStamp(s.stamp());
}
template <>
std::optional<std::uint32_t> indexOf(const hrvo_msgs::msg::EmergencyStop& s) {
  return indexFromStamp(s.stamp());
}

template <>
std::string_view probeTypeName<hrvo_msgs::msg::RobotState>() {
  return "robot_state";
}
template <>
std::string_view probeTypeName<hrvo_msgs::msg::WheelCommand>() {
  return "wheel_command";
}
template <>
std::string_view probeTypeName<hrvo_msgs::msg::Goal>() {
  return "goal";
}
template <>
std::string_view probeTypeName<hrvo_msgs::msg::CameraFrame>() {
  return "camera_frame";
}
template <>
std::string_view probeTypeName<hrvo_msgs::msg::RobotTelemetry>() {
  return "robot_telemetry";
}
template <>
std::string_view probeTypeName<hrvo_msgs::msg::Health>() {
  return "health";
}
template <>
std::string_view probeTypeName<hrvo_msgs::msg::EmergencyStop>() {
  return "emergency_stop";
}

}  // namespace hrvo::dds::probe
