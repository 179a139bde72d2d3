#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/hrvo/planner.h"

namespace hrvo::agent {

/// One robot's state as the localization publishes it, in plain types. Times are seconds on the
/// wall clock (CLOCK_REALTIME, as in DDS stamps); positions in the floor frame W.
struct ObservedState {
  int robot_id = -1;
  double capture_time = 0.0;  ///< [s] capture time of the camera frame it came from
  /// [ns] The same capture time exactly as stamped, handed back in WheelOutput so that a command
  /// names its state without rounding (a double of 1.7e9 s only resolves ~0.2 us).
  std::int64_t capture_stamp_ns = 0;
  std::uint32_t sequence_number = 0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m]
  double heading = 0.0;                           ///< [rad]
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();  ///< [m/s]
  /// Covariance of (x, y, vx, vy) [m^2, m^2/s, m^2/s^2].
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  double radius = 0.0;  ///< [m]
  bool cooperative = true;
};

struct GoalInput {
  int robot_id = -1;
  Eigen::Vector2d goal_W = Eigen::Vector2d::Zero();  ///< [m]
  double preferred_speed = 0.0;                      ///< [m/s]
};

/// Why the wheels are stopped (kNone: driving).
enum class StopReason { kNone, kNoOwnState, kStaleState, kNoGoal, kArrived, kEmergencyStop };
const char* toString(StopReason reason);

/// What the agent publishes: wheel speeds and the capture time of the state they come from.
struct WheelOutput {
  double left = 0.0;                 ///< [m/s]
  double right = 0.0;                ///< [m/s]
  double state_capture_time = 0.0;   ///< [s]; 0 when no state was used
  std::int64_t state_capture_stamp_ns = 0;  ///< [ns] exact stamp of that state; 0 when none
  StopReason stop = StopReason::kNone;
  bool feasible = true;              ///< the HRVO had a free velocity (false: the fallback chose)
};

struct AgentConfig {
  int robot_id = 0;
  double wheel_base = 0.26;        ///< [m]
  double max_wheel_speed = 0.5;    ///< [m/s]
  double goal_radius = 0.05;       ///< [m]
  double neighbor_dist = 5.0;      ///< [m]
  int max_neighbors = 10;
  /// [s] Own state older than this (now - capture time) stops the robot; neighbours older than
  /// this relative to the own state are ignored.
  double stale_after = 0.5;
  double default_cycle = 1.0 / 15.0;  ///< [s] dt before two own frames have been seen
  double tau_cycles = 3.0;            ///< Section IV-B: tau = tau_cycles * dt
  PlannerOptions planner;             ///< mode, safety margin, fallback horizon (response time set per cycle)
};

/// Input counters, published on the Health topic.
struct AgentCounters {
  std::uint64_t states_received = 0;
  std::uint64_t dropped_not_finite = 0;
  std::uint64_t dropped_out_of_range = 0;
  std::uint64_t dropped_stale = 0;
  std::uint64_t goals_received = 0;
  std::uint64_t goals_dropped = 0;
  std::uint64_t commands = 0;
  std::uint64_t infeasible_cycles = 0;
};

/// The robot agent of Fig. 3, free of DDS, threads and clocks: states, goals and the emergency
/// stop go in with the current time, wheel speeds come out.
///
/// On each new own state it predicts the other robots' latest states to its capture time, keeps
/// the max_neighbors nearest within neighbor_dist, gives cooperative ones an HRVO* and
/// non-cooperative ones a VO* (sigmas from the covariances), chooses v_new and converts it with
/// Section IV-B (tau = tau_cycles * dt, dt from the frame stamps). It stops the robot while its own
/// state is missing or stale, it has no goal, it has arrived (until a different goal comes), or
/// the emergency stop is engaged, and resumes by itself when those clear.
///
/// Memory is bounded whatever ids arrive: when a robot it does not track yet sends a state, the
/// others whose latest state can no longer be used (older than 2 * stale_after at `now`) are
/// forgotten, and beyond kMaxTrackedRobots the new robot is dropped and counted out of range.
class AgentCore {
 public:
  /// Other robots tracked at most (the largest avoidance.max_neighbors the loader accepts).
  static constexpr std::size_t kMaxTrackedRobots = 1000;

  explicit AgentCore(const AgentConfig& config);

  /// Takes a state sample. Returns wheel speeds when it is this robot's own (valid, newer) state.
  /// Invalid samples (non-finite fields, radius <= 0, negative variances, stamp not moving forward)
  /// and a new robot beyond kMaxTrackedRobots are dropped and counted.
  std::optional<WheelOutput> onState(const ObservedState& state, double now);
  /// Takes a goal sample; other robots' goals are ignored, invalid ones dropped and counted.
  void onGoal(const GoalInput& goal);
  void onEmergencyStop(bool engaged);

  /// What to publish when no new own state arrived for a command period: a stop if any stop
  /// condition holds at `now`, otherwise the last wheel speeds.
  WheelOutput hold(double now) const;

  const AgentCounters& counters() const { return counters_; }
  /// Other robots whose latest state is kept (at most kMaxTrackedRobots).
  std::size_t trackedRobots() const { return others_.size(); }
  /// True once a state of this robot has been seen.
  bool seenOwnState() const { return own_.has_value(); }
  StopReason stopReason(double now) const;

 private:
  bool accept(const ObservedState& state);
  WheelOutput plan(double now);
  double cycleTime() const;

  AgentConfig config_;
  HrvoPlanner planner_;
  std::vector<ObservedState> others_;  // the latest state of each other robot, one per id
  std::optional<ObservedState> own_;
  std::optional<double> previous_own_capture_;
  std::optional<GoalInput> goal_;
  bool arrived_ = false;
  bool emergency_stop_ = false;
  WheelOutput last_;
  AgentCounters counters_;
  std::vector<std::pair<double, int>> candidates_;
  std::vector<NeighborDisc> neighbors_;
};

}  // namespace hrvo::agent
