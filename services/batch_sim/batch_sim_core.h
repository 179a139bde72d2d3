// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "hrvo/config/scenario.h"
#include "hrvo/estimation/kalman_filter.h"
#include "hrvo/hrvo/neighbor_index.h"
#include "hrvo/hrvo/planner.h"
#include "hrvo/hrvo/unseen_neighbor.h"
#include "hrvo/world/metrics.h"
#include "hrvo/world/world.h"

#include "hrvo/agent/agent_core.h"

namespace hrvo::batch_sim {

/// The batch simulator's obstacle options: an 8 cm safety margin, room for neighbours that do not
/// reciprocate exactly (one in the fallback, say) and for one cycle of motion. Chosen on dense
/// antipodal crowds of 256-1024 robots: 3 cm left 1-4 cm contacts there, 8 cm none. A stuck
/// robot avoids collisions within 10 s only (the agent's default, agent::kDefaultTimeHorizon):
/// with every collision counted, robots arriving into a lattice of others at rest (blocks.yaml)
/// were boxed in for good a few centimetres from their goals.
inline ObstacleOptions defaultObstacleOptions() {
  ObstacleOptions options;
  options.safety_margin = 0.08;
  options.time_horizon = agent::kDefaultTimeHorizon;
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
  /// tau of Section IV-B in frame periods (the paper: 3); holonomic robots reach the new
  /// velocity over the same tau, and the planner looks that far ahead (PlannerOptions).
  double tau_steps = 3.0;
  /// How neighbours that the sensing model has not measured for a while are avoided (the agent's
  /// unseen settings). Absent: the agent's defaults, with neighbor_max_speed raised to the
  /// fastest robot or obstacle of the scenario.
  std::optional<UnseenPolicy> unseen;
  /// [s] The agents' stale_after: a robot whose own newest measurement is older stops.
  double stale_after = 0.5;
  /// Dropouts in addition to the scenario's sensing.dropout_rate; need a sensing model.
  std::vector<ScriptedDropout> scripted_dropouts;
};

/// Parses "hrvo", "rvo" or "vo".

/// The agent settings that robot `spec` of `scenario` runs with in the batch simulator.
agent::AgentConfig agentConfigFor(const config::RobotSpec& spec, const config::Scenario& scenario,
                                  const BatchOptions& options);

/// The whole scenario in one process, on a virtual clock: each robot with a goal runs the robot
/// agent's own decision (agent::AgentCore, the code that drives the lab's robots), fed by a model
/// of the localization, and the world integrates the commands. Deterministic for a given seed.
///
/// Without a sensing model the localization is exact and publishes every step. With one, the
/// camera captures at sensing.rate_hz, each tag measurement gets Gaussian noise and reaches the
/// Kalman filter (the localization's) after sensing.latency; every delivered frame publishes
/// every robot's estimate, and the agents plan on it. A robot in a dropout is not measured: it
/// is published with its last measured estimate and last_seen time, as the localization does,
/// and the agents grow it by how long it went unseen; its own agent slows and stops it. Between
/// frames the agents hold their commands (AgentCore::hold).
///
/// Neighbours are preselected with a spatial index, then chosen by the agent's own rule: the
/// preselection always holds every robot that ranks among an agent's max_neighbors nearest.
class BatchSimulation {
 public:
  BatchSimulation(const config::Scenario& scenario, const BatchOptions& options);

  /// One sensing/acting cycle. Returns false once the run is over (all at their goals, or
  /// max_time).
  bool step();
  [[nodiscard]] bool finished() const;

  [[nodiscard]] const world::World& world() const { return world_; }
  /// Metrics so far (final once finished()).
  [[nodiscard]] world::Metrics metrics() const;

  /// The states published for the last frame, one per robot measured at least once.
  [[nodiscard]] std::span<const agent::ObservedState> lastFrame() const { return frame_; }
  /// The agents' virtual wall clock at `mission_time` [s] (their stamps must lie after the epoch).
  static WallTime agentClock(double mission_time);
  /// The robots of lastFrame() that robot `robot_index` plans against, as its agent sees them
  /// (agent::predictNeighbor): a superset of those among its max_neighbors nearest. Empty when
  /// it is not in the frame.
  std::vector<agent::PredictedNeighbor> preselected(int robot_index);
  /// The agent of robot `robot_index`, or nullptr for a robot without one (no goal, or a
  /// non-cooperative obstacle).
  [[nodiscard]] const agent::AgentCore* agent(int robot_index) const;

 private:
  struct Measurement {
    double capture_time;  // [s] mission time
    Eigen::Vector2d p_W;
    double heading;
  };
  struct Estimate {
    estimation::ConstantVelocityKalmanFilter filter;
    std::vector<Measurement> pending;  // captured, not yet delivered
    double last_capture = -1.0;        // [s] capture time of the newest delivered measurement
    double heading = 0.0;              // [rad] of that measurement
    double next_dropout = 0.0;         // [s] start of the next random dropout
    double dropout_until = -1.0;       // [s] end of the current dropout (exclusive)
  };

  // Captures and delivers measurements; returns the capture time of a frame to publish, if any.
  std::optional<double> sense();
  bool inDropout(int index, double capture_time);
  void publish(double capture_time);
  void preselect(int slot, std::vector<agent::PredictedNeighbor>& out);

  config::Scenario scenario_;
  BatchOptions options_;
  world::World world_;
  world::MetricsRecorder recorder_;
  std::vector<std::optional<agent::AgentCore>> agents_;  // per robot
  std::vector<agent::WheelOutput> commands_;             // per robot, the latest
  std::vector<Estimate> estimates_;
  std::vector<double> captures_pending_;  // [s] frames captured, not yet delivered
  double next_capture_time_ = 0.0;
  // The last published frame, its robots as the agents see them, and where each grown disc is
  // (for the index).
  std::vector<agent::ObservedState> frame_;
  std::vector<agent::PredictedNeighbor> frame_predicted_;
  std::vector<int> frame_robot_;    // robot index of each frame_ entry
  std::vector<int> slot_of_robot_;  // frame_ slot per robot, -1 if absent
  std::vector<Vector2> reach_centres_;
  std::vector<double> reach_sigmas_;
  double max_reach_sigma_ = 0.0;
  WallTime frame_time_;  // virtual clock of the frame
  UnseenPolicy frame_policy_;
  NeighborIndex index_;
  std::vector<Neighbor> found_;
  std::vector<double> gaps_;
  std::vector<agent::PredictedNeighbor> candidates_;
  std::mt19937_64 rng_;
  double decision_seconds_ = 0.0;
  long agent_steps_ = 0;
  long infeasible_ = 0;
  long unseen_neighbor_steps_ = 0;
  long stale_stop_steps_ = 0;
  int dropouts_started_ = 0;
};

}  // namespace hrvo::batch_sim
