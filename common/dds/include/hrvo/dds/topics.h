// SPDX-License-Identifier: Apache-2.0
#pragma once

// The DDS contract of the lab in one place: topic names, DDS type names and the QoS profile
// names of config/dds/hrvo_qos.xml (the participant profiles beside ParticipantConfig, which
// needs no Fast DDS). Topic and type names follow ROS 2 ("rt/" prefix,
// "pkg::msg::dds_::Type_") so that ROS 2 tools and other DDS implementations match them; a
// mismatch in either name is a silent non-match. The table of publishers and subscribers is in
// idl/README.md.

#include <string>
#include <string_view>

#include "hrvo/dds/participant_config.h"  // the participant profile names

namespace builtin_interfaces::msg {
class Time;
}  // namespace builtin_interfaces::msg

namespace hrvo_msgs::msg {
class RobotState;
class WheelCommand;
class Goal;
class CameraFrame;
class RobotTelemetry;
class Health;
class EmergencyStop;
}  // namespace hrvo_msgs::msg

namespace hrvo::dds {

/// DDS partition of one robot's WheelCommand when DDS Security is on ("robot_<id>"): the agent of
/// robot 3 writes in robot_3, which its permissions alone grant it; the bridge reads one
/// partition per robot and monitoring tools `kAllRobotsPartition`. Off, everything is in the
/// default partition.
inline std::string robotPartition(int robot_id) {
  std::string partition = "robot_";
  partition += std::to_string(robot_id);
  return partition;
}
inline constexpr std::string_view kAllRobotsPartition = "robot_*";

/// Compile-time description of one topic: name, DDS type name, writer and reader QoS profiles.
/// Specialised for every type of idl/; Writer<T> and Reader<T> exist for exactly these.
template <typename T>
struct TopicTraits;

template <>
struct TopicTraits<hrvo_msgs::msg::RobotState> {
  static constexpr std::string_view kTopic = "rt/hrvo/robot_state";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::RobotState_";
  static constexpr bool kIdIsFirstMember = true;  // ReaderOptions::only_ids
  static constexpr std::string_view kWriterProfile = "hrvo_robot_state_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_robot_state_reader";
};

template <>
struct TopicTraits<hrvo_msgs::msg::WheelCommand> {
  static constexpr std::string_view kTopic = "rt/hrvo/wheel_command";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::WheelCommand_";
  static constexpr bool kIdIsFirstMember = true;
  static constexpr std::string_view kWriterProfile = "hrvo_wheel_command_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_wheel_command_reader";
};

template <>
struct TopicTraits<hrvo_msgs::msg::Goal> {
  static constexpr std::string_view kTopic = "rt/hrvo/goal";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::Goal_";
  static constexpr bool kIdIsFirstMember = true;
  static constexpr std::string_view kWriterProfile = "hrvo_goal_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_goal_reader";
};

template <>
struct TopicTraits<hrvo_msgs::msg::CameraFrame> {
  static constexpr std::string_view kTopic = "rt/hrvo/camera_frame";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::CameraFrame_";
  static constexpr bool kIdIsFirstMember = true;
  static constexpr std::string_view kWriterProfile = "hrvo_camera_frame_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_camera_frame_reader";
};

template <>
struct TopicTraits<hrvo_msgs::msg::RobotTelemetry> {
  static constexpr std::string_view kTopic = "rt/hrvo/robot_telemetry";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::RobotTelemetry_";
  static constexpr bool kIdIsFirstMember = true;
  static constexpr std::string_view kWriterProfile = "hrvo_robot_telemetry_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_robot_telemetry_reader";
};

template <>
struct TopicTraits<hrvo_msgs::msg::Health> {
  static constexpr std::string_view kTopic = "rt/hrvo/health";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::Health_";
  static constexpr bool kIdIsFirstMember = false;
  static constexpr std::string_view kWriterProfile = "hrvo_health_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_health_reader";
};

template <>
struct TopicTraits<hrvo_msgs::msg::EmergencyStop> {
  static constexpr std::string_view kTopic = "rt/hrvo/emergency_stop";
  static constexpr std::string_view kTypeName = "hrvo_msgs::msg::dds_::EmergencyStop_";
  static constexpr bool kIdIsFirstMember = false;
  static constexpr std::string_view kWriterProfile = "hrvo_emergency_stop_writer";
  static constexpr std::string_view kReaderProfile = "hrvo_emergency_stop_reader";
};

}  // namespace hrvo::dds
