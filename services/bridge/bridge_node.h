// SPDX-License-Identifier: Apache-2.0
#pragma once

// The bridge's DDS adapter and I/O loop: one thread polls every robot's serial descriptor, a
// 10 ms tick, an eventfd that the DDS callbacks ring, and a signalfd for SIGTERM/SIGINT.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bridge_config.h"
#include "bridge_core.h"
#include "hrvo/dds/dds.h"
#include "hrvo/dds/incompatible_qos.h"
#include "hrvo/log/log.h"
#include "hrvo/sys/unique_fd.h"

namespace hrvo::bridge {

/// Period of the loop's tick (deadlines, staleness, reopen times).
inline constexpr Duration kTickPeriod = std::chrono::milliseconds(10);
/// Bound of the wait for the final stops to leave on SIGTERM.
inline constexpr Duration kShutdownDrainTimeout = std::chrono::milliseconds(500);
/// Lines of one kind of event (key) in the log at most once per this period: 5 a second.
inline constexpr Duration kLogRepeatPeriod = std::chrono::milliseconds(200);
/// Bytes a tty may hold unsent before the bridge writes more: keeps newer commands in the
/// bridge (where they replace older ones) rather than queued behind stale ones in the driver.
inline constexpr std::size_t kMaxDriverQueueBytes = 32;

class BridgeNode {
 public:
  /// Creates the participant, readers and writers.
  /// @throws dds::DdsError
  /// `command_log`: if set, every accepted WheelCommand is logged there at exit, CSV with the
  /// columns of run_logs::kCommandLogHeader (received = wall clock when the DDS callback got it;
  /// 0 = unset), to measure latency end to end.
  explicit BridgeNode(BridgeConfig config, std::filesystem::path command_log = {});
  ~BridgeNode();
  BridgeNode(const BridgeNode&) = delete;
  BridgeNode& operator=(const BridgeNode&) = delete;

  /// Runs until SIGTERM or SIGINT (which the caller must have blocked in every thread, so that
  /// the signalfd receives them), stops every robot and returns the exit code (0).
  int run();

 private:
  struct EstopEvent {
    bool engaged = false;
  };
  struct ReceivedCommand {
    CommandSample command;
    std::optional<WallTime> state_capture;  // the agent's state, if it named one
    WallTime received;
  };
  using Event = std::variant<ReceivedCommand, EstopEvent>;

  void onWheelCommand(const hrvo_msgs::msg::WheelCommand& sample);
  void onEmergencyStop(const hrvo_msgs::msg::EmergencyStop& sample);
  void wake();
  void drainEvents(Time now);
  void serviceLink(std::size_t index, short revents, Time now);
  void carryOutActions(std::size_t index, Time now);
  void flushOutput(std::size_t index, Time now);
  void publishOutputs(Time now);
  void publishHealth();
  /// An event for the log (rate-limited per `key`: kLogRepeatPeriod) and Health's last_error.
  void report(log::Level level, std::string_view key, const std::string& message);
  void logIncompatibleQos();
  void shutdown();

  BridgeConfig config_;
  BridgeCore core_;
  std::vector<sys::UniqueFd> fds_;  // per link, parallel to core_.links()
  std::set<int> known_ids_;
  sys::UniqueFd event_fd_;
  sys::UniqueFd signal_fd_;

  std::mutex mutex_;
  std::vector<Event> events_;  // guarded by mutex_; bounded by kMaxQueuedEvents
  std::atomic<std::uint64_t> samples_received_{0};
  std::atomic<std::uint64_t> dropped_unknown_id_{0};
  std::atomic<std::uint64_t> dropped_overflow_{0};
  std::atomic<std::uint64_t> samples_lost_{0};
  std::atomic<std::uint64_t> deadline_misses_{0};
  std::atomic<int> command_writers_{0};  // WheelCommand writers matched now, all readers
  int extra_writers_reported_ = 0;       // run loop only

  std::filesystem::path command_log_path_;
  std::ostringstream command_log_;

  std::string last_error_;
  std::optional<builtin_interfaces::msg::Time> last_error_stamp_;
  Time last_health_{};

  /// Remote endpoints that do not match ours because of QoS; rings the loop. Before the
  /// endpoints: outlives their callbacks.
  dds::IncompatibleQosLog incompatible_qos_{[this] { wake(); }};

  // Declared last: destroyed first (endpoints before the participant).
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Writer<hrvo_msgs::msg::RobotTelemetry>> telemetry_writer_;
  std::unique_ptr<dds::Writer<hrvo_msgs::msg::Health>> health_writer_;
  /// The robots' lane and the others' (without DDS Security)...
  std::unique_ptr<dds::IdLanes<hrvo_msgs::msg::WheelCommand>> command_lanes_;
  /// ... or with DDS Security one reader per robot, in partition robot_<id>.
  std::vector<std::unique_ptr<dds::Reader<hrvo_msgs::msg::WheelCommand>>> command_readers_;
  std::unique_ptr<dds::Reader<hrvo_msgs::msg::EmergencyStop>> estop_reader_;
};

}  // namespace hrvo::bridge
