#include "batch_sim_core.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hrvo/kinematics/differential_drive.h"

namespace hrvo::batch_sim {
namespace {

// [m^2/s^3] Filter process noise when the scenario's sensing gives no velocity_sigma.
constexpr double kDefaultAccelNoiseDensity = 2e-3;
// [m] Smallest measurement sigma the filter assumes (a perfect sensor would make it singular).
constexpr double kMinPositionSigma = 1e-4;

}  // namespace

std::optional<AvoidanceMode> parseMode(const std::string& text) {
  if (text == "hrvo") return AvoidanceMode::kHrvo;
  if (text == "rvo") return AvoidanceMode::kRvo;
  if (text == "vo") return AvoidanceMode::kVo;
  return std::nullopt;
}

std::string modeName(AvoidanceMode mode) {
  switch (mode) {
    case AvoidanceMode::kHrvo:
      return "hrvo";
    case AvoidanceMode::kRvo:
      return "rvo";
    case AvoidanceMode::kVo:
      return "vo";
  }
  return "hrvo";
}

namespace {

config::Scenario withKinematics(config::Scenario scenario,
                                const std::optional<config::Kinematics>& kinematics) {
  if (kinematics) scenario.kinematics = *kinematics;
  return scenario;
}

}  // namespace

BatchSimulation::BatchSimulation(const config::Scenario& scenario, const BatchOptions& options)
    : scenario_(withKinematics(scenario, options.kinematics)),
      options_(options),
      world_(scenario_),
      rng_(options.seed) {
  const std::size_t count = scenario_.robots.size();
  PlannerOptions planner_options;
  planner_options.mode = options_.mode;
  planner_options.obstacle = options_.obstacle;
  planner_options.solver.time_step = scenario_.time_step;
  planner_options.solver.fallback_time_horizon = options_.fallback_time_horizon;
  planner_options.response_time = options_.tau_steps * scenario_.time_step;
  planners_.assign(count, HrvoPlanner(planner_options));
  views_.resize(count);
  new_velocities_.assign(count, Vector2::Zero());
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

bool BatchSimulation::finished() const {
  return world_.allArrived() || world_.time() >= scenario_.max_time - 1e-9;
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

void BatchSimulation::sense() {
  if (!scenario_.sensing) return;
  const config::SensingSpec& sensing = *scenario_.sensing;
  const double now = world_.time();
  if (now >= next_capture_time_ - 1e-9) {
    std::normal_distribution<double> noise(0.0, sensing.position_sigma);
    for (std::size_t i = 0; i < estimates_.size(); ++i) {
      if (inDropout(static_cast<int>(i), now)) continue;
      const auto& pose = world_.robots()[i].pose;
      Eigen::Vector2d measured(pose.x, pose.y);
      if (sensing.position_sigma > 0.0) measured += Eigen::Vector2d(noise(rng_), noise(rng_));
      estimates_[i].pending.emplace_back(now, measured);
    }
    next_capture_time_ += 1.0 / sensing.rate_hz;
  }
  for (Estimate& estimate : estimates_) {
    std::size_t delivered = 0;
    while (delivered < estimate.pending.size() &&
           estimate.pending[delivered].first + sensing.latency <= now + 1e-9) {
      estimate.filter.update(estimate.pending[delivered].second, estimate.pending[delivered].first);
      estimate.last_capture = estimate.pending[delivered].first;
      ++delivered;
    }
    estimate.pending.erase(estimate.pending.begin(), estimate.pending.begin() + delivered);
  }
}

DiscState BatchSimulation::perceived(int index) const {
  const world::RobotTruth& robot = world_.robots()[index];
  DiscState view;
  view.radius = robot.spec.radius;
  if (!scenario_.sensing) {
    view.p_W = {robot.pose.x, robot.pose.y};
    view.v_W = robot.v_W;
    return view;
  }
  // What the localization would publish, predicted to now.
  estimation::ConstantVelocityKalmanFilter::State x;
  estimation::ConstantVelocityKalmanFilter::Covariance P;
  estimates_[index].filter.extrapolate(world_.time(), x, P);
  view.p_W = x.head<2>();
  view.v_W = x.tail<2>();
  view.position_sigma = estimation::ConstantVelocityKalmanFilter::positionSigmaOf(P);
  view.velocity_sigma = estimation::ConstantVelocityKalmanFilter::velocitySigmaOf(P);
  return view;
}

double BatchSimulation::unseenFor(int self, int other) const {
  if (!scenario_.sensing) return 0.0;
  // Counted against the agent's own newest measurement, as the robot agent counts it.
  return estimates_[self].last_capture - estimates_[other].last_capture;
}

UnseenNeighbor BatchSimulation::unseenView(int self, int other) const {
  const double unseen = unseenFor(self, other);
  const world::RobotTruth& robot = world_.robots()[other];
  if (!options_.widen_unseen || !(unseen > 0.0)) {
    return {views_[other], robot.spec.cooperative && !robot.arrived};
  }
  // views_ is the Kalman prediction to now; predictUnseen predicts from the estimate `unseen`
  // earlier, when the agent itself was last measured, as the robot agent does.
  DiscState measured = views_[other];
  measured.p_W -= unseen * measured.v_W;
  UnseenPolicy policy = options_.unseen;
  policy.neighbor_max_speed = robot.spec.max_speed;
  UnseenNeighbor neighbor = predictUnseen(measured, robot.spec.cooperative && !robot.arrived,
                                          UnseenTime{unseen, 0.0}, policy);
  return neighbor;
}

bool BatchSimulation::gatherNeighbors(int slot, const std::vector<int>& seen) {
  const auto& robots = world_.robots();
  const int i = seen[slot];
  const config::RobotSpec& spec = robots[i].spec;
  index_.query(slot, spec.neighbor_dist,
               spec.max_neighbors + static_cast<int>(behind_slots_.size()), neighbors_);
  candidates_.clear();
  // Robots measured as recently as the newest ones keep their discs: the index finds them by
  // centre distance. The others (few: those in a dropout or just out of one) may have grown
  // discs, which can reach within neighbor_dist from a centre beyond it and be nearer than the
  // max_neighbors nearest centres, so they are checked one by one, ranked by how near their
  // grown disc reaches (centre distance minus growth). Asking the index for max_neighbors plus
  // their number keeps every robot of the first kind that can rank among the max_neighbors.
  for (const Neighbor& neighbor : neighbors_) {
    if (is_behind_[neighbor.index]) continue;
    const int j = seen[neighbor.index];
    candidates_.push_back({std::sqrt(neighbor.squared_distance), j, 0.0, unseenView(i, j)});
  }
  for (const int behind : behind_slots_) {
    if (behind == slot) continue;
    const int j = seen[behind];
    const UnseenNeighbor unseen = unseenView(i, j);
    const double growth = unseen.disc.position_sigma - views_[j].position_sigma;
    const double reach = (unseen.disc.p_W - views_[i].p_W).norm() - growth;
    if (reach <= spec.neighbor_dist) candidates_.push_back({reach, j, growth, unseen});
  }
  if (!behind_slots_.empty()) {
    std::ranges::sort(candidates_, [](const Candidate& a, const Candidate& b) {
      return a.key != b.key ? a.key < b.key : a.index < b.index;
    });
    if (static_cast<int>(candidates_.size()) > spec.max_neighbors) {
      candidates_.resize(spec.max_neighbors);
    }
  }

  neighbor_discs_.clear();
  bool widened = false;
  for (const Candidate& candidate : candidates_) {
    // An arrived robot no longer reacts, so it is avoided with full responsibility; so is one
    // unseen so long that its own agent has stopped it (unseenView).
    widened = widened || candidate.growth > 0.0;
    neighbor_discs_.push_back({candidate.neighbor.disc, candidate.neighbor.reciprocates});
  }
  return widened;
}

bool BatchSimulation::step() {
  if (finished()) return false;
  sense();
  const auto& robots = world_.robots();
  const int count = static_cast<int>(robots.size());
  const double dt = scenario_.time_step;
  const double now = world_.time();

  // Robots not yet seen by the sensing model are unknown to everyone, themselves included.
  positions_.clear();
  std::vector<int> seen;
  seen.reserve(count);
  double newest_capture = -1e300;
  for (int i = 0; i < count; ++i) {
    if (scenario_.sensing && !estimates_[i].filter.initialized()) continue;
    views_[i] = perceived(i);
    positions_.push_back(views_[i].p_W);
    seen.push_back(i);
    if (scenario_.sensing) newest_capture = std::max(newest_capture, estimates_[i].last_capture);
  }
  behind_slots_.clear();
  is_behind_.assign(seen.size(), 0);
  if (scenario_.sensing) {
    for (int slot = 0; slot < static_cast<int>(seen.size()); ++slot) {
      if (estimates_[seen[slot]].last_capture < newest_capture - 1e-9) {
        behind_slots_.push_back(slot);
        is_behind_[slot] = 1;
      }
    }
  }

  const auto start = std::chrono::steady_clock::now();
  index_.build(positions_);
  int planned = 0;
  for (int slot = 0; slot < static_cast<int>(seen.size()); ++slot) {
    const int i = seen[slot];
    const world::RobotTruth& robot = robots[i];
    new_velocities_[i].setZero();
    if (!robot.spec.goal_W || robot.arrived || !robot.spec.cooperative) continue;
    if (scenario_.sensing && now - estimates_[i].last_capture > options_.stale_after + 1e-9) {
      // Its own state is stale: the agent would stop the wheels until it is measured again.
      ++stale_stop_steps_;
      continue;
    }
    if (gatherNeighbors(slot, seen)) ++unseen_neighbor_steps_;
    const Vector2 v_pref =
        preferredVelocity(views_[i].p_W, *robot.spec.goal_W, robot.spec.pref_speed, dt);
    const VelocityChoice choice =
        planners_[i].plan(views_[i], v_pref, robot.spec.max_speed, neighbor_discs_);
    new_velocities_[i] = choice.velocity;
    if (!choice.feasible) ++infeasible_;
    ++planned;
  }
  solver_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  agent_steps_ += planned;

  for (int i = 0; i < count; ++i) {
    const world::RobotTruth& robot = robots[i];
    if (!robot.spec.goal_W || robot.arrived || !robot.spec.cooperative) continue;
    if (world_.kinematics() == config::Kinematics::kHolonomic) {
      world_.setVelocity(i, kinematics::holonomicVelocityFor(robot.v_W, new_velocities_[i], dt,
                                                             options_.tau_steps * dt));
    } else {
      const kinematics::DifferentialDriveParams params{robot.spec.wheel_base,
                                                       robot.spec.max_speed};
      const auto command = kinematics::wheelSpeedsFor(new_velocities_[i], robot.pose.theta,
                                                      options_.tau_steps * dt, params);
      world_.setWheelSpeeds(i, command.wheels);
    }
  }
  world_.step(dt);
  recorder_.observe(world_);
  return true;
}

world::Metrics BatchSimulation::metrics() const {
  world::Metrics metrics = recorder_.finish(world_);
  metrics.scenario = scenario_.name;
  metrics.mode = modeName(options_.mode);
  metrics.agent_steps = agent_steps_;
  metrics.infeasible_agent_steps = infeasible_;
  metrics.unseen_neighbor_agent_steps = unseen_neighbor_steps_;
  metrics.stale_stop_agent_steps = stale_stop_steps_;
  metrics.dropouts = dropouts_started_;
  if (scenario_.sensing) {
    metrics.dropouts += static_cast<int>(std::ranges::count_if(
        options_.scripted_dropouts,
        [&](const ScriptedDropout& dropout) { return dropout.start <= world_.time(); }));
  }
  metrics.solver_ns_per_agent_step = agent_steps_ > 0 ? solver_seconds_ * 1e9 / agent_steps_ : 0.0;
  return metrics;
}

}  // namespace hrvo::batch_sim
