// SPDX-License-Identifier: Apache-2.0
#include "hrvo/config/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <string_view>
#include <utility>

#include "map_reader.h"
#include "yaml_detail.h"

namespace hrvo::config {
namespace {

using detail::childPath;
using detail::concat;
using detail::Entry;
using detail::find;
using detail::formatNumber;
using detail::indexPath;
using detail::render;

constexpr std::array<std::string_view, 9> kTopLevelKeys = {
    "name",   "time_step", "max_time", "kinematics", "defaults",
    "robots", "sensing",   "arena",    "obstacles"};
/// Keys that a robot may give itself or inherit from `defaults`.
constexpr std::array<std::string_view, 8> kSharedRobotKeys = {
    "cooperative", "radius",      "pref_speed",    "max_speed",
    "wheel_base",  "goal_radius", "neighbor_dist", "max_neighbors"};
/// Keys that only make sense per robot, never in `defaults`.
constexpr std::array<std::string_view, 4> kPerRobotKeys = {"id", "start", "goal", "velocity"};
constexpr std::array<std::string_view, 6> kSensingKeys = {
    "position_sigma", "velocity_sigma", "latency", "rate_hz", "dropout_rate", "dropout_duration"};
/// [1/s] Largest dropout_rate: 100 dropouts per robot-second is already a dead camera.
constexpr double kMaxDropoutRate = 100.0;
/// [s] Longest dropout_duration.
constexpr double kMaxDropoutDuration = 60.0;

bool contains(const auto& keys, std::string_view key) {
  return std::ranges::find(keys, key) != std::ranges::end(keys);
}

/// A value of a shared robot key, remembered with where it came from for later messages.
template <typename T>
struct Given {
  T value;
  std::string path;  ///< e.g. "defaults.max_speed"
  std::string text;  ///< the value as written in the file
};

/// The shared robot keys given at one level (`defaults` or one robot).
struct RobotParams {
  std::optional<Given<bool>> cooperative;
  std::optional<Given<double>> radius;
  std::optional<Given<double>> pref_speed;
  std::optional<Given<double>> max_speed;
  std::optional<Given<double>> wheel_base;
  std::optional<Given<double>> goal_radius;
  std::optional<Given<double>> neighbor_dist;
  std::optional<Given<int>> max_neighbors;
};

/// The entries of one YAML mapping in file order, after checking that every key is known and
/// unique.
using Entries = std::vector<Entry>;

/// Reads one scenario document, reporting the first problem as a ConfigError (which the public
/// functions turn into a ScenarioError).
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string origin) : reader_(std::move(origin)) {}

  [[nodiscard]] Scenario read(const YAML::Node& root) const;

 private:
  [[nodiscard]] Entries readMapping(const YAML::Node& node, const std::string& path,
                                    const auto& allowed, bool in_defaults) const;

  [[nodiscard]] RobotParams readParams(const Entries& entries, const std::string& path) const;
  void checkSpeeds(const RobotParams& level, double inherited_pref_speed,
                   double inherited_max_speed) const;
  [[nodiscard]] RobotSpec readRobot(const YAML::Node& node, const std::string& path,
                                    const RobotParams& defaults) const;
  [[nodiscard]] SensingSpec readSensing(const YAML::Node& node, double time_step) const;
  void checkOverlaps(const std::vector<RobotSpec>& robots) const;
  void checkGoals(const std::vector<RobotSpec>& robots) const;
  void checkWalls(const std::vector<RobotSpec>& robots, const arena::StaticMap& map) const;

  detail::NodeReader reader_;
};

Entries ScenarioReader::readMapping(const YAML::Node& node, const std::string& path,
                                    const auto& allowed, bool in_defaults) const {
  return reader_.entries(
      node, path,
      [&](const std::string& key, const std::string& key_path, const YAML::Node& value) {
        if (in_defaults && contains(kPerRobotKeys, key)) {
          reader_.fail(key_path, "only allowed per robot, not in defaults", value);
        }
        if (!contains(allowed, key)) {
          reader_.fail(key_path, "unknown key", value);
        }
      });
}

RobotParams ScenarioReader::readParams(const Entries& entries, const std::string& path) const {
  const auto given = [&](std::string_view key, auto read) {
    using T = decltype(read(YAML::Node{}, std::string{}));
    std::optional<Given<T>> result;
    if (const YAML::Node* node = find(entries, key)) {
      const std::string key_path = childPath(path, key);
      result = Given<T>{read(*node, key_path), key_path, render(*node)};
    }
    return result;
  };
  const auto positive = [this](const YAML::Node& n, const std::string& p) {
    return reader_.positive(n, p);
  };
  RobotParams params;
  params.cooperative = given("cooperative", [this](const YAML::Node& n, const std::string& p) {
    return reader_.boolean(n, p);
  });
  params.radius = given("radius", positive);
  params.pref_speed = given("pref_speed", positive);
  params.max_speed = given("max_speed", positive);
  params.wheel_base = given("wheel_base", positive);
  params.goal_radius = given("goal_radius", positive);
  params.neighbor_dist = given("neighbor_dist", positive);
  params.max_neighbors = given("max_neighbors", [this](const YAML::Node& n, const std::string& p) {
    const int value = reader_.integer(n, p);
    if (value < 0) {
      reader_.fail(p, "must be >= 0", n);
    }
    return value;
  });
  return params;
}

/// max_speed >= pref_speed, blaming the key this level gives (max_speed first).
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): pref, then max, as in the rule.
void ScenarioReader::checkSpeeds(const RobotParams& level, double inherited_pref_speed,
                                 double inherited_max_speed) const {
  const double pref_speed = level.pref_speed ? level.pref_speed->value : inherited_pref_speed;
  const double max_speed = level.max_speed ? level.max_speed->value : inherited_max_speed;
  if (max_speed >= pref_speed) {
    return;
  }
  if (level.max_speed) {
    reader_.fail(level.max_speed->path, "must be >= pref_speed (" + formatNumber(pref_speed) + ")",
                 level.max_speed->text);
  }
  if (level.pref_speed) {
    reader_.fail(level.pref_speed->path, "must be <= max_speed (" + formatNumber(max_speed) + ")",
                 level.pref_speed->text);
  }
}

template <typename T>
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): own before inherited, the precedence.
T pick(const std::optional<Given<T>>& own, const std::optional<Given<T>>& inherited, T fallback) {
  if (own) {
    return own->value;
  }
  if (inherited) {
    return inherited->value;
  }
  return fallback;
}

RobotSpec ScenarioReader::readRobot(const YAML::Node& node, const std::string& path,
                                    const RobotParams& defaults) const {
  static constexpr auto kRobotKeys = [] {
    std::array<std::string_view, kPerRobotKeys.size() + kSharedRobotKeys.size()> keys{};
    std::size_t i = 0;
    for (const std::string_view key : kPerRobotKeys) {
      keys[i++] = key;
    }
    for (const std::string_view key : kSharedRobotKeys) {
      keys[i++] = key;
    }
    return keys;
  }();
  const Entries entries = readMapping(node, path, kRobotKeys, false);

  RobotSpec robot;
  const std::string id_path = childPath(path, "id");
  const YAML::Node& id_node = reader_.require(entries, path, "id");
  robot.id = reader_.integer(id_node, id_path);
  if (robot.id < 0) {
    reader_.fail(id_path, "must be >= 0", id_node);
  }

  const std::vector<double> start =
      reader_.numbers(reader_.require(entries, path, "start"), childPath(path, "start"), 3,
                      "a sequence of 3 numbers [x, y, heading]");
  robot.start_W = Eigen::Vector2d(start[0], start[1]);
  robot.start_heading = start[2];

  if (const YAML::Node* goal = find(entries, "goal")) {
    const std::vector<double> xy =
        reader_.numbers(*goal, childPath(path, "goal"), 2, "a sequence of 2 numbers [x, y]");
    robot.goal_W = Eigen::Vector2d(xy[0], xy[1]);
  }
  if (const YAML::Node* velocity = find(entries, "velocity")) {
    const std::vector<double> xy = reader_.numbers(*velocity, childPath(path, "velocity"), 2,
                                                   "a sequence of 2 numbers [vx, vy]");
    robot.velocity_W = Eigen::Vector2d(xy[0], xy[1]);
  }

  const RobotParams own = readParams(entries, path);
  const RobotSpec fallback;
  robot.cooperative = pick(own.cooperative, defaults.cooperative, fallback.cooperative);
  robot.radius = pick(own.radius, defaults.radius, fallback.radius);
  robot.wheel_base = pick(own.wheel_base, defaults.wheel_base, fallback.wheel_base);
  robot.goal_radius = pick(own.goal_radius, defaults.goal_radius, fallback.goal_radius);
  robot.neighbor_dist = pick(own.neighbor_dist, defaults.neighbor_dist, fallback.neighbor_dist);
  robot.max_neighbors = pick(own.max_neighbors, defaults.max_neighbors, fallback.max_neighbors);
  robot.pref_speed = pick(own.pref_speed, defaults.pref_speed, fallback.pref_speed);
  robot.max_speed = pick(own.max_speed, defaults.max_speed, fallback.max_speed);
  checkSpeeds(own, defaults.pref_speed ? defaults.pref_speed->value : fallback.pref_speed,
              defaults.max_speed ? defaults.max_speed->value : fallback.max_speed);

  if (robot.velocity_W) {
    // A moving obstacle follows its velocity and does not reciprocate.
    if (const YAML::Node* goal = find(entries, "goal")) {
      reader_.fail(childPath(path, "goal"),
                   "a moving obstacle (with velocity) must not have a goal", *goal);
    }
    if (robot.cooperative) {
      reader_.fail(childPath(path, "cooperative"),
                   "a moving obstacle (with velocity) must have cooperative: false", "true");
    }
  } else if (!robot.goal_W) {
    reader_.fail(childPath(path, "goal"),
                 "missing required key (a robot without velocity needs a goal)");
  }
  return robot;
}

SensingSpec ScenarioReader::readSensing(const YAML::Node& node, double time_step) const {
  const std::string path = "sensing";
  const Entries entries = readMapping(node, path, kSensingKeys, false);
  SensingSpec sensing;
  if (const YAML::Node* n = find(entries, "position_sigma")) {
    sensing.position_sigma = reader_.nonNegative(*n, childPath(path, "position_sigma"));
  }
  if (const YAML::Node* n = find(entries, "velocity_sigma")) {
    sensing.velocity_sigma = reader_.nonNegative(*n, childPath(path, "velocity_sigma"));
  }
  if (const YAML::Node* n = find(entries, "latency")) {
    sensing.latency = reader_.nonNegative(*n, childPath(path, "latency"));
  }
  if (const YAML::Node* n = find(entries, "rate_hz")) {
    sensing.rate_hz = reader_.positive(*n, childPath(path, "rate_hz"));
  } else {
    sensing.rate_hz = 1.0 / time_step;
  }
  if (const YAML::Node* n = find(entries, "dropout_rate")) {
    const std::string key_path = childPath(path, "dropout_rate");
    sensing.dropout_rate = reader_.nonNegative(*n, key_path);
    if (sensing.dropout_rate > kMaxDropoutRate) {
      reader_.fail(key_path, "must be <= " + formatNumber(kMaxDropoutRate), *n);
    }
  }
  if (const YAML::Node* n = find(entries, "dropout_duration")) {
    const std::string key_path = childPath(path, "dropout_duration");
    sensing.dropout_duration = reader_.positive(*n, key_path);
    if (sensing.dropout_duration > kMaxDropoutDuration) {
      reader_.fail(key_path, "must be <= " + formatNumber(kMaxDropoutDuration), *n);
    }
  }
  return sensing;
}

void ScenarioReader::checkOverlaps(const std::vector<RobotSpec>& robots) const {
  for (std::size_t j = 1; j < robots.size(); ++j) {
    const RobotSpec& b = robots[j];
    for (std::size_t i = 0; i < j; ++i) {
      const RobotSpec& a = robots[i];
      const double distance = (b.start_W - a.start_W).norm();
      const double radii = a.radius + b.radius;
      if (distance < radii) {
        const std::string value =
            concat({"[", formatNumber(b.start_W.x()), ", ", formatNumber(b.start_W.y()), ", ",
                    formatNumber(b.start_heading), "]"});
        const std::string problem =
            concat({"robot ", std::to_string(b.id), " starts overlapping robot ",
                    std::to_string(a.id), ": centres ", formatNumber(distance),
                    " m apart, radii sum to ", formatNumber(radii), " m"});
        reader_.fail(childPath(indexPath("robots", j), "start"), problem, value);
      }
    }
  }
}

std::string renderPoint(const Eigen::Vector2d& p_W) {
  return concat({"[", formatNumber(p_W.x()), ", ", formatNumber(p_W.y()), "]"});
}

/// A body that keeps its start for the whole run: a moving obstacle of velocity zero.
bool standsStill(const RobotSpec& robot) {
  return robot.velocity_W && *robot.velocity_W == Eigen::Vector2d::Zero();
}

void ScenarioReader::checkGoals(const std::vector<RobotSpec>& robots) const {
  // A robot has arrived with its centre within goal_radius of its goal, and two discs must not
  // overlap: both of a pair can be there at once only if their goals are at least the radii sum
  // apart less both goal radii (touching is allowed, as at the start).
  for (std::size_t j = 1; j < robots.size(); ++j) {
    const RobotSpec& b = robots[j];
    if (!b.goal_W) continue;
    for (std::size_t i = 0; i < j; ++i) {
      const RobotSpec& a = robots[i];
      if (!a.goal_W) continue;
      const double distance = (*b.goal_W - *a.goal_W).norm();
      const double radii = a.radius + b.radius;
      const double slack = a.goal_radius + b.goal_radius;
      if (distance + slack < radii) {
        const std::string problem = concat(
            {"robot ", std::to_string(b.id), " and robot ", std::to_string(a.id),
             " cannot both arrive: goals ", formatNumber(distance), " m apart, radii sum to ",
             formatNumber(radii), " m, goal radii to ", formatNumber(slack), " m"});
        reader_.fail(childPath(indexPath("robots", j), "goal"), problem, renderPoint(*b.goal_W));
      }
    }
  }
  // A body that stands still keeps every other robot's centre the radii sum away from its own.
  for (std::size_t j = 0; j < robots.size(); ++j) {
    const RobotSpec& b = robots[j];
    if (!b.goal_W) continue;
    for (const RobotSpec& a : robots) {
      if (!standsStill(a)) continue;
      const double distance = (*b.goal_W - a.start_W).norm();
      const double radii = a.radius + b.radius;
      if (distance + b.goal_radius < radii) {
        const std::string problem =
            concat({"robot ", std::to_string(b.id), " cannot arrive beside robot ",
                    std::to_string(a.id), ", which stands still (velocity [0, 0]): goal ",
                    formatNumber(distance), " m from its centre, radii sum to ",
                    formatNumber(radii), " m, goal radius ", formatNumber(b.goal_radius), " m"});
        reader_.fail(childPath(indexPath("robots", j), "goal"), problem, renderPoint(*b.goal_W));
      }
    }
  }
}

// The polygon of `map` whose wall p_W is nearest (least signed clearance) and that clearance.
std::pair<arena::PolygonRef, double> nearestWall(const arena::StaticMap& map,
                                                 const Eigen::Vector2d& p_W) {
  std::pair<arena::PolygonRef, double> nearest{{}, std::numeric_limits<double>::infinity()};
  if (map.arena) nearest = {{true, 0}, arena::signedClearance(map, {true, 0}, p_W)};
  for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
    const arena::PolygonRef obstacle{false, static_cast<int>(k)};
    const double clearance = arena::signedClearance(map, obstacle, p_W);
    if (clearance < nearest.second) nearest = {obstacle, clearance};
  }
  return nearest;
}

// "inside obstacles[2]" / "outside the arena" for a point beyond a polygon's wall.
std::string beyond(const arena::PolygonRef& polygon) {
  return polygon.is_arena ? std::string("outside the arena") : "inside " + polygon.name();
}

void ScenarioReader::checkWalls(const std::vector<RobotSpec>& robots,
                                const arena::StaticMap& map) const {
  if (map.empty()) return;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    const RobotSpec& robot = robots[j];
    const std::string path = indexPath("robots", j);
    const auto [start_wall, start_clearance] = nearestWall(map, robot.start_W);
    if (start_clearance < robot.radius) {
      const std::string value =
          concat({"[", formatNumber(robot.start_W.x()), ", ", formatNumber(robot.start_W.y()), ", ",
                  formatNumber(robot.start_heading), "]"});
      const std::string where =
          start_clearance < 0.0
              ? "centre " + beyond(start_wall)
              : concat({"centre ", formatNumber(start_clearance), " m from ", start_wall.name(),
                        ", radius ", formatNumber(robot.radius), " m"});
      reader_.fail(childPath(path, "start"),
                   concat({"robot ", std::to_string(robot.id), " starts overlapping ",
                           start_wall.name(), ": ", where}),
                   value);
    }
    if (!robot.goal_W) continue;
    // Arrived is within goal_radius of the goal: somewhere there the disc must fit.
    const auto [goal_wall, goal_clearance] = nearestWall(map, *robot.goal_W);
    if (goal_clearance < 0.0) {
      reader_.fail(childPath(path, "goal"),
                   concat({"robot ", std::to_string(robot.id), " cannot arrive: goal ",
                           beyond(goal_wall)}),
                   renderPoint(*robot.goal_W));
    }
    if (goal_clearance + robot.goal_radius < robot.radius) {
      reader_.fail(childPath(path, "goal"),
                   concat({"robot ", std::to_string(robot.id), " cannot arrive: goal ",
                           formatNumber(goal_clearance), " m from ", goal_wall.name(),
                           ", radius ", formatNumber(robot.radius), " m, goal radius ",
                           formatNumber(robot.goal_radius), " m"}),
                   renderPoint(*robot.goal_W));
    }
  }
}

Scenario ScenarioReader::read(const YAML::Node& root) const {
  if (!root.IsDefined() || root.IsNull()) {
    reader_.fail(detail::kDocumentPath, "empty document");
  }
  const Entries top = readMapping(root, "", kTopLevelKeys, false);
  Scenario scenario;

  scenario.name = reader_.nonEmptyString(reader_.require(top, "", "name"), "name");
  scenario.time_step = reader_.positive(reader_.require(top, "", "time_step"), "time_step");
  scenario.max_time = reader_.positive(reader_.require(top, "", "max_time"), "max_time");

  const YAML::Node& kinematics = reader_.require(top, "", "kinematics");
  const std::string kinematics_name = reader_.string(kinematics, "kinematics");
  if (kinematics_name == "differential_drive") {
    scenario.kinematics = Kinematics::kDifferentialDrive;
  } else if (kinematics_name == "holonomic") {
    scenario.kinematics = Kinematics::kHolonomic;
  } else {
    reader_.fail("kinematics", "must be differential_drive or holonomic", kinematics);
  }

  RobotParams defaults;
  if (const YAML::Node* node = find(top, "defaults")) {
    const Entries entries = readMapping(*node, "defaults", kSharedRobotKeys, true);
    defaults = readParams(entries, "defaults");
    const RobotSpec fallback;
    checkSpeeds(defaults, fallback.pref_speed, fallback.max_speed);
  }

  const YAML::Node& robots = reader_.require(top, "", "robots");
  if (!robots.IsSequence() || robots.size() == 0) {
    reader_.fail("robots", "expected a non-empty sequence of robots", robots);
  }
  std::map<int, std::size_t> index_of_id;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string path = indexPath("robots", i);
    RobotSpec robot = readRobot(robots[i], path, defaults);
    const auto [it, inserted] = index_of_id.emplace(robot.id, i);
    if (!inserted) {
      reader_.fail(childPath(path, "id"),
                   "duplicate id, first used by " + indexPath("robots", it->second),
                   std::to_string(robot.id));
    }
    scenario.robots.push_back(std::move(robot));
  }
  checkOverlaps(scenario.robots);
  checkGoals(scenario.robots);
  scenario.map = detail::readStaticMap(reader_, top);
  checkWalls(scenario.robots, scenario.map);

  if (const YAML::Node* node = find(top, "sensing")) {
    scenario.sensing = readSensing(*node, scenario.time_step);
  }
  return scenario;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& origin) {
  try {
    const ScenarioReader reader(origin);
    return reader.read(detail::parseDocument(yaml_text, origin));
  } catch (const ConfigError& e) {
    // The shared reader reports ConfigError; this loader promises the narrower ScenarioError.
    throw ScenarioError(e.what());
  }
}

Scenario loadScenario(const std::filesystem::path& file) {
  std::string text;
  try {
    text = detail::readFile(file);
  } catch (const ConfigError& e) {
    throw ScenarioError(e.what());
  }
  return parseScenario(text, file.string());
}

}  // namespace hrvo::config
