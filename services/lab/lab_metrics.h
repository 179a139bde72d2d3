// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/base/time.h"
#include "hrvo/run_logs/csv_headers.h"

namespace hrvo::lab {

// The CSV files the simulator (`--frame-truth`) and the bridge (`--command-log`) write.
using run_logs::kCommandLogHeader;
using run_logs::kFrameTruthHeader;

/// One RobotState as the launcher received it.
struct StateSample {
  int robot_id = 0;
  WallTime capture;          ///< its capture_stamp
  double x = 0.0, y = 0.0;  ///< [m] in W
  std::optional<WallTime> received;  ///< when the launcher took it
};

/// Order statistics of a sample set (0 when empty).
struct Distribution {
  std::size_t samples = 0;
  double p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};

/// Linear-interpolated quantiles (q in [0, 1]) of `values`.
Distribution distributionOf(std::vector<double> values);

/// [m] position error of every state whose frame is in the simulator's frame-truth CSV
/// ("sequence,capture_stamp_ns,t,id,x,y,theta"; matched on capture stamp and robot id).
/// @throws std::runtime_error "<origin>: line <n>: <problem>" on a malformed file
Distribution localizationError(const std::string& frame_truth_csv, const std::string& origin,
                               const std::vector<StateSample>& states);

/// [s] latency of the commands in the bridge's command log
/// ("robot_id,sequence_number,state_capture_stamp_ns,stamp_ns,received_ns") whose state was
/// captured at or after `since` (the mission's first frame); none: the run had no mission frame. Only the first command per robot
/// and state counts: repeats of it (sent while no newer state came) are not latency. The stages
/// are told apart by one host's clock (the simulated lab's processes share it).
struct CommandLatency {
  Distribution to_command;  ///< camera capture -> the agent's WheelCommand stamp
  Distribution to_bridge;   ///< camera capture -> WheelCommand received at the bridge (end to end)
};
/// @throws std::runtime_error "<origin>: line <n>: <problem>" on a malformed file
CommandLatency commandLatency(const std::string& command_log_csv, const std::string& origin,
                              std::optional<WallTime> since);

/// [s] camera capture -> RobotState received by the launcher (render or exposure, frame
/// transfer, localization, state transfer), for states captured at or after `since` with a
/// known receive time; none: the run had no mission frame.
Distribution stateLatency(const std::vector<StateSample>& states, std::optional<WallTime> since);

/// The earliest capture stamp of the frame-truth CSV (the mission's first frame), if any.
std::optional<WallTime> firstCapture(const std::string& frame_truth_csv, const std::string& origin);

}  // namespace hrvo::lab
