#include "hrvo/world/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace hrvo::world {
namespace {

// Oscillation count (metrics JSON): a heading change counts when it exceeds this [rad] ...
constexpr double kTurnThreshold = 0.01;
// ... while the robot moves faster than this [m/s].
constexpr double kMovingSpeed = 0.02;
// Neighbours examined per robot for clearance; contacts beyond the nearest few cannot be nearer.
constexpr int kClearanceNeighbors = 6;

bool countsAsPair(const RobotTruth& a, const RobotTruth& b) {
  return a.spec.cooperative || b.spec.cooperative;
}

}  // namespace

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string jsonString(std::string_view value) {
  std::string out = "\"";
  for (const char c : value) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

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
    const bool travelling = !robot.arrived || *robot.arrival_time > last_motion_time_;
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

  // Clearance and collisions over the nearest neighbours of every robot.
  positions_.resize(count);
  double max_radius = 0.0;
  for (int i = 0; i < count; ++i) {
    positions_[i] = {robots[i].pose.x, robots[i].pose.y};
    max_radius = std::max(max_radius, robots[i].spec.radius);
  }
  index_.build(positions_);
  for (int i = 0; i < count; ++i) {
    index_.query(i, 1e9, kClearanceNeighbors, neighbors_);
    for (const Neighbor& neighbor : neighbors_) {
      const int j = neighbor.index;
      if (!countsAsPair(robots[i], robots[j])) continue;
      const double clearance =
          std::sqrt(neighbor.squared_distance) - robots[i].spec.radius - robots[j].spec.radius;
      min_clearance_ = std::min(min_clearance_, clearance);
      if (clearance < -kCollisionDepth) {
        collided_.insert(std::minmax(robots[i].spec.id, robots[j].spec.id));
      }
    }
  }
}

Metrics MetricsRecorder::finish(const World& world) const {
  Metrics metrics;
  const auto& robots = world.robots();
  metrics.all_reached = world.allArrived();
  metrics.collisions = static_cast<int>(collided_.size());
  metrics.collision_pairs.assign(collided_.begin(), collided_.end());
  metrics.min_clearance_m = min_clearance_ < 1e299 ? min_clearance_ : 0.0;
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
    const double straight = (*robot.spec.goal_W - robot.spec.start_W).norm();
    makespan = std::max(makespan, *robot.arrival_time);
    if (straight > 0.0) {
      time_ratio_sum += *robot.arrival_time / (straight / robot.spec.pref_speed);
      path_ratio_sum += tracks_[i].path_length / straight;
    } else {
      time_ratio_sum += 1.0;
      path_ratio_sum += 1.0;
    }
  }
  metrics.makespan_s = metrics.all_reached ? makespan : world.time();
  metrics.mean_time_ratio = arrived > 0 ? time_ratio_sum / arrived : 0.0;
  metrics.mean_path_ratio = arrived > 0 ? path_ratio_sum / arrived : 0.0;
  metrics.oscillations_per_robot =
      metrics.robots > 0 ? static_cast<double>(oscillations) / metrics.robots : 0.0;
  return metrics;
}

void writeMetricsJson(const Metrics& m, std::ostream& out) {
  out << "{\n";
  out << "  \"scenario\": " << jsonString(m.scenario) << ",\n";
  out << "  \"mode\": " << jsonString(m.mode) << ",\n";
  out << "  \"all_reached\": " << (m.all_reached ? "true" : "false") << ",\n";
  out << "  \"robots\": " << m.robots << ",\n";
  out << "  \"collisions\": " << m.collisions << ",\n";
  out << "  \"collision_pairs\": [";
  for (std::size_t i = 0; i < m.collision_pairs.size(); ++i) {
    out << (i ? ", " : "") << "[" << m.collision_pairs[i].first << ", "
        << m.collision_pairs[i].second << "]";
  }
  out << "],\n";
  out << "  \"min_clearance_m\": " << jsonNumber(m.min_clearance_m) << ",\n";
  out << "  \"makespan_s\": " << jsonNumber(m.makespan_s) << ",\n";
  out << "  \"mean_time_ratio\": " << jsonNumber(m.mean_time_ratio) << ",\n";
  out << "  \"mean_path_ratio\": " << jsonNumber(m.mean_path_ratio) << ",\n";
  out << "  \"oscillations_per_robot\": " << jsonNumber(m.oscillations_per_robot) << ",\n";
  out << "  \"solver_ns_per_agent_step\": " << jsonNumber(m.solver_ns_per_agent_step) << ",\n";
  out << "  \"infeasible_agent_steps\": " << m.infeasible_agent_steps << ",\n";
  out << "  \"unseen_neighbor_agent_steps\": " << m.unseen_neighbor_agent_steps << ",\n";
  out << "  \"stale_stop_agent_steps\": " << m.stale_stop_agent_steps << ",\n";
  out << "  \"dropouts\": " << m.dropouts << ",\n";
  out << "  \"agent_steps\": " << m.agent_steps << ",\n";
  out << "  \"steps\": " << m.steps << ",\n";
  out << "  \"sim_time_s\": " << jsonNumber(m.sim_time_s) << "\n";
  out << "}\n";
}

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
