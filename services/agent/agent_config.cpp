// SPDX-License-Identifier: Apache-2.0
#include "agent_config.h"

#include <algorithm>
#include <limits>
#include <memory>

#include <yaml-cpp/yaml.h>

#include "hrvo/config/map_file.h"
#include "hrvo/config/yaml_map.h"

namespace hrvo::agent {

AgentSettings loadAgentSettings(const std::filesystem::path& file, int robot_id) {
  const config::YamlMap root = config::YamlMap::loadFile(file);
  AgentSettings settings;
  AgentConfig& core = settings.core;
  core.robot_id = robot_id;

  settings.dds = dds::readParticipantConfig(root.map("dds"));

  if (const auto robot = root.optionalMap("robot")) {
    core.wheel_base = robot->positive("wheel_base", core.wheel_base);
    core.max_wheel_speed = robot->positive("max_wheel_speed", core.max_wheel_speed);
    core.goal_radius = robot->positive("goal_radius", core.goal_radius);
    robot->finish();
  }
  if (const auto avoidance = root.optionalMap("avoidance")) {
    core.planner.mode = *parseAvoidanceMode(avoidance->oneOf(
        "mode", kAvoidanceModeNames, std::string(avoidanceModeName(core.planner.mode))));
    core.neighbor_dist = avoidance->positive("neighbor_dist", core.neighbor_dist);
    core.max_neighbors = avoidance->integerIn(
        "max_neighbors", 0, static_cast<int>(AgentCore::kMaxTrackedRobots), core.max_neighbors);
    core.planner.obstacle.safety_margin =
        avoidance->nonNegative("safety_margin", core.planner.obstacle.safety_margin);
    core.planner.solver.fallback_time_horizon =
        avoidance->positive("fallback_horizon", core.planner.solver.fallback_time_horizon);
    core.tau_cycles = avoidance->positive("tau_cycles", core.tau_cycles);
    core.planner.obstacle.time_horizon =
        avoidance->nonNegative("time_horizon", core.planner.obstacle.time_horizon);
    core.planner.wall_time_horizon =
        avoidance->positive("wall_horizon", core.planner.wall_time_horizon);
    avoidance->finish();
  }
  if (root.has("map")) {
    // The lab's static map: one file for every agent (and the simulator).
    std::filesystem::path map_file = root.string("map");
    if (map_file.is_relative()) map_file = root.baseDirectory() / map_file;
    try {
      core.map = std::make_shared<const arena::StaticMap>(config::loadMapFile(map_file));
    } catch (const config::ConfigError& e) {
      // Named from the settings that point at it: the map file's own message follows.
      root.fail("map", std::string("bad map file: ") + e.what());
    }
  }
  if (const auto timing = root.optionalMap("timing")) {
    settings.command_period = timing->positive("command_period", settings.command_period);
    core.default_cycle = settings.command_period;
    core.stale_after = timing->positive("stale_after", core.stale_after);
    core.slow_after = timing->nonNegative("slow_after", core.slow_after);
    core.accepted_stamps.max_ahead =
        timing->nonNegative("max_clock_skew", core.accepted_stamps.max_ahead);
    core.accepted_stamps.max_behind =
        timing->positive("max_state_age", core.accepted_stamps.max_behind);
    settings.health_period = timing->positive("health_period", settings.health_period);
    timing->finish();
  }
  if (const auto unseen = root.optionalMap("unseen")) {
    core.unseen.neighbor_max_speed =
        unseen->positive("neighbor_max_speed", core.unseen.neighbor_max_speed);
    core.unseen.reciprocity_timeout =
        unseen->nonNegative("reciprocity_timeout", core.unseen.reciprocity_timeout);
    core.unseen.cooperative_stop_within =
        unseen->nonNegative("cooperative_stop_within", core.unseen.cooperative_stop_within);
    unseen->finish();
  }
  settings.ownership_strength = static_cast<std::uint32_t>(
      root.integerIn("ownership_strength", 0, std::numeric_limits<int>::max(),
                     static_cast<int>(settings.ownership_strength)));
  if (root.has("lab_ids")) {
    const std::vector<int> ids =
        root.distinctIntegersIn("lab_ids", 0, std::numeric_limits<std::int32_t>::max());
    if (ids.size() > AgentCore::kMaxTrackedRobots / 2) {
      root.fail("lab_ids", "lists " + std::to_string(ids.size()) + " ids, at most " +
                               std::to_string(AgentCore::kMaxTrackedRobots / 2));
    }
    if (std::find(ids.begin(), ids.end(), robot_id) == ids.end()) {
      root.fail("lab_ids", "does not list this robot (" + std::to_string(robot_id) + ")");
    }
    settings.lab_ids = std::vector<std::int32_t>(ids.begin(), ids.end());
    core.lab_ids = ids;
  }
  root.finish();
  return settings;
}

}  // namespace hrvo::agent
