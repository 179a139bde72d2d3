// SPDX-License-Identifier: Apache-2.0
#pragma once

// The subcommands of hrvo-ctl on a DDS participant: each returns the exit status (0 done, 1
// nothing answered within the timeout or DDS refused) after printing what it did.

#include <hrvo_msgs/msg/Goal.h>

#include <atomic>
#include <chrono>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/dds/participant.h"

namespace hrvo::ctl {

/// Set by SIGINT/SIGTERM: --watch and echo end cleanly (exit status 0).
extern std::atomic<bool> g_interrupted;

struct Timing {
  /// How long to wait for a lab to answer: a reader to match, a first sample.
  std::chrono::milliseconds timeout{5000};
  /// After the first reader matched, further readers are awaited this long after the last new
  /// one (discovery has no end: the bridge may match after the lab's launcher), within timeout.
  std::chrono::milliseconds discovery_settle{1000};
};

/// Writes EmergencyStop {engaged, reason} once its readers (the bridge, every agent) matched, and
/// waits until they acknowledged it. The e-stop holds until a release, also after hrvo-ctl exits.
int emergencyStop(dds::Participant& participant, bool engaged, const std::string& reason,
                  const Timing& timing, std::ostream& out, std::ostream& err);

/// Writes `goal` once its readers (the robot's agent) matched, and waits for acknowledgment.
int sendGoal(dds::Participant& participant, const hrvo_msgs::msg::Goal& goal,
             const Timing& timing, std::ostream& out, std::ostream& err);

/// Listens `listen` long to RobotState, RobotTelemetry and Health and prints the table
/// (formatStatus); with `watch`, again every second until interrupted.
int showStatus(dds::Participant& participant, std::chrono::milliseconds listen, bool watch,
               const Timing& timing, std::ostream& out, std::ostream& err);

/// The topics `echo` knows: robot_state, wheel_command, goal, emergency_stop, robot_telemetry,
/// health, camera_frame (or their DDS names, rt/hrvo/...).
std::vector<std::string> echoTopics();

/// Whether `echo` knows `topic` (one of echoTopics() or its DDS name).
bool isEchoTopic(const std::string& topic);

/// Prints every sample of `topic` as one JSON line until `count` samples (if given) or an
/// interrupt; 1 if none arrived within the timeout. An unknown topic (not isEchoTopic) is an
/// error (exit 2).
int echoTopic(dds::Participant& participant, const std::string& topic,
              std::optional<long> count, const Timing& timing, std::ostream& out,
              std::ostream& err);

}  // namespace hrvo::ctl
