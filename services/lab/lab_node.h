// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <mutex>
#include <string>
#include <vector>

#include "hrvo/config/scenario.h"
#include "hrvo/dds/participant_config.h"
#include "hrvo/sys/unique_fd.h"
#include "lab_metrics.h"
#include "lab_views.h"
#include "mission_loop.h"

namespace hrvo::lab {

/// The launcher's DDS side: publishes the scenario's goals, watches states, telemetry and
/// commands (to know when the lab is ready and to show progress) and records every state for the
/// localization error. Every update rings an eventfd, so the launcher's loop waits on events.
class LabNode {
 public:
  /// @throws dds::DdsError
  LabNode(const dds::ParticipantConfig& participant, config::Scenario scenario);
  ~LabNode();
  LabNode(const LabNode&) = delete;
  LabNode& operator=(const LabNode&) = delete;

  /// Readable whenever something was received or matched; read() it to reset.
  [[nodiscard]] int eventFd() const { return event_fd_.get(); }
  void clearEvents() const;

  /// What the lab still lacks before the goals can go out ("" when ready): `goal_readers`
  /// matched Goal readers (every agent and the simulator), a state of every robot and obstacle,
  /// every robot's link up in Safe mode, its agent hearing states (its Health), a command from
  /// every robot's agent taken by the bridge
  /// (seen in its telemetry: with DDS Security the launcher may be matched to an agent that the
  /// bridge is not, and then the robot would never move).
  [[nodiscard]] std::string missing(int goal_readers) const;
  /// Publishes the Goal of every robot that has one (transient local: late joiners get it too).
  /// @return false if DDS refused one
  bool publishGoals();
  /// Publishes a new goal of one robot (its scenario's preferred speed); false if DDS refused
  /// it or the robot has no goal in the scenario.
  bool publishGoal(int robot_id, double x, double y);

  /// Copies the robots', the services' and the foreign views into `lab` under one lock, in the
  /// nodes its maps already have (copyReusingNodes): the launcher's loop does this on every DDS
  /// wake, with one LabSnapshot for the whole mission.
  void copyViewsInto(LabSnapshot& lab) const;
  /// The last Health of every instance that published one, by instance name.
  [[nodiscard]] std::map<std::string, HealthView> health() const;
  [[nodiscard]] ForeignStates foreignStates() const;
  /// Every state received so far.
  [[nodiscard]] std::vector<StateSample> states() const;

 private:
  struct Dds;
  void ring();

  config::Scenario scenario_;
  sys::UniqueFd event_fd_;
  mutable std::mutex mutex_;
  std::map<int, RobotView> robots_;   // guarded by mutex_
  std::vector<StateSample> states_;   // guarded by mutex_
  std::map<std::string, HealthView> health_;  // guarded by mutex_
  std::uint64_t foreign_states_ = 0;  // guarded by mutex_
  int last_foreign_id_ = -1;          // guarded by mutex_
  std::unique_ptr<Dds> dds_;          // last: its callbacks use the members above
};

}  // namespace hrvo::lab
