#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "hrvo/config/scenario.h"
#include "hrvo/estimation/kalman_filter.h"
#include "hrvo/hrvo/neighbor_index.h"
#include "hrvo/hrvo/planner.h"
#include "hrvo/hrvo/unseen_neighbor.h"
#include "hrvo/world/metrics.h"
#include "hrvo/world/world.h"

namespace hrvo::batch_sim {

/// The batch simulator's obstacle options: an 8 cm safety margin, room for neighbours that do not
/// reciprocate exactly (one in the fallback, say) and for one cycle of motion. Chosen on dense
/// antipodal crowds of 256-1024 robots: 3 cm left 1-4 cm contacts there, 8 cm none.
inline ObstacleOptions defaultObstacleOptions() {
  ObstacleOptions options;
  options.safety_margin = 0.08;
  return options;
}

/// A dropout fixed in advance, on top of the scenario's random ones (tests, what-if runs).
struct ScriptedDropout {
  int robot_index = 0;  ///< index into the scenario's robots (file order)
  double start = 0.0;   ///< [s] captures at or after this are not measured...
  double end = 0.0;     ///< [s] ...until this (exclusive)
};

struct BatchOptions {
  AvoidanceMode mode = AvoidanceMode::kHrvo;
  std::uint64_t seed = 1;
  /// Replaces the scenario's kinematics when set.
  std::optional<config::Kinematics> kinematics;
  ObstacleOptions obstacle = defaultObstacleOptions();
  /// [s] Collisions the fallback must avoid when no velocity is outside every cone.
  double fallback_time_horizon = 10.0;
  /// tau of Section IV-B in units of the time step (the paper: 3); holonomic robots reach the new
  /// velocity over the same tau, and the planner looks that far ahead (PlannerOptions).
  double tau_steps = 3.0;
  /// How neighbours that the sensing model has not measured for a while are avoided, as the
  /// robot agent does (common/hrvo unseen_neighbor.h), except that a neighbour's reach grows at
  /// its own scenario max_speed, which the simulator knows.
  UnseenPolicy unseen;
  /// false: unseen neighbours are not widened and stay cooperative (for comparisons only; the
  /// agent always widens).
  bool widen_unseen = true;
  /// [s] A robot whose own newest measurement is older than this is commanded velocity zero
  /// (the agent's stale_after) until it is measured again: differential-drive wheels stop at
  /// once, a holonomic robot slows over tau like for any new velocity.
  double stale_after = 0.5;
  /// Dropouts in addition to the scenario's sensing.dropout_rate; need a sensing model.
  std::vector<ScriptedDropout> scripted_dropouts;
};

/// Parses "hrvo", "rvo" or "vo".
std::optional<AvoidanceMode> parseMode(const std::string& text);
std::string modeName(AvoidanceMode mode);

/// The whole scenario in one process, synchronously: every step each robot senses the others
/// (exactly, or through the sensing model's noisy, delayed Kalman estimates), plans with HRVO,
/// converts to wheel speeds, and the world integrates. Deterministic for a given seed.
///
/// With the sensing model, a robot in a dropout is not measured: its filter only predicts. Like
/// the robot agent, every robot grows the disc of a neighbour by the time the neighbour has gone
/// unmeasured longer than itself (predictUnseen: a cooperative one for at most
/// unseen.cooperative_stop_within, since its own agent stops it), avoids it as non-cooperative once
/// that exceeds unseen.reciprocity_timeout, and stops while its own newest measurement is older
/// than stale_after.
class BatchSimulation {
 public:
  BatchSimulation(const config::Scenario& scenario, const BatchOptions& options);

  /// One sensing/acting cycle. Returns false once the run is over (all arrived or max_time).
  bool step();
  bool finished() const;

  const world::World& world() const { return world_; }
  /// Metrics so far (final once finished()).
  world::Metrics metrics() const;

 private:
  struct Estimate {
    estimation::ConstantVelocityKalmanFilter filter;
    std::vector<std::pair<double, Eigen::Vector2d>> pending;  // capture time, measured position
    double last_capture = 0.0;    // [s] capture time of the newest delivered measurement
    double next_dropout = 0.0;    // [s] start of the next random dropout
    double dropout_until = -1.0;  // [s] end of the current dropout (exclusive)
  };
  /// A neighbour candidate of one agent: index into world robots, how far its disc grew [m].
  struct Candidate {
    double key;  // [m] centre distance minus growth: its disc's reach, nearest first
    int index;
    double growth;
    UnseenNeighbor neighbor;  // as it is avoided (predicted and grown when unseen)
  };

  void sense();
  bool inDropout(int index, double capture_time);
  DiscState perceived(int index) const;
  /// [s] How much longer than robot `self` robot `other` has gone unmeasured (<= 0: not longer).
  double unseenFor(int self, int other) const;
  /// Robot `other` as robot `self` avoids it: predicted and grown for the time it has gone
  /// unmeasured longer than `self` (predictUnseen), reciprocating or not.
  UnseenNeighbor unseenView(int self, int other) const;
  /// Fills neighbor_discs_ for the agent at seen-slot `slot`; returns true if any was widened.
  bool gatherNeighbors(int slot, const std::vector<int>& seen);

  config::Scenario scenario_;
  BatchOptions options_;
  world::World world_;
  world::MetricsRecorder recorder_;
  std::vector<HrvoPlanner> planners_;
  NeighborIndex index_;
  std::vector<Vector2> positions_;
  std::vector<Neighbor> neighbors_;
  std::vector<NeighborDisc> neighbor_discs_;
  std::vector<DiscState> views_;
  std::vector<Vector2> new_velocities_;
  std::vector<Estimate> estimates_;
  std::vector<int> behind_slots_;  // seen slots of robots measured less recently than the newest
  std::vector<char> is_behind_;    // per seen slot
  std::vector<Candidate> candidates_;
  std::mt19937_64 rng_;
  double next_capture_time_ = 0.0;
  double solver_seconds_ = 0.0;
  long agent_steps_ = 0;
  int infeasible_ = 0;
  long unseen_neighbor_steps_ = 0;
  long stale_stop_steps_ = 0;
  int dropouts_started_ = 0;
};

}  // namespace hrvo::batch_sim
