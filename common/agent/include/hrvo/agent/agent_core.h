// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hrvo/arena/roadmap.h"
#include "hrvo/arena/static_map.h"
#include "hrvo/base/stamp_window.h"
#include "hrvo/base/time.h"
#include "hrvo/hrvo/planner.h"
#include "hrvo/hrvo/unseen_neighbor.h"

namespace hrvo::agent {

/// What the localization says of a robot's tag (RobotState.track_status).
enum class TrackStatus {
  kMeasured,   ///< measured in the frame of capture_time
  kPredicted,  ///< unseen since last_seen_time, still there
  kLeftView,   ///< left the camera's view: forget it
};

/// One robot's state as the localization publishes it, in plain types. Times are on the wall
/// clock (CLOCK_REALTIME, as in DDS stamps, hrvo/base/time.h); positions in the floor frame W.
struct ObservedState {
  int robot_id = -1;
  /// Capture time of the camera frame it came from, exactly as stamped (a command names its
  /// state by it). Not after the epoch: unset, refused.
  WallTime capture_time;
  std::uint32_t sequence_number = 0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m]
  double heading = 0.0;                           ///< [rad]
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();  ///< [m/s]
  /// Covariance of (x, y, vx, vy) [m^2, m^2/s, m^2/s^2].
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  double radius = 0.0;  ///< [m]
  bool cooperative = true;
  TrackStatus status = TrackStatus::kMeasured;
  /// Capture time of the last frame that measured the tag; absent: capture_time (a publisher
  /// that does not track it). Never after capture_time.
  std::optional<WallTime> last_seen_time;
};

struct GoalInput {
  int robot_id = -1;
  Eigen::Vector2d goal_W = Eigen::Vector2d::Zero();  ///< [m]
  double preferred_speed = 0.0;                      ///< [m/s]
};

/// Why the wheels are stopped (kNone: driving, or standing at the goal ready to step aside).
enum class StopReason { kNone, kNoOwnState, kStaleState, kNoGoal, kEmergencyStop };
const char* toString(StopReason reason);

/// What the agent publishes: wheel speeds and the capture time of the state they come from.
struct WheelOutput {
  double left = 0.0;                 ///< [m/s]
  double right = 0.0;                ///< [m/s]
  std::optional<WallTime> state_capture_time;  ///< of the state used; none before the first
  StopReason stop = StopReason::kNone;
  bool feasible = true;              ///< the HRVO had a free velocity (false: the fallback chose)
  /// Within goal_radius of the goal: the preferred velocity is zero, the robot moves only to let
  /// others pass (and then returns).
  bool at_goal = false;
  /// Backing away from a robot it was stuck against (AgentConfig::yield).
  bool yielding = false;
  /// [m/s] The chosen velocity v_new in W, limited like the wheels (zero when stopped): what a
  /// holonomic robot would be commanded.
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

/// [s] The agents' default time horizon for robots (ObstacleOptions::time_horizon), used only
/// while the robot is stuck (AgentConfig::Yield): then collisions within 10 s are avoided, so
/// that a robot boxed in by neighbours at rest can still creep towards its goal instead of being
/// held by cones of robots it would reach only after minutes. Moving, it avoids every collision
/// ahead, as in the paper (a horizon for all let dense crowds touch: 18 pairs in crowd_1024).
inline constexpr double kDefaultTimeHorizon = 10.0;

/// The planner options an agent starts from: the paper's, with kDefaultTimeHorizon.
inline PlannerOptions defaultPlannerOptions() {
  PlannerOptions options;
  options.obstacle.time_horizon = kDefaultTimeHorizon;
  return options;
}

struct AgentConfig {
  int robot_id = 0;
  double wheel_base = 0.26;        ///< [m]
  double max_wheel_speed = 0.5;    ///< [m/s]
  /// [m] The robot comes to rest within half of it and, pushed off, drives back once beyond it;
  /// at rest it only gives way.
  double goal_radius = 0.05;
  /// [s] At rest on its goal the robot moves only for a neighbour it would touch within this
  /// long at the current velocities (margins and sigmas included).
  /// Longer than a neighbour that creeps closer at the slowest its cone allows takes to touch
  /// (twice the time horizon: each robot takes half), so that a robot at rest in a narrow
  /// passage steps aside for one that waits to pass.
  double rest_horizon = 3.0 * kDefaultTimeHorizon;
  double neighbor_dist = 5.0;      ///< [m]
  int max_neighbors = 10;
  /// [s] Own state older than this (now - the capture time of the last frame that measured the
  /// robot) stops the robot. Neighbours are never ignored for their age: UnseenPolicy.
  double stale_after = 0.5;
  /// [s] Own state older than one frame period (default_cycle) plus this: the speed limit falls
  /// linearly from full to 0 at stale_after (slower on late data, then stopped).
  double slow_after = 0.1;
  /// A state stamped more than max_ahead ahead of the agent's clock, or captured more than
  /// max_behind ago, is refused: the lab's clocks agree far better, a state from the future would
  /// win over every true one after it, and one from another time would enter as a new neighbour
  /// grown by hours. Its robot is kept as last heard of (UnseenPolicy); a robot whose states come
  /// max_behind late has long been stopped (stale_after).
  StampWindow accepted_stamps{0.25, 2.0};
  UnseenPolicy unseen;              ///< how neighbours not measured lately are grown
  double default_cycle = 1.0 / 15.0;  ///< [s] dt before two own frames have been seen
  double tau_cycles = 3.0;            ///< Section IV-B: tau = tau_cycles * dt
  /// The lab's robots and moving obstacles: always tracked. Robots not listed share the other
  /// kMaxTrackedRobots - lab_ids.size() places, so a flood of strange ids cannot take theirs.
  /// Empty: every id alike. At most kMaxTrackedRobots / 2 ids.
  std::vector<int> lab_ids;
  /// Mode, safety margin, horizons (the response time is set per cycle).
  PlannerOptions planner = defaultPlannerOptions();
  /// The lab's walls and static obstacles, the same for every agent (shared, never changed);
  /// null or empty: the open plane.
  std::shared_ptr<const arena::StaticMap> map;
  /// Breaking deadlocks where velocity obstacles alone leave robots facing each other at rest (a
  /// door one robot wide, a queue through a gap): the nearest free velocity to each one's
  /// preferred velocity is standing still, for ever. Without messages: each robot that is stuck
  /// backs away after a delay staggered by its id, so that one of them goes first and makes room.
  struct Yield {
    /// [s] Not at the goal and no further than stall_speed * preferred speed * stalled_after
    /// from where it stood stalled_after * (1 + s) ago, s in [0, 1) spread over the ids: stuck.
    double stalled_after = 2.0;
    double stall_speed = 0.2;
    /// [m] Stuck with a cooperative robot ahead (towards where it wants to go) whose gap
    /// (distance less both radii) is below this, the robot backs away from it at its preferred
    /// speed...
    double gap = 0.3;
    /// [s] ...for this long (renewed while it stays stuck). 0 turns yielding off.
    double duration = 3.0;
    /// [s] On a map, held up this long by robots at rest close ahead (parked in the passage its
    /// route takes), the robot routes round them as if they were obstacles...
    double detour_after = 8.0;
    /// [s] ...for this long.
    double detour_for = 30.0;
  };
  Yield yield;
};

/// Input counters, published on the Health topic.
struct AgentCounters {
  std::uint64_t states_received = 0;
  std::uint64_t dropped_not_finite = 0;
  std::uint64_t dropped_out_of_range = 0;
  std::uint64_t dropped_stale = 0;
  /// States stamped outside accepted_stamps around the agent's clock.
  std::uint64_t dropped_untimely = 0;
  std::uint64_t goals_received = 0;
  std::uint64_t goals_dropped = 0;
  std::uint64_t commands = 0;
  std::uint64_t infeasible_cycles = 0;
  /// Commands sent slowed or stopped because the own state was late (DataAge).
  std::uint64_t slowed_commands = 0;
  /// Plans that avoided at least one neighbour not measured in the own state's frame.
  std::uint64_t unseen_neighbor_plans = 0;
  std::uint64_t neighbors_left_view = 0;  ///< neighbours forgotten because they left the view
  /// Plans on a map that found no route from the robot to its goal (it headed straight for it).
  std::uint64_t unrouted_plans = 0;
  /// Times the robot began to back away from a robot it was stuck against (AgentConfig::yield).
  std::uint64_t yields = 0;
  /// Times it routed round robots at rest that held it up (AgentConfig::Yield::detour_after).
  std::uint64_t detours = 0;
};

/// How old the data of the last command was, and what the agent did about it.
struct DataAge {
  double own = 0.0;             ///< [s] now - last measurement of the own robot
  double speed_scale = 1.0;     ///< in [0, 1]: the fraction of full speed allowed
  double oldest_neighbor = 0.0; ///< [s] longest a neighbour in the last plan had gone unseen
};

/// Another robot as a plan at time `at` avoids it: its estimate predicted to `at` and grown for
/// the time it went unmeasured (predictUnseen), sigmas from its covariance; with what the plan
/// reports of it. Every agent of a frame sees a robot alike, so a caller that plans many agents
/// on one frame (the batch simulator) predicts each robot once.
struct PredictedNeighbor {
  int robot_id = -1;
  WallTime at;              ///< the plan's time: the own state's capture time
  UnseenNeighbor neighbor;  ///< predicted to `at`, grown
  double unseen = 0.0;      ///< [s] at - its last measurement
  bool late = false;        ///< not measured in its latest state, or that state over a frame old
};

/// `other` as seen by a plan at `t` with `policy` (an agent's AgentCore::neighborPolicy(), whose
/// frame_allowance is the agent's frame period).
PredictedNeighbor predictNeighbor(const ObservedState& other, WallTime t,
                                  const UnseenPolicy& policy);

/// The robot agent of Fig. 3, free of DDS, threads and clocks: states, goals and the emergency
/// stop go in with the current time, wheel speeds come out.
///
/// On each new own state it predicts the other robots' latest states to its capture time, grows
/// those not measured in that frame by how far they could have moved since (predictUnseen), keeps
/// the max_neighbors nearest within neighbor_dist, gives cooperative ones an HRVO* and
/// non-cooperative ones (and those unseen past unseen.reciprocity_timeout) a VO* (sigmas from the
/// covariances), chooses v_new and converts it with Section IV-B (tau = tau_cycles * dt, dt from
/// the frame stamps). It stops the robot while its own state is missing or stale, it has no goal,
/// or the emergency stop is engaged, and resumes by itself when those clear. Late own data first
/// lowers the speed limit (slow_after), then stops.
///
/// With a static map it avoids the walls within planner.wall_time_horizon (makeWallObstacle) and
/// heads for the next corner of its shortest route round the obstacles (arena::Roadmap, built
/// for its radius plus the safety margin) rather than straight at the goal.
///
/// A robot at its goal keeps deciding, as every robot does in the paper: its preferred velocity
/// is zero within goal_radius, so it stands still until a neighbour needs its place, steps aside
/// reciprocally, and drives back.
///
/// A neighbour once seen is avoided until the localization says it left the view: a robot whose
/// states stop arriving keeps its last state, growing with its age. Memory is bounded whatever
/// ids arrive: beyond kMaxTrackedRobots a new robot is dropped and counted out of range (places
/// for the robots of lab_ids are kept free).
class AgentCore {
 public:
  /// Other robots tracked at most (the largest avoidance.max_neighbors the loader accepts).
  static constexpr std::size_t kMaxTrackedRobots = 1000;

  explicit AgentCore(const AgentConfig& config);

  /// Takes a state sample. Returns wheel speeds when it is this robot's own (valid, newer) state.
  /// Invalid samples (non-finite fields, radius <= 0, negative variances, stamp not moving
  /// forward, stamp outside accepted_stamps around `now`) and a
  /// new robot beyond kMaxTrackedRobots are dropped and counted.
  std::optional<WheelOutput> onState(const ObservedState& state, WallTime now);
  /// Takes this robot's own state like onState, but plans against `others` (the other robots
  /// predicted to state.capture_time with neighborPolicy(), any order) instead of the states kept
  /// from onState. For a caller that preselects candidates from a crowd (the batch simulator's
  /// spatial index); the result is the same as onState's whenever `others` holds every robot that
  /// ranks among the max_neighbors nearest. A prediction for another time is a programming error.
  std::optional<WheelOutput> onOwnState(const ObservedState& state, WallTime now,
                                        std::span<const PredictedNeighbor> others);
  /// Takes a goal sample; other robots' goals are ignored, invalid ones dropped and counted.
  void onGoal(const GoalInput& goal);
  void onEmergencyStop(bool engaged);

  /// What to publish when no new own state arrived for a command period: a stop if any stop
  /// condition holds at `now`, otherwise the last wheel speeds.
  [[nodiscard]] WheelOutput hold(WallTime now) const;

  [[nodiscard]] const AgentCounters& counters() const { return counters_; }
  /// How this agent grows neighbours it has not seen lately (the configured UnseenPolicy, its
  /// frame allowance one default cycle).
  [[nodiscard]] const UnseenPolicy& neighborPolicy() const { return neighbor_policy_; }
  /// Other robots whose latest state is kept (at most kMaxTrackedRobots).
  [[nodiscard]] std::size_t trackedRobots() const { return others_.size(); }
  /// True once a state of this robot has been seen.
  [[nodiscard]] bool seenOwnState() const { return own_.has_value(); }
  [[nodiscard]] StopReason stopReason(WallTime now) const;
  /// The age of the data behind the command that hold(now) would send.
  [[nodiscard]] DataAge dataAge(WallTime now) const;
  /// The neighbours of the last plan as avoided (predicted, grown), for inspection and tests.
  [[nodiscard]] std::span<const NeighborDisc> lastNeighbors() const { return neighbors_; }
  [[nodiscard]] const HrvoPlanner& planner() const { return planner_; }
  /// [s] capture time - now of the last state refused as untimely (positive: from the future).
  [[nodiscard]] std::optional<double> lastUntimelyOffset() const { return last_untimely_offset_; }
  /// The velocity the last plan chose (before the conversion to wheel speeds).
  [[nodiscard]] const VelocityChoice& lastChoice() const { return last_choice_; }
  /// Where the last plan headed: a corner of the route, or the goal (none before a plan).
  [[nodiscard]] std::optional<Vector2> lastWaypoint() const { return last_waypoint_; }

 private:
  bool accept(const ObservedState& state, WallTime now);
  // Takes a valid own state and plans on it against `others`; nothing if it is not newer.
  std::optional<WheelOutput> planOwn(const ObservedState& state, WallTime now,
                                     std::span<const PredictedNeighbor> others);
  WheelOutput plan(WallTime now, std::span<const PredictedNeighbor> others);
  // True if `self` would touch a neighbour of neighbors_ within `horizon` [s].
  [[nodiscard]] bool contactWithin(const DiscState& self, double horizon) const;
  // Fills neighbors_ with the max_neighbors nearest of `others` (nearest first, ties by id).
  void selectNeighbors(const ObservedState& own, std::span<const PredictedNeighbor> others);
  [[nodiscard]] double cycleTime() const;
  // [s] now - the last measurement of the own robot (infinite without one).
  [[nodiscard]] double ownAge(WallTime now) const;
  // Fraction of full speed allowed with own data `age` old (1 fresh, 0 stale).
  [[nodiscard]] double speedScale(double age) const;
  // [m/s] Towards the goal, or the next corner of the route to it, at `speed`; slower near the
  // goal, so as to reach it in no less than `approach_time` [s].
  Vector2 preferredVelocityFor(const ObservedState& own, double speed, double approach_time);
  // Whether to give way this cycle (AgentConfig::yield), from the last choice and neighbours_;
  // starts a detour when held up by robots at rest.
  bool updateYield(const ObservedState& own, const Vector2& v_pref);
  // Whether `neighbor` is within Yield::gap of the own disc, towards v_pref.
  [[nodiscard]] bool closeAhead(const ObservedState& own, const NeighborDisc& neighbor,
                                const Vector2& v_pref) const;
  // A route round the map and the robots at rest close ahead, for Yield::detour_for.
  void planDetour(const ObservedState& own, const Vector2& v_pref, WallTime t);

  AgentConfig config_;
  UnseenPolicy neighbor_policy_;
  HrvoPlanner planner_;
  std::vector<ObservedState> others_;  // the latest state of each other robot, one per id
  std::size_t listed_tracked_ = 0;     // of them, robots of config_.lab_ids
  std::optional<ObservedState> own_;
  std::optional<WallTime> previous_own_capture_;
  std::optional<GoalInput> goal_;
  bool at_goal_ = false;  // resting at the goal (see plan)
  bool emergency_stop_ = false;
  WheelOutput last_;
  double last_speed_scale_ = 1.0;  // the scale last_ was planned with
  double last_oldest_neighbor_ = 0.0;
  std::optional<double> last_untimely_offset_;
  VelocityChoice last_choice_;
  AgentCounters counters_;
  struct Candidate {
    double gap;  // [m] from the own centre to the edge of its grown disc
    int robot_id;
    const PredictedNeighbor* neighbor;  // into plan()'s `others`: valid during plan() only
  };
  std::vector<Candidate> candidates_;         // this plan's, nearest first
  std::vector<PredictedNeighbor> predicted_;  // others_ as seen by this plan (onState)
  std::vector<NeighborDisc> neighbors_;
  std::vector<WallSegment> walls_;        // of config_.map, free side left
  std::optional<arena::Roadmap> roadmap_;  // built on the first plan (needs the own radius)
  bool route_stale_ = true;               // the goal changed since the roadmap's setGoal
  std::optional<Vector2> last_waypoint_;
  std::optional<WallTime> stalled_since_;  // since when it has stayed near stalled_at_
  Vector2 stalled_at_ = Vector2::Zero();
  bool stuck_ = false;  // by the last updateYield
  std::optional<WallTime> yield_until_;
  std::optional<arena::Roadmap> detour_;  // round robots at rest, until detour_until_
  WallTime detour_until_;
  Vector2 yield_away_ = Vector2::Zero();  // unit, away from the robot given way to
};

}  // namespace hrvo::agent
