// SPDX-License-Identifier: Apache-2.0
#include "batch_sim_core.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>

#include "hrvo/kinematics/differential_drive.h"

namespace hrvo::batch_sim {
namespace {

// [m^2/s^3] Filter process noise when the scenario's sensing gives no velocity_sigma.
constexpr double kDefaultAccelNoiseDensity = 2e-3;
// [m] Smallest measurement sigma the filter assumes (a perfect sensor would make it singular).
constexpr double kMinPositionSigma = 1e-4;

}  // namespace

namespace {


config::Scenario withKinematics(config::Scenario scenario,
                                const std::optional<config::Kinematics>& kinematics) {
  if (kinematics) scenario.kinematics = *kinematics;
  return scenario;
}

double framePeriod(const config::Scenario& scenario) {
  return scenario.sensing ? 1.0 / scenario.sensing->rate_hz : scenario.time_step;
}

bool hasAgent(const config::RobotSpec& spec) { return spec.goal_W && spec.cooperative; }

// The agents' unseen settings: the options', or the defaults with an unseen neighbour's reach
// growing at the fastest speed anything in the scene has.
UnseenPolicy unseenPolicyFor(const config::Scenario& scenario, const BatchOptions& options) {
  if (options.unseen) return *options.unseen;
  UnseenPolicy policy;
  for (const config::RobotSpec& robot : scenario.robots) {
    const double speed = robot.velocity_W ? robot.velocity_W->norm() : robot.max_speed;
    policy.neighbor_max_speed = std::max(policy.neighbor_max_speed, speed);
  }
  return policy;
}

}  // namespace

agent::AgentConfig agentConfigFor(const config::RobotSpec& spec, const config::Scenario& scenario,
                                  const BatchOptions& options) {
  agent::AgentConfig config;
  config.robot_id = spec.id;
  config.wheel_base = spec.wheel_base;
  config.max_wheel_speed = spec.max_speed;
  config.goal_radius = spec.goal_radius;
  config.neighbor_dist = spec.neighbor_dist;
  config.max_neighbors = spec.max_neighbors;
  config.stale_after = options.stale_after;
  config.unseen = unseenPolicyFor(scenario, options);
  config.default_cycle = framePeriod(scenario);
  config.tau_cycles = options.tau_steps;
  config.planner.mode = options.mode;
  config.planner.obstacle = options.obstacle;
  config.planner.solver.time_step = scenario.time_step;
  config.planner.solver.fallback_time_horizon = options.fallback_time_horizon;
  if (!scenario.map.empty()) config.map = std::make_shared<const arena::StaticMap>(scenario.map);
  return config;
}

BatchSimulation::BatchSimulation(const config::Scenario& scenario, const BatchOptions& options)
    : scenario_(withKinematics(scenario, options.kinematics)),
      options_(options),
      world_(scenario_),
      rng_(options.seed) {
  const std::size_t count = scenario_.robots.size();
  agents_.resize(count);
  commands_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const config::RobotSpec& spec = scenario_.robots[i];
    if (!hasAgent(spec)) continue;
    agents_[i].emplace(agentConfigFor(spec, scenario_, options_));
    agents_[i]->onGoal({spec.id, *spec.goal_W, spec.pref_speed});
  }
  slot_of_robot_.assign(count, -1);
  // Every agent's neighborPolicy(): agentConfigFor gives them all the same.
  frame_policy_ = unseenPolicyFor(scenario_, options_);
  frame_policy_.frame_allowance = framePeriod(scenario_);
  if (scenario_.sensing) {
    estimation::KalmanParams params;
    const double velocity_sigma = scenario_.sensing->velocity_sigma;
    params.accel_noise_density =
        velocity_sigma > 0.0 ? velocity_sigma * velocity_sigma : kDefaultAccelNoiseDensity;
    params.position_sigma = std::max(scenario_.sensing->position_sigma, kMinPositionSigma);
    params.initial_position_sigma = std::max(3.0 * params.position_sigma, 0.01);
    estimates_.assign(count, Estimate{estimation::ConstantVelocityKalmanFilter(params), {}});
    // Each robot's dropouts start as a Poisson process: exponential gaps of mean 1 / rate. No
    // draw at all without dropouts, so such runs stay as they were for every seed.
    if (scenario_.sensing->dropout_rate > 0.0) {
      std::exponential_distribution<double> gap(scenario_.sensing->dropout_rate);
      for (Estimate& estimate : estimates_) estimate.next_dropout = gap(rng_);
    }
  }
  recorder_.observe(world_);
}

WallTime BatchSimulation::agentClock(double mission_time) {
  // 1000 s after the epoch: agents take stamps at or before the epoch as unset.
  return wallTimeAt(1000.0 + mission_time);
}

bool BatchSimulation::finished() const {
  return world_.allArrived() || world_.time() >= scenario_.max_time - 1e-9;
}

const agent::AgentCore* BatchSimulation::agent(int robot_index) const {
  const auto& slot = agents_.at(robot_index);
  return slot ? &*slot : nullptr;
}

bool BatchSimulation::inDropout(int index, double capture_time) {
  const config::SensingSpec& sensing = *scenario_.sensing;
  Estimate& estimate = estimates_[index];
  if (sensing.dropout_rate > 0.0) {
    // Dropouts that start while one is under way extend it.
    std::exponential_distribution<double> gap(sensing.dropout_rate);
    while (estimate.next_dropout <= capture_time + 1e-9) {
      estimate.dropout_until =
          std::max(estimate.dropout_until, estimate.next_dropout + sensing.dropout_duration);
      ++dropouts_started_;
      estimate.next_dropout += gap(rng_);
    }
  }
  if (capture_time < estimate.dropout_until - 1e-9) return true;
  return std::ranges::any_of(options_.scripted_dropouts, [&](const ScriptedDropout& dropout) {
    return dropout.robot_index == index && capture_time >= dropout.start - 1e-9 &&
           capture_time < dropout.end - 1e-9;
  });
}

std::optional<double> BatchSimulation::sense() {
  const double now = world_.time();
  if (!scenario_.sensing) return now;  // exact, every step
  const config::SensingSpec& sensing = *scenario_.sensing;
  if (now >= next_capture_time_ - 1e-9) {
    std::normal_distribution<double> noise(0.0, sensing.position_sigma);
    for (std::size_t i = 0; i < estimates_.size(); ++i) {
      if (inDropout(static_cast<int>(i), now)) continue;
      const auto& pose = world_.robots()[i].pose;
      Eigen::Vector2d measured(pose.x, pose.y);
      if (sensing.position_sigma > 0.0) measured += Eigen::Vector2d(noise(rng_), noise(rng_));
      estimates_[i].pending.push_back({now, measured, pose.theta});
    }
    captures_pending_.push_back(now);
    next_capture_time_ += 1.0 / sensing.rate_hz;
  }
  for (Estimate& estimate : estimates_) {
    std::size_t delivered = 0;
    while (delivered < estimate.pending.size() &&
           estimate.pending[delivered].capture_time + sensing.latency <= now + 1e-9) {
      const Measurement& measurement = estimate.pending[delivered];
      estimate.filter.update(measurement.p_W, agentClock(measurement.capture_time));
      estimate.last_capture = measurement.capture_time;
      estimate.heading = measurement.heading;
      ++delivered;
    }
    estimate.pending.erase(estimate.pending.begin(),
                           estimate.pending.begin() + static_cast<std::ptrdiff_t>(delivered));
  }
  // Of the frames delivered in this step only the newest is published: the agents act once a step.
  std::optional<double> frame;
  std::size_t delivered = 0;
  while (delivered < captures_pending_.size() &&
         captures_pending_[delivered] + sensing.latency <= now + 1e-9) {
    frame = captures_pending_[delivered++];
  }
  captures_pending_.erase(captures_pending_.begin(),
                          captures_pending_.begin() + static_cast<std::ptrdiff_t>(delivered));
  return frame;
}

void BatchSimulation::publish(double capture_time) {
  const auto& robots = world_.robots();
  frame_.clear();
  frame_predicted_.clear();
  frame_robot_.clear();
  reach_centres_.clear();
  reach_sigmas_.clear();
  max_reach_sigma_ = 0.0;
  frame_time_ = agentClock(capture_time);
  for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
    slot_of_robot_[i] = -1;
    const world::RobotTruth& robot = robots[i];
    agent::ObservedState state;
    state.robot_id = robot.spec.id;
    state.capture_time = frame_time_;
    state.radius = robot.spec.radius;
    state.cooperative = hasAgent(robot.spec);
    if (!scenario_.sensing) {
      state.p_W = {robot.pose.x, robot.pose.y};
      state.heading = robot.pose.theta;
      state.v_W = robot.v_W;
    } else {
      const Estimate& estimate = estimates_[i];
      if (!estimate.filter.initialized()) continue;  // unknown to everyone, itself included
      // Measured in this frame: its estimate now; otherwise its estimate at its last
      // measurement, published as not seen since (what the localization does).
      state.p_W = estimate.filter.position();
      state.v_W = estimate.filter.velocity();
      state.covariance = estimate.filter.covariance();
      state.heading = estimate.heading;
      state.last_seen_time = agentClock(estimate.last_capture);
      if (estimate.last_capture < capture_time - 1e-9) {
        state.status = agent::TrackStatus::kPredicted;
      }
    }
    slot_of_robot_[i] = static_cast<int>(frame_.size());
    frame_.push_back(state);
    frame_robot_.push_back(i);
    // As every agent of this frame sees it, and where its disc reaches.
    frame_predicted_.push_back(agent::predictNeighbor(state, frame_time_, frame_policy_));
    const DiscState& reach = frame_predicted_.back().neighbor.disc;
    reach_centres_.push_back(reach.p_W);
    reach_sigmas_.push_back(reach.position_sigma);
    max_reach_sigma_ = std::max(max_reach_sigma_, reach.position_sigma);
  }
  index_.build(reach_centres_);
}

void BatchSimulation::preselect(int slot, std::vector<agent::PredictedNeighbor>& out) {
  out.clear();
  const config::RobotSpec& spec = world_.robots()[frame_robot_[slot]].spec;
  const int wanted = std::max(spec.max_neighbors, 0);
  if (wanted == 0) return;
  // The agent ranks neighbours by gap = |reach centre - own centre| - reach sigma and keeps the
  // `wanted` smallest within neighbor_dist. A robot the index leaves out is at least as far as
  // the farthest it returned, so its gap is at least that minus the largest sigma; when that
  // exceeds the wanted-th gap found, nothing left out can rank, otherwise ask for more.
  const Vector2& centre = frame_[slot].p_W;
  const double range = spec.neighbor_dist + max_reach_sigma_;
  for (int asked = wanted + 2;; asked *= 2) {
    index_.queryAround(centre, slot, range, asked, found_);
    if (static_cast<int>(found_.size()) < asked) break;  // all within range
    gaps_.clear();
    for (const Neighbor& neighbor : found_) {
      const double gap = std::sqrt(neighbor.squared_distance) - reach_sigmas_[neighbor.index];
      if (gap <= spec.neighbor_dist) gaps_.push_back(gap);
    }
    double ranked_gap = spec.neighbor_dist;
    if (static_cast<int>(gaps_.size()) >= wanted) {
      std::nth_element(gaps_.begin(), gaps_.begin() + (wanted - 1), gaps_.end());
      ranked_gap = gaps_[wanted - 1];
    }
    if (std::sqrt(found_.back().squared_distance) - max_reach_sigma_ > ranked_gap) break;
  }
  for (const Neighbor& neighbor : found_) out.push_back(frame_predicted_[neighbor.index]);
}

std::vector<agent::PredictedNeighbor> BatchSimulation::preselected(int robot_index) {
  std::vector<agent::PredictedNeighbor> out;
  const int slot = slot_of_robot_.at(robot_index);
  if (slot >= 0) preselect(slot, out);
  return out;
}

bool BatchSimulation::step() {
  if (finished()) return false;
  const auto& robots = world_.robots();
  const int count = static_cast<int>(robots.size());
  const double dt = scenario_.time_step;
  const WallTime now = agentClock(world_.time());

  const std::optional<double> frame = sense();
  const auto start = std::chrono::steady_clock::now();
  if (frame) publish(*frame);
  for (int i = 0; i < count; ++i) {
    if (!agents_[i]) continue;
    agent::AgentCore& core = *agents_[i];
    const int slot = frame ? slot_of_robot_[i] : -1;
    const std::uint64_t unseen_before = core.counters().unseen_neighbor_plans;
    std::optional<agent::WheelOutput> planned;
    if (slot >= 0) {
      preselect(slot, candidates_);
      planned = core.onOwnState(frame_[slot], now, candidates_);
    }
    commands_[i] = planned ? *planned : core.hold(now);
    if (planned && planned->stop == agent::StopReason::kNone) {
      ++agent_steps_;
      if (!planned->feasible) ++infeasible_;
    }
    if (commands_[i].stop == agent::StopReason::kStaleState) ++stale_stop_steps_;
    if (core.counters().unseen_neighbor_plans != unseen_before) ++unseen_neighbor_steps_;
  }
  decision_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double tau = options_.tau_steps * framePeriod(scenario_);
  for (int i = 0; i < count; ++i) {
    if (!agents_[i]) continue;
    const agent::WheelOutput& command = commands_[i];
    if (world_.kinematics() == config::Kinematics::kHolonomic) {
      world_.setVelocity(i, kinematics::holonomicVelocityFor(robots[i].v_W, command.velocity, dt,
                                                             tau));
    } else {
      world_.setWheelSpeeds(i, {command.left, command.right});
    }
  }
  world_.step(dt);
  recorder_.observe(world_);
  return true;
}

world::Metrics BatchSimulation::metrics() const {
  world::Metrics metrics = recorder_.finish(world_);
  metrics.scenario = scenario_.name;
  metrics.mode = avoidanceModeName(options_.mode);
  metrics.agent_steps = agent_steps_;
  metrics.infeasible_agent_steps = static_cast<int>(infeasible_);
  metrics.unseen_neighbor_agent_steps = unseen_neighbor_steps_;
  metrics.stale_stop_agent_steps = stale_stop_steps_;
  metrics.dropouts = dropouts_started_;
  if (scenario_.sensing) {
    metrics.dropouts += static_cast<int>(std::ranges::count_if(
        options_.scripted_dropouts,
        [&](const ScriptedDropout& dropout) { return dropout.start <= world_.time(); }));
  }
  metrics.solver_ns_per_agent_step =
      agent_steps_ > 0 ? decision_seconds_ * 1e9 / static_cast<double>(agent_steps_) : 0.0;
  return metrics;
}

}  // namespace hrvo::batch_sim
