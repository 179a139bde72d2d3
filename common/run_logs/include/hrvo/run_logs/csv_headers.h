// SPDX-License-Identifier: Apache-2.0
#pragma once

// Headers of the CSV logs that the lab's services write for the launcher (hrvo-lab) to read: one
// spelling for the writer and the reader.

namespace hrvo::run_logs {

/// hrvo-simulator --frame-truth: one row per robot and camera frame (t = mission time).
inline constexpr const char* kFrameTruthHeader = "sequence,capture_stamp_ns,t,id,x,y,theta";

/// hrvo-bridge --command-log: one row per WheelCommand taken (received = the bridge's wall clock;
/// the wheel speeds in m/s as commanded, before the bridge's limits).
inline constexpr const char* kCommandLogHeader =
    "robot_id,sequence_number,state_capture_stamp_ns,stamp_ns,received_ns,left_speed,right_speed";

}  // namespace hrvo::run_logs
