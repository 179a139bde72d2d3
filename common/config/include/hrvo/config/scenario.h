// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hrvo/arena/static_map.h"
#include "hrvo/config/yaml_map.h"

namespace hrvo::config {

enum class Kinematics { kHolonomic, kDifferentialDrive };

/// One robot or moving obstacle of a scenario. SI units, floor frame W.
struct RobotSpec {
  int id = 0;
  Eigen::Vector2d start_W = Eigen::Vector2d::Zero();  ///< [m]
  double start_heading = 0.0;                         ///< [rad], counter-clockwise from +x
  std::optional<Eigen::Vector2d> goal_W;              ///< [m]; absent for a moving obstacle
  /// [m/s] constant velocity of a non-cooperative moving obstacle; absent for robots.
  std::optional<Eigen::Vector2d> velocity_W;
  bool cooperative = true;      ///< false: does not reciprocate (a moving obstacle)
  double radius = 0.17;         ///< [m], > 0
  double pref_speed = 0.25;     ///< [m/s], > 0
  double max_speed = 0.5;       ///< [m/s], > 0; for differential drive the max wheel speed
  double wheel_base = 0.26;     ///< [m], > 0; differential drive only
  double goal_radius = 0.05;    ///< [m], > 0
  double neighbor_dist = 5.0;   ///< [m], > 0
  int max_neighbors = 10;       ///< >= 0
};

/// Optional sensing model: agents see noisy, delayed states through a Kalman filter.
struct SensingSpec {
  double position_sigma = 0.0;  ///< [m], std-dev of each position measurement, >= 0
  /// [m/s] how much a velocity may change unpredictably within one second: the filter's
  /// white-noise acceleration has spectral density velocity_sigma^2 [m^2/s^3]. >= 0.
  double velocity_sigma = 0.0;
  double latency = 0.0;         ///< [s] from capture to the agent seeing it, >= 0
  double rate_hz = 0.0;         ///< [Hz] measurement rate, > 0; absent in the file: 1 / time_step
  /// [1/s] Mean number of dropouts that start per robot per second of simulated time (a Poisson
  /// process per robot), in [0, 100]; 0: none. During a dropout the robot's captures are not
  /// measured (the camera loses its tag).
  double dropout_rate = 0.0;
  double dropout_duration = 1.0;  ///< [s] how long each dropout lasts, in (0, 60]
};

struct Scenario {
  std::string name;
  double time_step = 1.0 / 15.0;  ///< [s], > 0
  double max_time = 60.0;         ///< [s], > 0
  Kinematics kinematics = Kinematics::kDifferentialDrive;
  std::vector<RobotSpec> robots;  ///< in file order; ids unique
  std::optional<SensingSpec> sensing;
  /// Walls and static obstacles (`arena`, `obstacles`); empty: the open plane.
  arena::StaticMap map;
};

/// A scenario file that breaks the schema. what() is one line naming the file, the key and
/// the value: "<file>: <key path>: <problem> (got '<value>')", e.g.
/// "four.yaml: robots[1].radius: must be > 0 (got '-0.1')". The "(got ...)" part is left out
/// when there is no value ("four.yaml: time_step: missing required key"). Other forms:
/// "<file>: line <n>, column <m>: YAML syntax error: <parser message>",
/// "<file>: (document): <problem>", "<file>: cannot open file" and "<file>: larger than 4194304
/// bytes, the most a settings or scenario file may hold" (kMaxConfigFileBytes). A ConfigError, so
/// callers that read several configuration files can catch that alone.
class ScenarioError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// Loads a scenario strictly: unknown keys, wrong types, missing fields, out-of-range values,
/// duplicate ids, robots that start overlapping and goals that cannot all be reached are errors.
/// Goals: two robots cannot both arrive when their goals are closer than their radii sum less
/// their goal radii (each may stop up to its goal_radius from its goal), and a robot cannot arrive
/// where a robot that stands still (a moving obstacle of velocity [0, 0]) keeps it out the same
/// way. Both name a goal (of a pair, the later robot's), e.g. "four.yaml: robots[3].goal: robot 4
/// and robot 1 cannot both arrive: goals 0 m apart, radii sum to 0.34 m, goal radii to 0.1 m
/// (got '[1, 1]')".
/// The static map: `arena` and each of `obstacles` must be simple counter-clockwise polygons of
/// at least 3 vertices (arena::polygonProblem names what is wrong), at most 1000 vertices in all;
/// a robot must start clear of
/// every wall (its disc inside the arena, outside each obstacle) and have a goal it can reach
/// within its goal_radius without touching one, e.g. "room.yaml: robots[0].goal: robot 1 cannot
/// arrive: goal inside obstacles[0] (got '[0, 0]')".
/// @throws ScenarioError
Scenario loadScenario(const std::filesystem::path& file);

/// Same rules for YAML text already in memory; `origin` names it in error messages.
/// @throws ScenarioError
Scenario parseScenario(const std::string& yaml_text, const std::string& origin);

}  // namespace hrvo::config
