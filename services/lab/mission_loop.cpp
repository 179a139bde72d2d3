// SPDX-License-Identifier: Apache-2.0
#include "mission_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "lab_plan.h"

namespace hrvo::lab {
namespace {

// [s] A soak lasts hours: a line a second would bury its report.
constexpr double kSoakProgressPeriod = 10.0;
// [s] Never spin: the shortest wait between two steps.
constexpr double kMinWait = 0.001;

double secondsBetween(LabClock::time_point from, LabClock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

MissionLoop::MissionLoop(config::Scenario scenario, MissionSettings settings)
    : scenario_(std::move(scenario)),
      settings_(std::move(settings)),
      progress_period_(settings_.soak_duration
                           ? std::max(settings_.progress_period, kSoakProgressPeriod)
                           : settings_.progress_period),
      next_progress_(progress_period_),
      next_sample_(settings_.soak_sample_period) {
  for (const config::RobotSpec& spec : scenario_.robots) {
    if (!spec.goal_W) continue;
    to_goal_[spec.id] = true;
    legs_[spec.id] = 0;
  }
}

MissionStep MissionLoop::step(const LabSnapshot& lab) {
  MissionStep step;
  const double t = lab.t;
  if (settings_.soak_duration ? t >= *settings_.soak_duration || !lab.simulator_running
                              : !lab.simulator_running) {
    step.done = true;
    return step;
  }
  killDue(lab, step);
  if (!settings_.soak_duration && t > settings_.max_time + settings_.end_grace) {
    step.failure = "the simulator did not end the run by max_time";
    return step;
  }
  if (auto silent = silentService(lab.health, lab.now, settings_.health_silence, expected_exits_)) {
    step.failure = std::move(silent);
    return step;
  }
  if (settings_.soak_duration) {
    orderNextLegs(lab, step);
    if (t >= next_sample_) {
      step.sample_memory = true;
      next_sample_ += settings_.soak_sample_period;
    }
  }
  if (t >= next_progress_) {
    step.progress =
        progressLine(scenario_, lab, legs_, settings_.telemetry_stale, settings_.soak_duration);
    next_progress_ = t + progress_period_;
  }
  double due = next_progress_;
  if (settings_.soak_duration) due = std::min({due, next_sample_, *settings_.soak_duration});
  for (const auto& [robot_id, at] : settings_.kill_agents) {
    if (!killed_.contains(robot_id)) due = std::min(due, at);
  }
  step.wait = std::max(kMinWait, due - t);
  return step;
}

void MissionLoop::killDue(const LabSnapshot& lab, MissionStep& step) {
  for (const auto& [robot_id, at] : settings_.kill_agents) {
    if (lab.t < at || killed_.contains(robot_id)) continue;
    killed_.insert(robot_id);
    expected_exits_.insert(agentInstance(robot_id));
    step.kill_agents.push_back(robot_id);
  }
}

// On reaching its goal a robot gets its start as the new goal, and back (the simulator, run
// --endless, moves the goal in the world too).
void MissionLoop::orderNextLegs(const LabSnapshot& lab, MissionStep& step) {
  for (const config::RobotSpec& spec : scenario_.robots) {
    if (!spec.goal_W) continue;
    const auto view = lab.robots.find(spec.id);
    if (view == lab.robots.end()) continue;
    bool& to_goal = to_goal_[spec.id];
    if (!estimateReached(view->second, spec, to_goal ? *spec.goal_W : spec.start_W)) continue;
    step.goals.push_back({spec.id, to_goal ? spec.start_W : *spec.goal_W});
    to_goal = !to_goal;
    ++legs_[spec.id];
  }
}

bool estimateReached(const RobotView& view, const config::RobotSpec& spec,
                     const Eigen::Vector2d& target_W) {
  return std::hypot(view.x - target_W.x(), view.y - target_W.y()) <= spec.goal_radius + 0.02;
}

std::string progressLine(const config::Scenario& scenario, const LabSnapshot& lab,
                         const std::map<int, int>& legs, double telemetry_stale,
                         std::optional<double> soak_duration) {
  int arrived = 0;
  int with_goal = 0;
  int links_up = 0;
  int legs_total = 0;
  std::uint64_t states = 0;
  std::uint64_t commands = 0;
  double closest = std::numeric_limits<double>::infinity();
  std::string notes;
  const RobotView none;
  const auto view_of = [&](int id) -> const RobotView& {
    const auto view = lab.robots.find(id);
    return view != lab.robots.end() ? view->second : none;
  };
  for (const config::RobotSpec& a : scenario.robots) {
    const RobotView& view = view_of(a.id);
    states += view.states;
    for (const config::RobotSpec& b : scenario.robots) {
      if (b.id <= a.id) continue;
      const RobotView& other = view_of(b.id);
      closest =
          std::min(closest, std::hypot(view.x - other.x, view.y - other.y) - a.radius - b.radius);
    }
    if (!a.goal_W) continue;
    ++with_goal;
    commands += view.commands;
    // A link counts as up only on fresh telemetry: a dead bridge's last word was "up".
    const double telemetry_age = view.telemetry_arrival
                                     ? secondsBetween(*view.telemetry_arrival, lab.now)
                                     : std::numeric_limits<double>::infinity();
    char note[64];
    if (telemetry_age > telemetry_stale) {
      std::snprintf(note, sizeof note, "  robot %d: telemetry %.1f s old", a.id, telemetry_age);
      notes += note;
    } else if (view.link_state == kLinkNotObeying) {
      std::snprintf(note, sizeof note, "  robot %d: NOT OBEYING", a.id);
      notes += note;
    } else if (view.link_state == kLinkUp) {
      ++links_up;
    }
    arrived += estimateReached(view, a, *a.goal_W) ? 1 : 0;
    if (const auto leg = legs.find(a.id); leg != legs.end()) legs_total += leg->second;
  }
  char line[240];
  const auto states_count = static_cast<unsigned long long>(states);
  const auto commands_count = static_cast<unsigned long long>(commands);
  if (soak_duration) {
    std::snprintf(line, sizeof line,
                  "[%7.1f s of %.0f] goals reached %d  closest gap %.2f m  links up %d/%d  "
                  "states %llu  commands %llu",
                  lab.t, *soak_duration, legs_total, closest, links_up, with_goal, states_count,
                  commands_count);
  } else {
    std::snprintf(line, sizeof line,
                  "[%6.1f s] arrived %d/%d  closest gap %.2f m  links up %d/%d  states %llu  "
                  "commands %llu",
                  lab.t, arrived, with_goal, closest, links_up, with_goal, states_count,
                  commands_count);
  }
  if (lab.foreign.count > 0) {
    char note[96];
    std::snprintf(note, sizeof note, "  %llu states of ids not in the lab (last: %d)",
                  static_cast<unsigned long long>(lab.foreign.count), lab.foreign.last_id);
    notes += note;
  }
  return line + notes;
}

std::optional<std::string> silentService(const std::map<std::string, HealthView>& health,
                                         LabClock::time_point now, double silence,
                                         const std::set<std::string>& ignored) {
  for (const auto& [instance, view] : health) {
    if (ignored.contains(instance)) continue;
    const double silent = secondsBetween(view.arrival, now);
    if (silent <= silence) continue;
    char line[200];
    std::snprintf(line, sizeof line,
                  "%s has published no Health for %.1f s: dead or hung (a --prefix wrapper "
                  "may hide its exit)",
                  instance.c_str(), silent);
    return line;
  }
  return std::nullopt;
}

}  // namespace hrvo::lab
