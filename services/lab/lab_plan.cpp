// SPDX-License-Identifier: Apache-2.0
#include "lab_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "hrvo/agent/agent_core.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/oi/commands.h"
#include "hrvo/vision/camera_model.h"
#include "hrvo/vision/tag_detector.h"
#include "hrvo/vision/tag_family.h"
#include "simulator_core.h"

namespace hrvo::lab {
namespace {

std::string emit(const YAML::Node& node, std::string header) {
  // The header names the scenario, whose name may hold a line break: it must stay one comment.
  for (char& c : header) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << node;
  return "# " + header + "\n" + out.c_str() + "\n";
}

YAML::Node ddsSection(const dds::ParticipantConfig& dds, const std::string& identity) {
  YAML::Node node;
  node["profiles_file"] = std::filesystem::absolute(dds.profiles_file).string();
  node["profile"] = dds.profile;
  node["domain_id"] = dds.domain_id;
  if (dds.security.enabled) {
    YAML::Node security;
    security["enabled"] = true;
    security["dir"] = std::filesystem::absolute(dds.security.dir).string();
    security["identity"] = identity;
    node["security"] = security;
  }
  return node;
}

// A mapping under `key`, created if absent.
YAML::Node section(YAML::Node& parent, const std::string& key) {
  if (!parent[key] || !parent[key].IsMap()) parent[key] = YAML::Node(YAML::NodeType::Map);
  return parent[key];
}

double commandPeriod(const config::Scenario& scenario) { return scenario.time_step; }

/// The parts written one after the other, numbers in the "%g" form the scenario loader writes
/// values in (a chain of std::string operator+ trips a GCC 12 -Wrestrict false positive).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

/// `value` with two digits after the point (metres in messages: "-2.17").
std::string metres(double value) {
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%.2f", value);
  return text.data();
}

/// `value` to three significant digits (pixels in messages: "0.0192").
std::string pixels(double value) {
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%.3g", value);
  return text.data();
}

[[noreturn]] void failAt(const std::filesystem::path& file, const std::string& key,
                         const std::string& problem, const std::string& value) {
  throw config::ConfigError(cat(file.string(), ": ", key, ": ", problem, " (got '", value, "')"));
}

/// One start or goal of a scenario, as the camera must see it.
struct FloorPoint {
  std::string key;    ///< e.g. "robots[2].start"
  std::string value;  ///< as the loader renders it, e.g. "[1.5, -1.5, 0.785]"
  Eigen::Vector2d p_W;
};

std::vector<FloorPoint> floorPoints(const config::Scenario& scenario) {
  std::vector<FloorPoint> points;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const config::RobotSpec& robot = scenario.robots[i];
    points.push_back(
        {cat("robots[", i, "].start"),
         cat("[", robot.start_W.x(), ", ", robot.start_W.y(), ", ", robot.start_heading, "]"),
         robot.start_W});
    if (robot.goal_W) {
      points.push_back({cat("robots[", i, "].goal"),
                        cat("[", robot.goal_W->x(), ", ", robot.goal_W->y(), "]"), *robot.goal_W});
    }
  }
  return points;
}

/// The points farthest from the others first: by distance from their coordinate-wise median,
/// which a few far points do not move (file order among equals).
void farthestFirst(std::vector<FloorPoint>& points) {
  const auto median = [&](int axis) {
    std::vector<double> values;
    values.reserve(points.size());
    for (const FloorPoint& point : points) values.push_back(point.p_W[axis]);
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
  };
  const Eigen::Vector2d centre_W(median(0), median(1));
  std::stable_sort(points.begin(), points.end(), [&](const FloorPoint& a, const FloorPoint& b) {
    return (a.p_W - centre_W).norm() > (b.p_W - centre_W).norm();
  });
}

/// "x in [a, b] m, y in [c, d] m of floor": what the camera sees at `height` (through the
/// corners of its image).
std::string footprint(const vision::CameraModel& camera, double height) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  Eigen::Vector2d min_W = Eigen::Vector2d::Constant(kInfinity);
  Eigen::Vector2d max_W = Eigen::Vector2d::Constant(-kInfinity);
  const double right = camera.width() - 0.5;
  const double bottom = camera.height() - 0.5;
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(right, -0.5), Eigen::Vector2d(right, bottom),
        Eigen::Vector2d(-0.5, bottom)}) {
    const std::optional<Eigen::Vector3d> p_W = camera.floorPoint(corner, height);
    if (!p_W) return "the floor up to the horizon";
    min_W = min_W.cwiseMin(p_W->head<2>());
    max_W = max_W.cwiseMax(p_W->head<2>());
  }
  return cat("x in [", metres(min_W.x()), ", ", metres(max_W.x()), "] m, y in [", metres(min_W.y()),
             ", ", metres(max_W.y()), "] m of floor");
}

/// [px] The edge in the image of a tag of `size` [m] lying at p_W (the shorter of its two
/// axes), or nothing if it is not in front of the camera.
std::optional<double> tagPixels(const vision::CameraModel& camera, const Eigen::Vector3d& p_W,
                                double size) {
  double edge = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d axis_W : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    const std::optional<Eigen::Vector2d> from = camera.project(p_W - 0.5 * size * axis_W);
    const std::optional<Eigen::Vector2d> to = camera.project(p_W + 0.5 * size * axis_W);
    if (!from || !to) return std::nullopt;
    edge = std::min(edge, (*to - *from).norm());
  }
  return edge;
}

/// Every robot carries a tag of its own and is large enough to.
void requireTags(const config::Scenario& scenario, const std::filesystem::path& file,
                 const LabScene& scene) {
  const simulator::AppearanceConfig& appearance = scene.simulator.appearance;
  const std::string template_file = scene.simulator_file.string();
  const double min_radius = simulator::minRadiusForTag(appearance.tag_size);
  std::map<int, int> robot_of_tag;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const config::RobotSpec& robot = scenario.robots[i];
    const int tag = simulator::tagIdOf(appearance, robot.id);
    if (tag < 0 || tag > simulator::kMaxTagId) {
      failAt(file, cat("robots[", i, "].id"),
             cat("robot ", robot.id, " has no tag36h11 tag for the lab's camera: tags are 0 to ",
                 simulator::kMaxTagId, ", a robot's tag is its id unless ", template_file,
                 ": robots.tag_ids gives it one"),
             cat(robot.id));
    }
    const auto [other, inserted] = robot_of_tag.emplace(tag, robot.id);
    if (!inserted) {
      failAt(file, cat("robots[", i, "].id"),
             cat("robot ", robot.id, " would carry tag ", tag, ", as robot ", other->second,
                 " does (", template_file, ": robots.tag_ids)"),
             cat(robot.id));
    }
    if (robot.radius < min_radius) {
      failAt(
          file, cat("robots[", i, "].radius"),
          cat("robot ", robot.id, " is too small to carry the lab's tag: the printed square of a ",
              appearance.tag_size, " m tag (", template_file,
              ": robots.tag_size) needs a radius >= ", min_radius, " m"),
          cat(robot.radius));
    }
  }
}

/// Every start and goal in the camera's view, its tag large enough there to be found.
void requireVisible(const config::Scenario& scenario, const std::filesystem::path& file,
                    const LabScene& scene) {
  const simulator::CameraConfig& config = scene.simulator.camera;
  const vision::CameraModel camera = simulator::makeCamera(scenario, config);
  const double height = scene.simulator.appearance.robot_height;  // the tags lie on top
  const double tag_size = scene.simulator.appearance.tag_size;
  const double least = minTagPixels(scene.quad_decimate);
  // Without a pose and intrinsics the simulator fits its camera to every start and goal.
  const bool fitted = !config.position && !config.intrinsics;
  const std::string view = footprint(camera, 0.0);
  const std::string camera_text =
      cat(camera.width(), "x", camera.height(), " px, ", scene.simulator_file.string(), ": camera");
  std::vector<FloorPoint> points = floorPoints(scenario);
  farthestFirst(points);
  for (const FloorPoint& point : points) {
    const Eigen::Vector3d p_W(point.p_W.x(), point.p_W.y(), height);
    const std::optional<Eigen::Vector2d> pixel = camera.project(p_W);
    const std::optional<double> edge = tagPixels(camera, p_W, tag_size);
    if (edge && !(*edge >= least)) {
      // With tags `least` pixels across at their height, the image spans this much floor.
      const double camera_z = camera.X_FloorCamera().translation().z();
      const double to_floor = camera_z > height ? camera_z / (camera_z - height) : 1.0;
      const double floor_per_pixel = tag_size / least * to_floor;
      failAt(file, point.key,
             cat("the lab's camera (", camera_text, ")",
                 fitted ? ", fitted to every start and goal," : "", " covers ", view, ", and a ",
                 tag_size, " m tag here is ", pixels(*edge), " px across; the localization needs ",
                 least, " px, which this camera gives on at most ",
                 metres(camera.width() * floor_per_pixel), " x ",
                 metres(camera.height() * floor_per_pixel), " m of floor"),
             point.value);
    }
    // The corners of the detected square, in any rotation, within the image.
    const double margin = edge ? *edge / std::sqrt(2.0) : 0.0;
    if (!pixel || !edge || !(pixel->x() >= margin - 0.5) ||
        !(pixel->x() <= camera.width() - 0.5 - margin) || !(pixel->y() >= margin - 0.5) ||
        !(pixel->y() <= camera.height() - 0.5 - margin)) {
      failAt(file, point.key,
             cat("outside the view of the lab's camera (", camera_text, "), which covers ", view),
             point.value);
    }
  }
}

}  // namespace

void requireLabScenario(const config::Scenario& scenario, const std::filesystem::path& file) {
  if (scenario.kinematics != config::Kinematics::kDifferentialDrive) {
    throw config::ConfigError(file.string() +
                              ": kinematics: the lab drives Create robots and needs "
                              "differential_drive (got 'holonomic')");
  }
  // The camera runs at 1 / time_step (the simulator renders at most 100 Hz) and the bridge
  // takes command periods of at most 1 s.
  if (!(scenario.time_step >= kMinLabPeriod && scenario.time_step <= kMaxLabPeriod)) {
    std::ostringstream message;
    message << file.string() << ": time_step: the lab runs its camera and commands at 1 / "
            << "time_step and needs it in [" << kMinLabPeriod << ", " << kMaxLabPeriod
            << "] s (got '" << scenario.time_step << "')";
    throw config::ConfigError(message.str());
  }
  if (scenario.robots.size() > kMaxLabRobots) {
    throw config::ConfigError(cat(file.string(), ": robots: the lab runs at most ", kMaxLabRobots,
                                  " robots and moving obstacles (got '", scenario.robots.size(),
                                  "')"));
  }
  if (std::none_of(scenario.robots.begin(), scenario.robots.end(),
                   [](const config::RobotSpec& robot) { return robot.goal_W.has_value(); })) {
    throw config::ConfigError(file.string() +
                              ": robots: the lab needs a robot with a goal to navigate (got only "
                              "moving obstacles)");
  }
  // Found by the lab scenario fuzzer: wheel_base 1.26 gave a bridge.yaml the bridge refused.
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const config::RobotSpec& robot = scenario.robots[i];
    if (!robot.goal_W || robot.wheel_base <= kMaxLabWheelBase) continue;  // obstacles: no link
    std::ostringstream message;
    message << file.string() << ": robots[" << i << "].wheel_base: the lab's bridge drives "
            << "robots with a wheel base of at most " << kMaxLabWheelBase << " m (got '"
            << robot.wheel_base << "', robot " << robot.id << ")";
    throw config::ConfigError(message.str());
  }
}

LabScene loadLabScene(const LabConfig& lab) {
  LabScene scene;
  scene.simulator = simulator::loadSimulatorConfig(lab.simulator_template);
  scene.simulator_file = lab.simulator_template.lexically_normal();
  // One key of the localization's settings; the localization reads the rest when it starts.
  const config::YamlMap localization = config::YamlMap::loadFile(lab.localization_template);
  const double fallback = vision::TagDetectorParams{}.quad_decimate;
  const std::optional<config::YamlMap> detector = localization.optionalMap("detector");
  scene.quad_decimate = detector ? detector->positive("quad_decimate", fallback) : fallback;
  return scene;
}

double minTagPixels(double quad_decimate) {
  return kTagPixelsPerCell * vision::TagFamily::tag36h11().widthAtBorder() *
         std::max(1.0, quad_decimate);
}

simulator::FaultSpec parseLabFault(const std::string& spec) {
  const std::optional<simulator::FaultSpec> fault = simulator::parseFault(spec);
  if (!fault) {
    throw config::ConfigError(
        cat("--fault: expected ", simulator::kFaultSyntax, " (got '", spec, "')"));
  }
  return *fault;
}

void requireLabScene(const config::Scenario& scenario, const std::filesystem::path& file,
                     const LabScene& scene, const std::vector<std::string>& faults) {
  requireTags(scenario, file, scene);
  requireVisible(scenario, file, scene);
  for (const std::string& spec : faults) {
    const simulator::FaultSpec fault = parseLabFault(spec);
    if (!simulator::faultActsOn(fault, scenario)) {
      const bool any_body = fault.kind == simulator::FaultSpec::Kind::kTagHidden;
      throw config::ConfigError(cat("--fault: ", file.string(), " has no robot ",
                                    any_body ? "or moving obstacle " : "", fault.robot_id,
                                    any_body ? "" : " with a serial link", " (got '", spec, "')"));
    }
  }
}

std::optional<arena::Polygon> viewFootprint(const vision::CameraModel& camera,
                                            double plane_height) {
  // Through a distorting lens the image's edges are curved on the floor: points along them.
  const int points_per_edge = camera.distortion().isZero() ? 1 : 8;
  const double right = camera.width() - 0.5;
  const double bottom = camera.height() - 0.5;
  const std::array<Eigen::Vector2d, 4> corners = {
      Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(right, -0.5), Eigen::Vector2d(right, bottom),
      Eigen::Vector2d(-0.5, bottom)};
  arena::Polygon footprint;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d& from = corners[i];
    const Eigen::Vector2d& to = corners[(i + 1) % corners.size()];
    for (int k = 0; k < points_per_edge; ++k) {
      const Eigen::Vector2d pixel = from + (to - from) * (static_cast<double>(k) / points_per_edge);
      const std::optional<Eigen::Vector3d> p_W = camera.floorPoint(pixel, plane_height);
      if (!p_W || !p_W->allFinite()) return std::nullopt;
      footprint.push_back(p_W->head<2>());
    }
  }
  // The image's corners in order go clockwise on the floor of an unmirrored downward camera.
  if (arena::signedArea(footprint) < 0.0) std::reverse(footprint.begin(), footprint.end());
  if (arena::polygonProblem(footprint)) return std::nullopt;
  return footprint;
}

namespace {

// The polygon with every edge moved `distance` [m] inwards (each vertex where its two edges'
// moved lines cross); nullopt if that is no longer a simple counter-clockwise polygon.
std::optional<arena::Polygon> shrunk(const arena::Polygon& polygon, double distance) {
  const std::size_t n = polygon.size();
  arena::Polygon inner;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& before = polygon[(i + n - 1) % n];
    const Eigen::Vector2d& at = polygon[i];
    const Eigen::Vector2d& after = polygon[(i + 1) % n];
    const Eigen::Vector2d d0 = (at - before).normalized();
    const Eigen::Vector2d d1 = (after - at).normalized();
    // Inwards of a counter-clockwise polygon is to the left of each edge.
    const Eigen::Vector2d n0(-d0.y(), d0.x());
    const Eigen::Vector2d n1(-d1.y(), d1.x());
    const double cross = d0.x() * d1.y() - d0.y() * d1.x();
    if (std::abs(cross) < 1e-9) {
      // Collinear edges: the vertex moves straight inwards.
      inner.push_back(at + distance * n0);
      continue;
    }
    // at + distance * n0 + s * d0 lies on the line at + distance * n1 + t * d1.
    const Eigen::Vector2d gap = distance * (n1 - n0);
    const double s = (gap.x() * d1.y() - gap.y() * d1.x()) / cross;
    inner.push_back(at + distance * n0 + s * d0);
  }
  if (arena::polygonProblem(inner)) return std::nullopt;
  return inner;
}

}  // namespace

arena::StaticMap agentMap(const config::Scenario& scenario, const vision::CameraModel& camera,
                          double tag_height) {
  arena::StaticMap map = scenario.map;
  if (map.arena) return map;
  const std::optional<arena::Polygon> view = viewFootprint(camera, tag_height);
  if (!view) return map;
  double radius = 0.0;
  for (const config::RobotSpec& robot : scenario.robots) radius = std::max(radius, robot.radius);
  std::optional<arena::Polygon> inside = shrunk(*view, radius);
  if (!inside) return map;
  const arena::StaticMap walls{inside, {}};
  for (const config::RobotSpec& robot : scenario.robots) {
    if (!robot.goal_W) continue;
    if (arena::clearance(walls, robot.start_W) < robot.radius ||
        arena::clearance(walls, *robot.goal_W) < robot.radius) {
      return map;
    }
  }
  map.arena = std::move(inside);
  return map;
}

std::string simulatorSettings(const RunPlan& plan, const YAML::Node& simulator_template) {
  requireLabScenario(plan.scenario, plan.scenario_file);
  YAML::Node node = YAML::Clone(simulator_template);
  node["scenario"] = std::filesystem::absolute(plan.scenario_file).string();
  node["run_dir"] = std::filesystem::absolute(plan.run_dir).string();
  node["dds"] = ddsSection(plan.dds, "simulator");
  YAML::Node camera = section(node, "camera");
  camera["frame_rate"] = 1.0 / commandPeriod(plan.scenario);
  return emit(node, "hrvo-simulator settings written by hrvo-lab for " + plan.scenario.name);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the template, then what fills it in.
std::string localizationSettings(const RunPlan& plan, const YAML::Node& localization_template,
                                 const YAML::Node& camera_view, int camera_id) {
  YAML::Node node = YAML::Clone(localization_template);
  node["dds"] = ddsSection(plan.dds, "localization");
  YAML::Node source(YAML::NodeType::Map);
  source["kind"] = "dds";
  source["camera_id"] = camera_id;
  node["source"] = source;
  node["camera"] = YAML::Clone(camera_view["camera"]);
  node["tags"] = YAML::Clone(camera_view["tags"]);
  return emit(node, "hrvo-localization settings written by hrvo-lab for " + plan.scenario.name);
}

std::string bridgeSettings(const RunPlan& plan, const YAML::Node& bridge_template,
                           const std::string& link_model) {
  YAML::Node node = YAML::Clone(bridge_template);
  node["dds"] = ddsSection(plan.dds, "bridge");
  const double period = commandPeriod(plan.scenario);
  node["command_period"] = period;
  // Three missed commands stop a robot (the bridge's default rule).
  node["stale_after"] = 3.0 * period;
  YAML::Node robots(YAML::NodeType::Sequence);
  for (const config::RobotSpec& spec : plan.scenario.robots) {
    if (!spec.goal_W) continue;  // a moving obstacle has no link
    YAML::Node robot;
    robot["id"] = spec.id;
    robot["device"] =
        (std::filesystem::absolute(plan.run_dir) / ("robot_" + std::to_string(spec.id) + ".tty"))
            .string();
    robot["model"] = link_model;
    robot["wheel_base"] = spec.wheel_base;
    robot["max_wheel_speed"] = std::min(spec.max_speed, oi::kMaxWheelSpeed);
    robots.push_back(robot);
  }
  node["robots"] = robots;
  return emit(node, "hrvo-bridge settings written by hrvo-lab for " + plan.scenario.name);
}

std::string agentSettings(const RunPlan& plan, const YAML::Node& agent_template,
                          const config::RobotSpec& robot) {
  YAML::Node node = YAML::Clone(agent_template);
  node["dds"] = ddsSection(plan.dds, agentIdentity(robot.id));
  YAML::Node robot_node = section(node, "robot");
  robot_node["wheel_base"] = robot.wheel_base;
  robot_node["max_wheel_speed"] = std::min(robot.max_speed, oi::kMaxWheelSpeed);
  robot_node["goal_radius"] = robot.goal_radius;
  YAML::Node avoidance = section(node, "avoidance");
  avoidance["neighbor_dist"] = robot.neighbor_dist;
  // No robot has more neighbours than the scenario's other robots (a scenario may say more to
  // mean "all"), and the agent takes at most AgentCore::kMaxTrackedRobots.
  const int others = static_cast<int>(plan.scenario.robots.size()) - 1;
  avoidance["max_neighbors"] =
      std::clamp(robot.max_neighbors, 0,
                 std::clamp(others, 0, static_cast<int>(agent::AgentCore::kMaxTrackedRobots)));
  // Every body the camera tracks (robots and moving obstacles): their states always get through.
  YAML::Node lab_ids(YAML::NodeType::Sequence);
  for (const config::RobotSpec& body : plan.scenario.robots) lab_ids.push_back(body.id);
  lab_ids.SetStyle(YAML::EmitterStyle::Flow);
  node["lab_ids"] = lab_ids;
  YAML::Node timing = section(node, "timing");
  const double period = commandPeriod(plan.scenario);
  timing["command_period"] = period;
  // Own state older than three periods stops the robot, but never sooner than the template says.
  const double stale_after = timing["stale_after"] ? timing["stale_after"].as<double>() : 0.0;
  timing["stale_after"] = std::max(stale_after, 3.0 * period);
  if (!plan.map_file.empty()) node["map"] = plan.map_file.string();
  return emit(node, "hrvo-agent settings written by hrvo-lab for robot " +
                        std::to_string(robot.id) + " of " + plan.scenario.name);
}

std::string mapFileText(const arena::StaticMap& map, const std::string& scenario_name) {
  const auto polygon = [](const arena::Polygon& vertices) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (const Eigen::Vector2d& vertex : vertices) {
      YAML::Node point(YAML::NodeType::Sequence);
      point.push_back(vertex.x());
      point.push_back(vertex.y());
      point.SetStyle(YAML::EmitterStyle::Flow);
      node.push_back(point);
    }
    node.SetStyle(YAML::EmitterStyle::Flow);
    return node;
  };
  YAML::Node node(YAML::NodeType::Map);
  if (map.arena) node["arena"] = polygon(*map.arena);
  YAML::Node obstacles(YAML::NodeType::Sequence);
  for (const arena::Polygon& obstacle : map.obstacles) obstacles.push_back(polygon(obstacle));
  node["obstacles"] = obstacles;
  return emit(node, "hrvo-agent map written by hrvo-lab for " + scenario_name);
}

std::string agentIdentity(int robot_id) {
  std::string identity = "agent-";
  identity += std::to_string(robot_id);
  return identity;
}

std::string agentInstance(int robot_id) {
  std::string instance = "agent_";
  instance += std::to_string(robot_id);
  return instance;
}

std::string ctlSettings(const RunPlan& plan) {
  YAML::Node node;
  node["dds"] = ddsSection(plan.dds, kOperatorIdentity);
  return emit(node, "hrvo-ctl settings written by hrvo-lab for " + plan.scenario.name +
                        ": hrvo-ctl --config THIS_FILE status");
}

std::filesystem::path securityDir(const LabSecurity& security,
                                  const std::filesystem::path& out_dir) {
  return security.dir.empty() ? std::filesystem::absolute(out_dir) / "security" : security.dir;
}

std::vector<std::string> securityInitCommand(const LabSecurity& security,
                                             const std::filesystem::path& dir,
                                             const config::Scenario& scenario) {
  std::string robots;
  for (const config::RobotSpec& robot : scenario.robots) {
    if (!robot.goal_W) continue;
    if (!robots.empty()) robots += ',';
    robots += std::to_string(robot.id);
  }
  return {security.tool.string(), "init", dir.string(), "--robots", robots, "--operator"};
}

dds::ParticipantConfig securedParticipant(dds::ParticipantConfig dds,
                                          const std::filesystem::path& dir, std::string identity) {
  dds.security = dds::SecurityConfig{true, dir, std::move(identity)};
  return dds;
}

}  // namespace hrvo::lab
