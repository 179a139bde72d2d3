// SPDX-License-Identifier: Apache-2.0
#include "hrvo/world/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include "hrvo/arena/roadmap.h"

namespace hrvo::world {
namespace {

// Oscillation count (metrics JSON): a heading change counts when it exceeds this [rad] ...
constexpr double kTurnThreshold = 0.01;
// ... while the robot moves faster than this [m/s].
constexpr double kMovingSpeed = 0.02;
// Clearance grid: a cell key is row * kRowStride + column, columns and rows in [1, kMaxCell + 1]
// (1-based so that the column to the left of the first is still a valid key).
constexpr std::int64_t kRowStride = std::int64_t{1} << 32;
constexpr double kMaxCell = static_cast<double>(std::int64_t{1} << 30);
// [m] Smallest grid cell, for robots of (almost) zero radius.
constexpr double kMinCellSize = 1e-6;

bool countsAsPair(const RobotTruth& a, const RobotTruth& b) {
  return a.spec.cooperative || b.spec.cooperative;
}

// Grid column (or row) of a coordinate `offset` >= 0 [m] from the grid's corner. Clamping far
// coordinates into the last column only puts more pairs in reach, never fewer.
std::int64_t gridIndex(double offset, double inverse_cell_size) {
  return static_cast<std::int64_t>(std::min(offset * inverse_cell_size, kMaxCell)) + 1;
}

// [m] The shortest way from the robot's start to its goal: straight, or round the static map for
// its radius (the straight distance where the map leaves no route).
double shortestRoute(const arena::StaticMap& map, const config::RobotSpec& spec) {
  const double straight = (*spec.goal_W - spec.start_W).norm();
  if (map.empty()) return straight;
  arena::Roadmap roadmap(map, spec.radius);
  roadmap.setGoal(*spec.goal_W);
  return roadmap.routeLength(spec.start_W).value_or(straight);
}

}  // namespace

void MetricsRecorder::observe(const World& world) {
  const auto& robots = world.robots();
  const int count = static_cast<int>(robots.size());
  if (tracks_.empty()) tracks_.resize(count);
  ++steps_;

  // [s] Slack so that samples due at a multiple of the period are not skipped by rounding.
  constexpr double kSampleSlack = 1e-9;
  const bool sample_motion =
      world.time() + kSampleSlack >= last_motion_time_ + motion_sample_period_;
  for (int i = 0; sample_motion && i < count; ++i) {
    const RobotTruth& robot = robots[i];
    Track& track = tracks_[i];
    if (!track.started) {
      track = {0.0, robot.pose.x, robot.pose.y, robot.pose.theta, 0.0, 0, true};
      continue;
    }
    // Up to arrival: the sample that follows an arrival still counts its last stretch.
    const bool travelling = !robot.arrived() || *robot.arrival_time > last_motion_time_;
    if (travelling) {
      track.path_length += std::hypot(robot.pose.x - track.last_x, robot.pose.y - track.last_y);
      const double turn = kinematics::wrapAngle(robot.pose.theta - track.last_theta);
      if (std::abs(turn) > kTurnThreshold && robot.v_W.norm() > kMovingSpeed) {
        const double sign = turn > 0.0 ? 1.0 : -1.0;
        if (track.last_turn_sign != 0.0 && sign != track.last_turn_sign) ++track.oscillations;
        track.last_turn_sign = sign;
      }
    }
    track.last_x = robot.pose.x;
    track.last_y = robot.pose.y;
    track.last_theta = robot.pose.theta;
  }
  if (sample_motion) last_motion_time_ = world.time();

  observeClearance(robots);
  observeWalls(world);
}

void MetricsRecorder::observeWalls(const World& world) {
  const arena::StaticMap& map = world.map();
  if (map.empty()) return;
  const auto check = [&](const RobotTruth& robot, const arena::PolygonRef& polygon) {
    const Vector2 p_W(robot.pose.x, robot.pose.y);
    const double clearance = arena::signedClearance(map, polygon, p_W) - robot.spec.radius;
    if (!min_clearance_ || clearance < *min_clearance_) min_clearance_ = clearance;
    if (clearance < -kCollisionDepth) {
      wall_collided_.insert({robot.spec.id, polygon.is_arena ? -1 : polygon.index});
    }
  };
  for (const RobotTruth& robot : world.robots()) {
    if (!robot.spec.goal_W || !std::isfinite(robot.pose.x) || !std::isfinite(robot.pose.y)) {
      continue;
    }
    if (map.arena) check(robot, {true, 0});
    for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
      check(robot, {false, static_cast<int>(k)});
    }
  }
}

// Every pair of centres within one cell size s lies in the same or in adjacent cells of a uniform
// grid, so checking each robot against its own and the 8 surrounding cells finds it; a pair that is
// not checked has clearance > s - 2 r_max. s = 2 r_max + max(running min clearance, 0) is therefore
// exact for collisions (contact needs distance < 2 r_max) and for the minimum: a pair left out
// cannot lower it. Before any pair has come that close (the first snapshot, or a sparse scene) the
// minimum found may exceed s - 2 r_max; then s doubles until it does, or until one cell spans all.
void MetricsRecorder::observeClearance(const std::vector<RobotTruth>& robots) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double min_x = kInf, min_y = kInf, max_x = -kInf, max_y = -kInf, max_radius = 0.0;
  bool any_cooperative = false;
  grid_.clear();
  for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
    const RobotTruth& robot = robots[i];
    // A non-finite pose has no clearance to measure; it is left out rather than put in a cell.
    if (!std::isfinite(robot.pose.x) || !std::isfinite(robot.pose.y)) continue;
    min_x = std::min(min_x, robot.pose.x);
    max_x = std::max(max_x, robot.pose.x);
    min_y = std::min(min_y, robot.pose.y);
    max_y = std::max(max_y, robot.pose.y);
    max_radius = std::max(max_radius, robot.spec.radius);
    any_cooperative = any_cooperative || robot.spec.cooperative;
    grid_.push_back({0, i});
  }
  if (grid_.size() < 2 || !any_cooperative) return;

  const double contact = 2.0 * max_radius;
  const double diagonal = std::hypot(max_x - min_x, max_y - min_y);
  double cell_size =
      std::max(contact + (min_clearance_ ? std::max(*min_clearance_, 0.0) : 0.0), kMinCellSize);
  for (;;) {
    checkPairsWithin(robots, min_x, min_y, cell_size);
    if ((min_clearance_ && *min_clearance_ <= cell_size - contact) || cell_size >= diagonal) break;
    cell_size *= 2.0;
  }
}

// Checks every counted pair whose centres are at most cell_size apart: the grid entries sorted by
// cell, each cell against itself and the forward half of its 8 neighbours (right; upper left,
// upper, upper right), so that each pair of cells is visited once.
void MetricsRecorder::checkPairsWithin(
    const std::vector<RobotTruth>& robots, double min_x,
    // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): corner, cell.
    double min_y, double cell_size) {
  const double inverse_cell_size = 1.0 / cell_size;
  for (GridEntry& entry : grid_) {
    const kinematics::Pose2& pose = robots[entry.robot].pose;
    entry.cell = gridIndex(pose.y - min_y, inverse_cell_size) * kRowStride +
                 gridIndex(pose.x - min_x, inverse_cell_size);
  }
  std::sort(grid_.begin(), grid_.end(), [](const GridEntry& a, const GridEntry& b) {
    return a.cell < b.cell || (a.cell == b.cell && a.robot < b.robot);
  });

  const double reach_sq = cell_size * cell_size;
  const auto check = [&](int a_index, int b_index) {
    const RobotTruth& a = robots[a_index];
    const RobotTruth& b = robots[b_index];
    if (!countsAsPair(a, b)) return;
    const double dx = a.pose.x - b.pose.x;
    const double dy = a.pose.y - b.pose.y;
    const double distance_sq = dx * dx + dy * dy;
    if (distance_sq > reach_sq) return;
    const double clearance = std::sqrt(distance_sq) - a.spec.radius - b.spec.radius;
    if (!min_clearance_ || clearance < *min_clearance_) min_clearance_ = clearance;
    if (clearance < -kCollisionDepth) collided_.insert(std::minmax(a.spec.id, b.spec.id));
  };
  const auto check_against = [&](int begin, int end, int other) {
    for (int k = begin; k < end; ++k) check(grid_[k].robot, grid_[other].robot);
  };

  const int count = static_cast<int>(grid_.size());
  int above = 0;  // first entry at or after the upper-left neighbour of the current cell
  for (int begin = 0; begin < count;) {
    const std::int64_t cell = grid_[begin].cell;
    int end = begin + 1;
    while (end < count && grid_[end].cell == cell) ++end;
    for (int k = begin; k < end; ++k) check_against(k + 1, end, k);
    for (int k = end; k < count && grid_[k].cell == cell + 1; ++k) check_against(begin, end, k);
    // The upper row's three cells are consecutive keys; the cells come in increasing order, so the
    // start of that range only moves forward.
    const std::int64_t upper_first = cell + kRowStride - 1;
    while (above < count && grid_[above].cell < upper_first) ++above;
    for (int k = above; k < count && grid_[k].cell <= upper_first + 2; ++k) {
      check_against(begin, end, k);
    }
    begin = end;
  }
}

Metrics MetricsRecorder::finish(const World& world) const {
  Metrics metrics;
  const auto& robots = world.robots();
  metrics.all_reached = world.allArrived();
  metrics.collision_pairs.assign(collided_.begin(), collided_.end());
  metrics.wall_collisions = static_cast<int>(wall_collided_.size());
  for (const auto& [id, polygon] : wall_collided_) {
    metrics.wall_collision_pairs.emplace_back(id, arena::PolygonRef{polygon < 0, polygon}.name());
  }
  metrics.collisions = static_cast<int>(collided_.size()) + metrics.wall_collisions;
  metrics.min_clearance_m = min_clearance_.value_or(0.0);
  metrics.steps = steps_;
  metrics.sim_time_s = world.time();

  double time_ratio_sum = 0.0, path_ratio_sum = 0.0, makespan = 0.0;
  int arrived = 0, oscillations = 0;
  for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
    const RobotTruth& robot = robots[i];
    if (!robot.spec.goal_W) continue;
    ++metrics.robots;
    oscillations += tracks_.empty() ? 0 : tracks_[i].oscillations;
    if (!robot.arrival_time) continue;
    ++arrived;
    const double straight = shortestRoute(world.map(), robot.spec);
    makespan = std::max(makespan, *robot.arrival_time);
    if (straight > 0.0) {
      time_ratio_sum += *robot.arrival_time / (straight / robot.spec.pref_speed);
      path_ratio_sum += tracks_[i].path_length / straight;
    } else {
      time_ratio_sum += 1.0;
      path_ratio_sum += 1.0;
    }
  }
  metrics.arrived = arrived;
  metrics.makespan_s = metrics.all_reached ? makespan : world.time();
  metrics.mean_time_ratio = arrived > 0 ? time_ratio_sum / arrived : 0.0;
  metrics.mean_path_ratio = arrived > 0 ? path_ratio_sum / arrived : 0.0;
  metrics.oscillations_per_robot =
      metrics.robots > 0 ? static_cast<double>(oscillations) / metrics.robots : 0.0;
  return metrics;
}

nlohmann::ordered_json metricsJson(const Metrics& m) {
  // Non-finite numbers (no pair, no arrival) are null in the object too, not only when written.
  const auto number = [](double value) {
    return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json json;
  json["scenario"] = m.scenario;
  json["mode"] = m.mode;
  json["all_reached"] = m.all_reached;
  json["arrived"] = m.arrived;
  json["robots"] = m.robots;
  json["collisions"] = m.collisions;
  json["collision_pairs"] = nlohmann::ordered_json::array();
  for (const auto& [a, b] : m.collision_pairs) json["collision_pairs"].push_back({a, b});
  json["wall_collisions"] = m.wall_collisions;
  json["wall_collision_pairs"] = nlohmann::ordered_json::array();
  for (const auto& [id, polygon] : m.wall_collision_pairs) {
    json["wall_collision_pairs"].push_back({id, polygon});
  }
  json["min_clearance_m"] = number(m.min_clearance_m);
  json["makespan_s"] = number(m.makespan_s);
  json["mean_time_ratio"] = number(m.mean_time_ratio);
  json["mean_path_ratio"] = number(m.mean_path_ratio);
  json["oscillations_per_robot"] = number(m.oscillations_per_robot);
  json["solver_ns_per_agent_step"] = number(m.solver_ns_per_agent_step);
  json["infeasible_agent_steps"] = m.infeasible_agent_steps;
  json["unseen_neighbor_agent_steps"] = m.unseen_neighbor_agent_steps;
  json["stale_stop_agent_steps"] = m.stale_stop_agent_steps;
  json["dropouts"] = m.dropouts;
  json["agent_steps"] = m.agent_steps;
  json["steps"] = m.steps;
  json["sim_time_s"] = number(m.sim_time_s);
  return json;
}

void writeMetricsJson(const Metrics& m, std::ostream& out) { out << metricsJson(m).dump(2) << '\n'; }

void writeTraceHeader(std::ostream& out) { out << "t,id,x,y,theta,vx,vy\n"; }

void writeTraceRows(const World& world, std::ostream& out) {
  char line[192];
  for (const RobotTruth& robot : world.robots()) {
    const int length = std::snprintf(line, sizeof line, "%.4f,%d,%.5f,%.5f,%.5f,%.5f,%.5f\n",
                                     world.time(), robot.spec.id, robot.pose.x, robot.pose.y,
                                     robot.pose.theta, robot.v_W.x(), robot.v_W.y());
    out.write(line, length);
  }
}

}  // namespace hrvo::world
