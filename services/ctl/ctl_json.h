// SPDX-License-Identifier: Apache-2.0
#pragma once

// The topics' samples as JSON objects, field for field as the IDL names them (idl/), for
// `hrvo-ctl echo`. A camera frame carries its size, not its pixels.

#include <hrvo_msgs/msg/CameraFrame.h>
#include <hrvo_msgs/msg/EmergencyStop.h>
#include <hrvo_msgs/msg/Goal.h>
#include <hrvo_msgs/msg/Health.h>
#include <hrvo_msgs/msg/RobotState.h>
#include <hrvo_msgs/msg/RobotTelemetry.h>
#include <hrvo_msgs/msg/WheelCommand.h>

#include <nlohmann/json.hpp>

namespace hrvo::ctl {

nlohmann::ordered_json toJson(const builtin_interfaces::msg::Time& stamp);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::RobotState& state);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::WheelCommand& command);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::Goal& goal);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::EmergencyStop& stop);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::RobotTelemetry& telemetry);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::Health& health);
nlohmann::ordered_json toJson(const hrvo_msgs::msg::CameraFrame& frame);

/// One line of `echo`: the sample's JSON, fields in the IDL's order, without line breaks. A NaN or infinity (which JSON
/// cannot hold) is written as null.
std::string jsonLine(const nlohmann::ordered_json& sample);

}  // namespace hrvo::ctl
