// SPDX-License-Identifier: Apache-2.0
#include "ctl_json.h"

namespace hrvo::ctl {

using json = nlohmann::ordered_json;

json toJson(const builtin_interfaces::msg::Time& stamp) {
  return {{"sec", stamp.sec()}, {"nanosec", stamp.nanosec()}};
}

json toJson(const hrvo_msgs::msg::RobotState& state) {
  return {{"robot_id", state.robot_id()},
          {"capture_stamp", toJson(state.capture_stamp())},
          {"sequence_number", state.sequence_number()},
          {"x", state.x()},
          {"y", state.y()},
          {"heading", state.heading()},
          {"vx", state.vx()},
          {"vy", state.vy()},
          {"covariance", state.covariance()},
          {"heading_variance", state.heading_variance()},
          {"radius", state.radius()},
          {"cooperative", state.cooperative()},
          {"last_seen_stamp", toJson(state.last_seen_stamp())},
          {"track_status", state.track_status()}};
}

json toJson(const hrvo_msgs::msg::WheelCommand& command) {
  return {{"robot_id", command.robot_id()},
          {"stamp", toJson(command.stamp())},
          {"sequence_number", command.sequence_number()},
          {"state_capture_stamp", toJson(command.state_capture_stamp())},
          {"left_speed", command.left_speed()},
          {"right_speed", command.right_speed()}};
}

json toJson(const hrvo_msgs::msg::Goal& goal) {
  return {{"robot_id", goal.robot_id()},
          {"stamp", toJson(goal.stamp())},
          {"x", goal.x()},
          {"y", goal.y()},
          {"preferred_speed", goal.preferred_speed()}};
}

json toJson(const hrvo_msgs::msg::EmergencyStop& stop) {
  return {{"engaged", stop.engaged()}, {"reason", stop.reason()}, {"stamp", toJson(stop.stamp())}};
}

json toJson(const hrvo_msgs::msg::RobotTelemetry& telemetry) {
  return {{"robot_id", telemetry.robot_id()},
          {"stamp", toJson(telemetry.stamp())},
          {"sequence_number", telemetry.sequence_number()},
          {"link_state", telemetry.link_state()},
          {"oi_mode", telemetry.oi_mode()},
          {"battery_charge", telemetry.battery_charge()},
          {"battery_capacity", telemetry.battery_capacity()},
          {"bumps_wheel_drops", telemetry.bumps_wheel_drops()},
          {"packets_total", telemetry.packets_total()},
          {"packets_corrupt", telemetry.packets_corrupt()},
          {"commands_received", telemetry.commands_received()}};
}

json toJson(const hrvo_msgs::msg::Health& health) {
  return {{"instance", health.instance()},
          {"service", health.service()},
          {"stamp", toJson(health.stamp())},
          {"samples_received", health.samples_received()},
          {"dropped_not_finite", health.dropped_not_finite()},
          {"dropped_out_of_range", health.dropped_out_of_range()},
          {"dropped_unknown_id", health.dropped_unknown_id()},
          {"dropped_stale", health.dropped_stale()},
          {"samples_lost", health.samples_lost()},
          {"deadline_misses", health.deadline_misses()},
          {"degraded", health.degraded()},
          {"last_error", health.last_error()},
          {"last_error_stamp", toJson(health.last_error_stamp())},
          {"dropped_untimely", health.dropped_untimely()},
          {"extra_writers", health.extra_writers()}};
}

json toJson(const hrvo_msgs::msg::CameraFrame& frame) {
  return {{"camera_id", frame.camera_id()},
          {"capture_stamp", toJson(frame.capture_stamp())},
          {"sequence_number", frame.sequence_number()},
          {"width", frame.width()},
          {"height", frame.height()},
          {"step", frame.step()},
          {"encoding", frame.encoding()},
          {"data_bytes", frame.data().size()}};
}

std::string jsonLine(const json& sample) {
  // nlohmann writes non-finite numbers as null; invalid UTF-8 in a string is replaced, not thrown.
  return sample.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace hrvo::ctl
