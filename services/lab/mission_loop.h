// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hrvo/config/scenario.h"
#include "lab_views.h"

namespace hrvo::lab {

/// How the mission (or the soak) is run: from the lab file, the scenario and the command line.
struct MissionSettings {
  double max_time = 60.0;        ///< [s] the scenario's: the simulator ends the run by then
  double end_grace = 60.0;       ///< [s] beyond max_time before the run counts as hung
  double progress_period = 1.0;  ///< [s] between progress lines (a soak: at least 10 s)
  double health_silence = 5.0;   ///< [s] without Health: the service is dead or hung
  double telemetry_stale = 0.5;  ///< [s] older telemetry: the robot's link is not up
  /// (robot id, mission time [s]): SIGKILL that robot's agent then (a fault test).
  std::vector<std::pair<int, double>> kill_agents;
  /// A soak: robots shuttle between start and goal for this long [s]; absent: a mission that
  /// the simulator ends when every robot arrived or at max_time.
  std::optional<double> soak_duration;
  double soak_sample_period = 10.0;  ///< [s] between memory samples of a soak
};

/// The lab at one moment, as the launcher sees it over DDS and from its children.
struct LabSnapshot {
  double t = 0.0;            ///< [s] since the goals went out
  LabClock::time_point now;  ///< the same moment on the clock of the views' arrivals
  bool simulator_running = true;
  std::map<int, RobotView> robots;  ///< every robot and obstacle of the scenario
  std::map<std::string, HealthView> health;
  ForeignStates foreign;
};

/// A new goal for one robot (a soak's next leg).
struct GoalOrder {
  int robot_id = 0;
  Eigen::Vector2d goal_W = Eigen::Vector2d::Zero();
};

/// What the launcher must do after one look at the lab.
struct MissionStep {
  std::vector<int> kill_agents;         ///< robots whose agent gets SIGKILL now
  std::vector<GoalOrder> goals;         ///< goals to publish now
  std::optional<std::string> progress;  ///< a progress line to print
  bool sample_memory = false;           ///< sample every process's memory now (a soak)
  std::optional<std::string> failure;   ///< the run failed: stop everything
  bool done = false;                    ///< the mission (or soak) is over
  double wait = 0.0;  ///< [s] until the next step is due, should no event come first
};

/// The launcher's mission and soak as one loop free of DDS, processes and clocks: given what the
/// lab looks like now, it says what to do and when to look again. A mission ends when the
/// simulator does; a soak ends after its duration, every robot given its start as a new goal on
/// reaching its goal and back (legs). Both fail on a service whose Health went silent (except
/// agents it killed on purpose) and a mission on one the simulator did not end by max_time.
class MissionLoop {
 public:
  MissionLoop(config::Scenario scenario, MissionSettings settings);

  MissionStep step(const LabSnapshot& lab);

  /// Goals reached per robot with a goal (a soak's legs; 0 in a mission).
  [[nodiscard]] const std::map<int, int>& legs() const { return legs_; }
  /// Instances whose exit was ordered (killed agents): neither their end nor silence fails.
  [[nodiscard]] const std::set<std::string>& expectedExits() const { return expected_exits_; }

 private:
  void killDue(const LabSnapshot& lab, MissionStep& step);
  void orderNextLegs(const LabSnapshot& lab, MissionStep& step);

  config::Scenario scenario_;
  MissionSettings settings_;
  double progress_period_;
  double next_progress_;  // [s] mission time of the next progress line
  double next_sample_;    // [s] mission time of the next memory sample (a soak)
  std::set<int> killed_;
  std::set<std::string> expected_exits_;
  std::map<int, bool> to_goal_;  // a soak: heading for the goal (else for the start)
  std::map<int, int> legs_;
};

/// The launcher's view of arrival: the robot's estimate within its goal radius of `target_W`,
/// plus 2 cm for the estimate's noise (the world judges arrival on the truth).
bool estimateReached(const RobotView& view, const config::RobotSpec& spec,
                     const Eigen::Vector2d& target_W);

/// The progress line: arrivals (a soak: legs), the closest gap between any two robots, links
/// up on fresh telemetry, sample counts and what is wrong with a link or the domain.
std::string progressLine(const config::Scenario& scenario, const LabSnapshot& lab,
                         const std::map<int, int>& legs, double telemetry_stale,
                         std::optional<double> soak_duration);

/// The first instance (not in `ignored`) whose last Health is older than `silence` [s], as the
/// message that fails the run; nothing if every service speaks.
std::optional<std::string> silentService(const std::map<std::string, HealthView>& health,
                                         LabClock::time_point now, double silence,
                                         const std::set<std::string>& ignored);

}  // namespace hrvo::lab
