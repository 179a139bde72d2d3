// SPDX-License-Identifier: Apache-2.0
#include "hrvo/agent/agent_core.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hrvo/base/check.h"
#include "hrvo/kinematics/differential_drive.h"

namespace hrvo::agent {
namespace {

// [s] dt from frame stamps is kept in this range (a lost frame doubles it; a burst must not make
// tau vanish).
constexpr double kMinCycle = 0.005;
constexpr double kMaxCycle = 1.0;
// A robot coming to its goal rests once within this fraction of goal_radius, and drives back once
// beyond the second: a robot at rest is then well inside goal_radius, where the world counts it
// as arrived, also with its estimate a few millimetres off.
constexpr double kRestWithin = 0.5;
constexpr double kReturnBeyond = 0.8;
// (sqrt(5) - 1) / 2: multiples of it modulo 1 are evenly spread for any run of ids.
constexpr double kGoldenFraction = 0.6180339887498949;

// Square root of the larger eigenvalue of the 2x2 covariance block S, symmetrized ([[a, b], [b, c]]
// with b the mean of its off-diagonal entries).
double largestSigma(const Eigen::Matrix2d& S) {
  const double a = S(0, 0);
  const double b = 0.5 * (S(0, 1) + S(1, 0));
  const double c = S(1, 1);
  const double mean = 0.5 * (a + c);
  const double half_gap = 0.5 * (a - c);
  return std::sqrt(std::max(0.0, mean + std::sqrt(half_gap * half_gap + b * b)));
}

DiscState discOf(const ObservedState& state, const Eigen::Vector2d& p_W) {
  DiscState disc;
  disc.p_W = p_W;
  disc.v_W = state.v_W;
  disc.radius = state.radius;
  const Eigen::Matrix4d& P = state.covariance;
  disc.position_sigma = largestSigma(P.block<2, 2>(0, 0));
  disc.velocity_sigma = largestSigma(P.block<2, 2>(2, 2));
  return disc;
}

// [s] Time until discs at relative position p_AB, closing at relative velocity v_AB (A's minus
// B's), first touch with combined radius r: 0 when they overlap, infinite when they never do.
double timeToContact(const Vector2& p_AB, const Vector2& v_AB, double r) {
  const double c = p_AB.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  const double a = v_AB.squaredNorm();
  const double b = v_AB.dot(p_AB);  // closing when positive
  const double discriminant = b * b - a * c;
  if (b <= 0.0 || discriminant < 0.0) return INFINITY;
  return (b - std::sqrt(discriminant)) / a;
}

bool finite(const ObservedState& state) {
  return state.p_W.allFinite() && state.v_W.allFinite() && std::isfinite(state.heading) &&
         state.covariance.allFinite() && std::isfinite(state.radius);
}

WallTime lastSeen(const ObservedState& state) {
  return state.last_seen_time.value_or(state.capture_time);
}

UnseenNeighbor neighborAt(const ObservedState& other, WallTime t, const UnseenPolicy& policy) {
  const double ahead = seconds(t - other.capture_time);  // [s] from its state to t
  const UnseenTime unseen{seconds(other.capture_time - lastSeen(other)), ahead};
  UnseenNeighbor neighbor =
      predictUnseen(discOf(other, other.p_W), other.cooperative, unseen, policy);
  if (t < other.capture_time) {
    // A neighbour's state newer than the own one (frames arrive in any order): back to t.
    neighbor.disc.p_W += ahead * other.v_W;
  }
  return neighbor;
}

}  // namespace

PredictedNeighbor predictNeighbor(const ObservedState& other, WallTime t,
                                  const UnseenPolicy& policy) {
  PredictedNeighbor predicted;
  predicted.robot_id = other.robot_id;
  predicted.at = t;
  predicted.neighbor = neighborAt(other, t, policy);
  predicted.unseen = seconds(t - lastSeen(other));
  predicted.late = other.status != TrackStatus::kMeasured ||
                   seconds(t - other.capture_time) > policy.frame_allowance;
  return predicted;
}

const char* toString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "driving";
    case StopReason::kNoOwnState:
      return "no state of this robot";
    case StopReason::kStaleState:
      return "state of this robot is stale";
    case StopReason::kNoGoal:
      return "no goal";
    case StopReason::kEmergencyStop:
      return "emergency stop";
  }
  return "unknown";
}

AgentCore::AgentCore(const AgentConfig& config)
    : config_(config), neighbor_policy_(config.unseen), planner_(config.planner) {
  neighbor_policy_.frame_allowance = config_.default_cycle;
  std::sort(config_.lab_ids.begin(), config_.lab_ids.end());
  config_.lab_ids.erase(std::unique(config_.lab_ids.begin(), config_.lab_ids.end()),
                        config_.lab_ids.end());
  std::erase(config_.lab_ids, config_.robot_id);  // its own state is not among the others
  HRVO_CHECK(config_.lab_ids.size() <= kMaxTrackedRobots / 2, "more lab_ids than the core keeps");
  if (config_.map) walls_ = arena::wallSegments(*config_.map);
}

bool AgentCore::accept(const ObservedState& state, WallTime now) {
  if (!finite(state)) {
    ++counters_.dropped_not_finite;
    return false;
  }
  const Eigen::Vector4d variances = state.covariance.diagonal();
  if (state.robot_id < 0 || !(state.radius > 0.0) || (variances.array() < 0.0).any() ||
      state.capture_time <= WallTime() || lastSeen(state) <= WallTime() ||
      lastSeen(state) > state.capture_time) {
    ++counters_.dropped_out_of_range;
    return false;
  }
  if (!config_.accepted_stamps.contains(state.capture_time, now)) {
    ++counters_.dropped_untimely;
    last_untimely_offset_ = seconds(state.capture_time - now);
    return false;
  }
  return true;
}

std::optional<WheelOutput> AgentCore::planOwn(const ObservedState& state, WallTime now,
                                              std::span<const PredictedNeighbor> others) {
  if (own_ && state.capture_time <= own_->capture_time) {
    ++counters_.dropped_stale;
    return std::nullopt;
  }
  previous_own_capture_ = own_ ? std::optional<WallTime>(own_->capture_time) : std::nullopt;
  own_ = state;
  last_ = plan(now, others);
  ++counters_.commands;
  return last_;
}

std::optional<WheelOutput> AgentCore::onOwnState(const ObservedState& state, WallTime now,
                                                 std::span<const PredictedNeighbor> others) {
  ++counters_.states_received;
  if (state.robot_id != config_.robot_id || !accept(state, now)) return std::nullopt;
  HRVO_CHECK(std::ranges::all_of(others,
                                 [&](const PredictedNeighbor& other) {
                                   return other.at == state.capture_time;
                                 }),
             "neighbours predicted to another time than the own state's");
  return planOwn(state, now, others);
}

std::optional<WheelOutput> AgentCore::onState(const ObservedState& state, WallTime now) {
  ++counters_.states_received;
  if (!accept(state, now)) return std::nullopt;
  if (state.robot_id == config_.robot_id) {
    // Each other robot's latest state, which is its estimate at its last measurement when the
    // camera has not seen it since, predicted to this frame's capture time and grown by how far
    // it could have gone meanwhile (none are dropped for their age).
    predicted_.clear();
    for (const ObservedState& other : others_) {
      predicted_.push_back(predictNeighbor(other, state.capture_time, neighbor_policy_));
    }
    return planOwn(state, now, predicted_);
  }

  const auto known = std::find_if(others_.begin(), others_.end(), [&](const ObservedState& other) {
    return other.robot_id == state.robot_id;
  });
  if (known != others_.end()) {
    if (state.capture_time <= known->capture_time) {
      ++counters_.dropped_stale;
      return std::nullopt;
    }
    if (state.status == TrackStatus::kLeftView) {
      ++counters_.neighbors_left_view;
      if (std::binary_search(config_.lab_ids.begin(), config_.lab_ids.end(), known->robot_id)) {
        --listed_tracked_;
      }
      others_.erase(known);
      return std::nullopt;
    }
    *known = state;
    return std::nullopt;
  }
  if (state.status == TrackStatus::kLeftView) return std::nullopt;  // nothing to forget
  const bool listed =
      std::binary_search(config_.lab_ids.begin(), config_.lab_ids.end(), state.robot_id);
  // The listed robots always have room: the others fill at most what the listed leave.
  const std::size_t unlisted = others_.size() - listed_tracked_;
  if (!listed && unlisted >= kMaxTrackedRobots - config_.lab_ids.size()) {
    ++counters_.dropped_out_of_range;
    return std::nullopt;
  }
  others_.push_back(state);
  if (listed) ++listed_tracked_;
  return std::nullopt;
}

void AgentCore::onGoal(const GoalInput& goal) {
  if (goal.robot_id != config_.robot_id) return;
  ++counters_.goals_received;
  if (!goal.goal_W.allFinite() || !std::isfinite(goal.preferred_speed) ||
      !(goal.preferred_speed > 0.0)) {
    ++counters_.goals_dropped;
    return;
  }
  if (goal_ && goal_->goal_W != goal.goal_W) at_goal_ = false;
  if (!goal_ || goal_->goal_W != goal.goal_W) route_stale_ = true;
  goal_ = goal;
}

void AgentCore::onEmergencyStop(bool engaged) { emergency_stop_ = engaged; }

double AgentCore::ownAge(WallTime now) const {
  if (!own_ || own_->status == TrackStatus::kLeftView) return INFINITY;
  return std::max(0.0, seconds(now - lastSeen(*own_)));  // a stamp a little ahead: fresh
}

double AgentCore::speedScale(double age) const {
  const double slow_from = config_.default_cycle + config_.slow_after;
  if (!(age > slow_from)) return 1.0;
  if (!(age < config_.stale_after) || !(config_.stale_after > slow_from)) return 0.0;
  return (config_.stale_after - age) / (config_.stale_after - slow_from);
}

DataAge AgentCore::dataAge(WallTime now) const {
  DataAge age;
  age.own = ownAge(now);
  age.speed_scale = speedScale(age.own);
  age.oldest_neighbor = last_oldest_neighbor_;
  return age;
}

StopReason AgentCore::stopReason(WallTime now) const {
  if (emergency_stop_) return StopReason::kEmergencyStop;
  if (!own_) return StopReason::kNoOwnState;
  if (!(ownAge(now) <= config_.stale_after)) return StopReason::kStaleState;
  if (!goal_) return StopReason::kNoGoal;
  return StopReason::kNone;
}

WheelOutput AgentCore::hold(WallTime now) const {
  const StopReason reason = stopReason(now);
  if (reason == StopReason::kNone) {
    // The same arc, slower, as the last plan's data ages: both wheels scaled alike.
    WheelOutput held = last_;
    const double scale = speedScale(ownAge(now));
    if (scale < last_speed_scale_ && last_speed_scale_ > 0.0) {
      held.left *= scale / last_speed_scale_;
      held.right *= scale / last_speed_scale_;
      held.velocity *= scale / last_speed_scale_;
    }
    return held;
  }
  WheelOutput stop;
  stop.stop = reason;
  if (own_) stop.state_capture_time = own_->capture_time;
  return stop;
}

double AgentCore::cycleTime() const {
  if (!previous_own_capture_) return config_.default_cycle;
  return std::clamp(seconds(own_->capture_time - *previous_own_capture_), kMinCycle, kMaxCycle);
}

void AgentCore::selectNeighbors(const ObservedState& own,
                                std::span<const PredictedNeighbor> others) {
  candidates_.clear();
  for (const PredictedNeighbor& other : others) {
    if (other.robot_id == config_.robot_id) continue;
    // Surface distance: a grown disc counts from its edge.
    const DiscState& disc = other.neighbor.disc;
    const double gap = (disc.p_W - own.p_W).norm() - disc.position_sigma;
    if (gap > config_.neighbor_dist) continue;
    candidates_.push_back({gap, other.robot_id, &other});
  }
  // Nearest first, ties by id: the same choice whatever order the states came in.
  const std::size_t keep =
      std::min<std::size_t>(candidates_.size(), std::max(config_.max_neighbors, 0));
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.gap != b.gap ? a.gap < b.gap : a.robot_id < b.robot_id;
  };
  const auto kept_end = candidates_.begin() + static_cast<std::ptrdiff_t>(keep);
  // The kept ones first (linear), then only they are sorted: a few more than kept, as the batch
  // run hands in, cost little more than the kept alone.
  if (kept_end != candidates_.end()) {
    std::nth_element(candidates_.begin(), kept_end, candidates_.end(), nearer);
  }
  std::sort(candidates_.begin(), kept_end, nearer);
  candidates_.resize(keep);
  neighbors_.clear();
  for (const Candidate& candidate : candidates_) {
    const UnseenNeighbor& neighbor = candidate.neighbor->neighbor;
    neighbors_.push_back({neighbor.disc, neighbor.reciprocates});
  }
}

Vector2 AgentCore::preferredVelocityFor(const ObservedState& own, double speed,
                                        double approach_time) {
  last_waypoint_ = goal_->goal_W;
  if (walls_.empty()) return preferredVelocity(own.p_W, goal_->goal_W, speed, approach_time);
  const double clearance = own.radius + std::max(config_.planner.obstacle.safety_margin, 0.0);
  if (!roadmap_ || roadmap_->clearance() != clearance) {
    roadmap_.emplace(*config_.map, clearance);
    route_stale_ = true;
  }
  if (route_stale_) {
    roadmap_->setGoal(goal_->goal_W);
    route_stale_ = false;
  }
  std::optional<Vector2> waypoint = detour_ ? detour_->waypoint(own.p_W) : std::nullopt;
  if (!waypoint) waypoint = roadmap_->waypoint(own.p_W);
  if (!waypoint) ++counters_.unrouted_plans;
  if (!waypoint || *waypoint == goal_->goal_W) {
    return preferredVelocity(own.p_W, goal_->goal_W, speed, approach_time);
  }
  last_waypoint_ = *waypoint;
  // Round a corner at full speed: only the goal itself is slowed for.
  const Vector2 to_corner = *waypoint - own.p_W;
  const double distance = to_corner.norm();
  return distance > 0.0 ? Vector2(to_corner * (speed / distance)) : Vector2::Zero();
}

bool AgentCore::closeAhead(const ObservedState& own, const NeighborDisc& neighbor,
                           const Vector2& v_pref) const {
  const Vector2 to_other = neighbor.state.p_W - own.p_W;
  const double gap = to_other.norm() - neighbor.state.radius - own.radius;
  return gap < config_.yield.gap && to_other.dot(v_pref) > 0.0;
}

bool AgentCore::updateYield(const ObservedState& own, const Vector2& v_pref) {
  const AgentConfig::Yield& rule = config_.yield;
  const WallTime t = own.capture_time;
  if (!(rule.duration > 0.0)) return false;
  // Stuck: it has not got further from where it stood than stall_speed would have taken it in
  // stalled_after (its net displacement, which the noise of the estimates cannot fake).
  const double reach = rule.stall_speed * goal_->preferred_speed * rule.stalled_after;
  if (!stalled_since_ || (own.p_W - stalled_at_).norm() > reach) {
    stalled_since_ = t;
    stalled_at_ = own.p_W;
  }
  const double stalled_for = seconds(t - *stalled_since_);
  // Staggered by id (the fractional parts of id times the golden ratio spread evenly): of robots
  // stuck against each other one gives way first, and the others then get going.
  const double stagger = std::fmod(kGoldenFraction * config_.robot_id, 1.0);
  stuck_ = stalled_for >= rule.stalled_after * (1.0 + stagger);
  if (stuck_ && v_pref.squaredNorm() > 0.0) {
    // Blocked by a robot close ahead: back away from it for a while.
    for (const NeighborDisc& neighbor : neighbors_) {
      if (!neighbor.cooperative || !closeAhead(own, neighbor, v_pref)) continue;
      const Vector2 to_other = neighbor.state.p_W - own.p_W;
      // Pressing towards this robot as it presses towards the other: a deadlock. One at rest
      // (parked on its goal) steps aside by itself once this robot creeps up to it.
      if (neighbor.state.v_W.dot(to_other) < 0.0) {
        if (!yield_until_ || t >= *yield_until_) ++counters_.yields;
        yield_away_ = -to_other.normalized();
        yield_until_ = t + fromSeconds(rule.duration);
        break;
      }
    }
  }
  // Held up by robots at rest for long on a map (parked in a passage the route takes, where
  // there may be no room to pass them): route round them for a while.
  const bool held = stalled_for >= rule.detour_after;
  if (held && config_.map && !detour_ && v_pref.squaredNorm() > 0.0) {
    planDetour(own, v_pref, t);
  }
  if (detour_ && t >= detour_until_) detour_.reset();
  return yield_until_ && t < *yield_until_;
}

void AgentCore::planDetour(const ObservedState& own, const Vector2& v_pref, WallTime t) {
  arena::StaticMap map = *config_.map;
  for (const NeighborDisc& neighbor : neighbors_) {
    const bool at_rest =
        neighbor.state.v_W.norm() < config_.yield.stall_speed * goal_->preferred_speed;
    if (!at_rest || !closeAhead(own, neighbor, v_pref)) continue;
    // An octagon round its disc (the roadmap grows it by this robot's radius and margin).
    const double corner = neighbor.state.radius / std::cos(std::numbers::pi / 8.0);
    arena::Polygon octagon;
    for (int k = 0; k < 8; ++k) {
      const double angle = std::numbers::pi / 8.0 + k * std::numbers::pi / 4.0;
      octagon.emplace_back(neighbor.state.p_W +
                           corner * Vector2(std::cos(angle), std::sin(angle)));
    }
    map.obstacles.push_back(std::move(octagon));
  }
  if (map.obstacles.size() == config_.map->obstacles.size()) return;  // none at rest ahead
  ++counters_.detours;
  detour_.emplace(map, roadmap_->clearance());
  detour_->setGoal(goal_->goal_W);
  detour_until_ = t + fromSeconds(config_.yield.detour_for);
}

bool AgentCore::contactWithin(const DiscState& self, double horizon) const {
  const double margin = config_.planner.obstacle.safety_margin;
  return std::ranges::any_of(neighbors_, [&](const NeighborDisc& neighbor) {
    const DiscState& other = neighbor.state;
    const double reach = self.radius + other.radius + self.position_sigma +
                         other.position_sigma + margin;
    return timeToContact(other.p_W - self.p_W, self.v_W - other.v_W, reach) <= horizon;
  });
}

WheelOutput AgentCore::plan(WallTime now, std::span<const PredictedNeighbor> others) {
  const ObservedState& own = *own_;
  WheelOutput output;
  output.state_capture_time = own.capture_time;
  output.stop = stopReason(now);
  last_speed_scale_ = speedScale(ownAge(now));
  last_oldest_neighbor_ = 0.0;
  if (output.stop != StopReason::kNone) return output;

  selectNeighbors(own, others);
  bool any_unseen = false;
  for (const Candidate& candidate : candidates_) {
    any_unseen = any_unseen || candidate.neighbor->late;
    last_oldest_neighbor_ = std::max(last_oldest_neighbor_, candidate.neighbor->unseen);
  }
  if (any_unseen) ++counters_.unseen_neighbor_plans;

  const double dt = cycleTime();
  const double tau = config_.tau_cycles * dt;
  planner_.setResponseTime(tau);
  // Late own data: a lower speed limit for the plan, never a higher one.
  const double speed_limit = config_.max_wheel_speed * last_speed_scale_;
  if (last_speed_scale_ < 1.0) ++counters_.slowed_commands;
  // At the goal the robot wants to stay (zero), not to creep onto the exact point: turning a
  // differential drive towards an offset of a few millimetres would spin it in place. It comes to
  // rest within half the goal radius and drives back only once beyond most of it, so that the
  // noise of its own estimate does not walk it in and out at an edge.
  const double to_goal = (own.p_W - goal_->goal_W).norm();
  if (to_goal <= kRestWithin * config_.goal_radius) at_goal_ = true;
  if (to_goal > kReturnBeyond * config_.goal_radius) at_goal_ = false;
  output.at_goal = at_goal_;
  const DiscState self = discOf(own, own.p_W);
  if (at_goal_ && !contactWithin(self, config_.rest_horizon)) {
    // At rest with nothing closing in soon: stay. Infinite-horizon cones would otherwise turn the
    // estimates' small velocity noise into a slow creep away from the goal.
    last_choice_ = VelocityChoice{};
    return output;
  }
  // Slowed to reach the goal over tau rather than one cycle: a robot that reaches its new velocity
  // only over tau and still has to turn towards the goal would otherwise circle it (at 5 Hz,
  // 0.4 m/s, with 1 mm of noise in the estimates the four corners' robots orbited their goals for
  // a minute); over tau its turning radius shrinks with its distance to the goal.
  Vector2 v_pref =
      output.at_goal ? Vector2::Zero()
                     : preferredVelocityFor(own, goal_->preferred_speed * last_speed_scale_, tau);
  output.yielding = !output.at_goal && updateYield(own, v_pref);
  // Only a robot that is stuck looks no further than the horizon (ObstacleOptions): moving, it
  // avoids every collision ahead, as in the paper.
  planner_.setTimeHorizon(stuck_ ? config_.planner.obstacle.time_horizon : 0.0);
  if (output.yielding) v_pref = yield_away_ * (goal_->preferred_speed * last_speed_scale_);
  const VelocityChoice choice = planner_.plan(self, v_pref, speed_limit, neighbors_, walls_);
  last_choice_ = choice;
  if (!choice.feasible) ++counters_.infeasible_cycles;
  const kinematics::DifferentialDriveParams params{config_.wheel_base, speed_limit};
  const auto wheels = kinematics::wheelSpeedsFor(choice.velocity, own.heading, tau, params);
  output.left = wheels.wheels.left;
  output.right = wheels.wheels.right;
  output.velocity = choice.velocity;
  output.feasible = choice.feasible;
  return output;
}

}  // namespace hrvo::agent
