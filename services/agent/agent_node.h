// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "agent_config.h"
#include "hrvo/agent/agent_core.h"
#include "hrvo/dds/dds.h"

namespace hrvo::agent {

/// The DDS side of one agent: reads every RobotState, this robot's Goal and the EmergencyStop,
/// feeds them to AgentCore on one thread, and writes this robot's WheelCommand (on each own state,
/// and at least every command period so the bridge's deadline holds) and Health.
class AgentNode {
 public:
  /// @throws dds::DdsError when the participant or an endpoint cannot be created.
  explicit AgentNode(const AgentSettings& settings);
  ~AgentNode();
  AgentNode(const AgentNode&) = delete;
  AgentNode& operator=(const AgentNode&) = delete;

  /// Runs until `stop` becomes true (checked at least every command period); sends a last stop.
  void run(const std::atomic<bool>& stop);

 private:
  void publish(const WheelOutput& output, WallTime now);
  void publishHealth(WallTime now);

  AgentSettings settings_;
  AgentCore core_;

  std::mutex mutex_;
  std::condition_variable wake_;
  // The newest unprocessed state of each robot (slots are kept, emptied, so no allocation per
  // sample once every robot has been seen).
  std::map<int, std::optional<ObservedState>> states_;
  std::size_t pending_states_ = 0;
  std::uint64_t superseded_ = 0;  // states replaced by a newer one before the agent took them
  std::uint64_t inbox_refused_ = 0;  // states of new ids beyond kMaxInboxRobots
  static constexpr std::size_t kMaxInboxRobots = 2 * AgentCore::kMaxTrackedRobots;
  std::optional<GoalInput> goal_;
  std::optional<bool> emergency_stop_;
  std::uint64_t samples_lost_ = 0;
  std::uint64_t deadline_misses_ = 0;

  std::uint32_t sequence_ = 0;
  std::string last_error_;
  std::optional<WallTime> last_error_time_;
  std::uint64_t untimely_reported_ = 0;  // dropped_untimely at the last Health
  int state_writers_ = 0;  // RobotState writers matched now (guarded by mutex_)
  int goal_writers_ = 0;   // Goal writers matched now (guarded by mutex_)
  std::uint64_t foreign_goals_ = 0;  // goals for other robots that reached it (guarded by mutex_)

  // Declared last: destroyed first, so no callback runs into a destroyed inbox.
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Writer<hrvo_msgs::msg::WheelCommand>> command_writer_;
  std::unique_ptr<dds::Writer<hrvo_msgs::msg::Health>> health_writer_;
  std::unique_ptr<dds::IdLanes<hrvo_msgs::msg::RobotState>> state_lanes_;  // lab_ids and the rest
  std::unique_ptr<dds::Reader<hrvo_msgs::msg::Goal>> goal_reader_;
  std::unique_ptr<dds::Reader<hrvo_msgs::msg::EmergencyStop>> estop_reader_;
};

/// A RobotState sample in the core's plain types.
ObservedState toObservedState(const hrvo_msgs::msg::RobotState& sample);

}  // namespace hrvo::agent
