// SPDX-License-Identifier: Apache-2.0
#include "simulator_core.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace hrvo::simulator {
namespace {

constexpr double kTimeEpsilon = 1e-9;

vision::FrameStyle frameStyle(const CameraConfig& camera) {
  vision::FrameStyle style;
  style.floor_grey = static_cast<std::uint8_t>(camera.floor_grey);
  style.floor_texture = camera.floor_texture;
  style.disc_grey = static_cast<std::uint8_t>(camera.disc_grey);
  style.tag.supersampling = camera.supersampling;
  style.blur_sigma = camera.blur_sigma;
  style.noise_sigma = camera.noise_sigma;
  style.seed = camera.seed;
  return style;
}

// The scenario's static map as the camera sees it: flat on the floor.
vision::FloorPlan floorPlan(const arena::StaticMap& map) {
  vision::FloorPlan plan;
  plan.arena_W = map.arena;
  plan.obstacles_W = map.obstacles;
  return plan;
}

}  // namespace

vision::CameraModel makeCamera(const config::Scenario& scenario, const CameraConfig& camera) {
  // Bounding box of every start and goal, grown by the largest radius and the margin.
  Eigen::Vector2d min_W = Eigen::Vector2d::Constant(1e300);
  Eigen::Vector2d max_W = Eigen::Vector2d::Constant(-1e300);
  double radius = 0.0;
  for (const config::RobotSpec& robot : scenario.robots) {
    min_W = min_W.cwiseMin(robot.start_W);
    max_W = max_W.cwiseMax(robot.start_W);
    if (robot.goal_W) {
      min_W = min_W.cwiseMin(*robot.goal_W);
      max_W = max_W.cwiseMax(*robot.goal_W);
    }
    radius = std::max(radius, robot.radius);
  }
  if (scenario.robots.empty()) {
    min_W.setZero();
    max_W.setZero();
  }
  min_W -= Eigen::Vector2d::Constant(radius + camera.margin);
  max_W += Eigen::Vector2d::Constant(radius + camera.margin);
  const Eigen::Vector2d centre = 0.5 * (min_W + max_W);
  const Eigen::Vector3d position =
      camera.position.value_or(Eigen::Vector3d(centre.x(), centre.y(), camera.mount_height));
  vision::Intrinsics intrinsics;
  if (camera.intrinsics) {
    intrinsics = *camera.intrinsics;
  } else {
    // The box's extent along the image axes (rotated by yaw), seen from the camera's height.
    const Eigen::Vector2d extent = (max_W - min_W).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
    const double c = std::abs(std::cos(camera.yaw));
    const double s = std::abs(std::sin(camera.yaw));
    const double along_u = c * extent.x() + s * extent.y();
    const double along_v = s * extent.x() + c * extent.y();
    const double f =
        std::max(std::min(camera.width / along_u, camera.height / along_v) * position.z(),
                 std::numeric_limits<double>::min());
    intrinsics = {f, f, 0.5 * (camera.width - 1), 0.5 * (camera.height - 1)};
  }
  return vision::CameraModel(camera.width, camera.height, intrinsics, camera.distortion,
                             vision::CameraModel::lookingDown(position, camera.yaw));
}

int tagIdOf(const AppearanceConfig& appearance, int robot_id) {
  const auto found = appearance.tag_ids.find(robot_id);
  return found != appearance.tag_ids.end() ? found->second : robot_id;
}

double minRadiusForTag(double tag_size) { return tag_size * 10.0 / 8.0 / std::sqrt(2.0); }

bool faultActsOn(const FaultSpec& fault, const config::Scenario& scenario) {
  if (fault.kind == FaultSpec::Kind::kCameraStall) return true;
  return std::any_of(scenario.robots.begin(), scenario.robots.end(),
                     [&](const config::RobotSpec& robot) {
                       // A tag can be hidden on any body the camera sees; the other faults act on
                       // a robot's link, and moving obstacles have none.
                       return robot.id == fault.robot_id &&
                              (fault.kind == FaultSpec::Kind::kTagHidden || !robot.velocity_W);
                     });
}

SimulatorCore::SimulatorCore(const config::Scenario& scenario, const SimulatorConfig& config,
                             Start start)
    : scenario_(scenario),
      config_(config),
      world_(scenario),
      // Oscillations and path length per sensing cycle, as in the batch simulator.
      recorder_(scenario.time_step),
      renderer_(makeCamera(scenario, config.camera), frameStyle(config.camera),
                floorPlan(scenario.map)),
      frame_period_(1.0 / config.camera.frame_rate),
      mission_started_(start == Start::kNow),
      trace_period_(config.trace_period > 0.0 ? config.trace_period : scenario.time_step) {
  if (scenario.kinematics != config::Kinematics::kDifferentialDrive) {
    throw ScenarioMismatchError(scenario.name +
                                ": kinematics: the simulator drives Create robots and needs "
                                "differential_drive (got 'holonomic')");
  }
  std::set<int> tags;
  for (std::size_t i = 0; i < world_.robots().size(); ++i) {
    const config::RobotSpec& spec = world_.robots()[i].spec;
    const int tag = tagIdOf(config.appearance, spec.id);
    if (tag < 0 || tag > kMaxTagId) {
      throw ScenarioMismatchError("robots.tag_ids: robot " + std::to_string(spec.id) +
                                  " needs a tag36h11 id in [0, 586] (got '" + std::to_string(tag) +
                                  "')");
    }
    if (!tags.insert(tag).second) {
      throw ScenarioMismatchError("robots.tag_ids: tag " + std::to_string(tag) +
                                  " is used by two robots (robot " + std::to_string(spec.id) + ")");
    }
    if (spec.radius < minRadiusForTag(config.appearance.tag_size)) {
      throw ScenarioMismatchError("robots.tag_size: the tag does not fit on robot " +
                                  std::to_string(spec.id) + " (got '" +
                                  std::to_string(config.appearance.tag_size) + "')");
    }
    tag_ids_.push_back(tag);
    if (spec.velocity_W) continue;  // moving obstacle: no serial port
    EmulatedRobotParams params;
    params.model = config.link.model;
    params.mode_encoding = config.link.mode_encoding;
    params.wheel_base = spec.wheel_base;
    params.command_timeout = config.link.command_timeout;
    links_.emplace_back(params, config.link.latency);
    robot_ids_.push_back(spec.id);
    world_index_.push_back(static_cast<int>(i));
    wheel_dropped_.push_back(false);
  }
  for (const FaultSpec& fault : config.faults) {
    if (!faultActsOn(fault, scenario)) {
      throw ScenarioMismatchError("faults: robot " + std::to_string(fault.robot_id) +
                                  " is not a robot of the scenario (got '" +
                                  std::to_string(fault.robot_id) + "')");
    }
  }
  recorder_.observe(world_);
  world::writeTraceHeader(trace_);
  world::writeTraceRows(world_, trace_);
  next_trace_time_ = trace_period_;
  applyFaults();
}

bool SimulatorCore::active(const FaultSpec& fault) const {
  const double t = world_.time() + kTimeEpsilon;
  return t >= fault.start && t < fault.start + fault.duration;
}

void SimulatorCore::applyFaults() {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    double latency = config_.link.latency;
    bool dropped = false;
    for (const FaultSpec& fault : config_.faults) {
      if (fault.robot_id != robot_ids_[i] || !active(fault)) continue;
      if (fault.kind == FaultSpec::Kind::kLatency) latency = fault.latency;
      if (fault.kind == FaultSpec::Kind::kWheelDrop) dropped = true;
    }
    if (links_[i].latency() != latency) links_[i].setLatency(latency);
    if (dropped != wheel_dropped_[i]) {
      links_[i].robot().setWheelDrop(dropped, world_.time());
      wheel_dropped_[i] = dropped;
    }
  }
}

bool SimulatorCore::tagHidden(int robot_id) const {
  return std::any_of(config_.faults.begin(), config_.faults.end(), [&](const FaultSpec& fault) {
    return fault.kind == FaultSpec::Kind::kTagHidden && fault.robot_id == robot_id &&
           mission_started_ && active(fault);
  });
}

bool SimulatorCore::linkUp(std::size_t link) const {
  return std::ranges::none_of(config_.faults, [&](const FaultSpec& fault) {
    return fault.kind == FaultSpec::Kind::kLinkDrop && fault.robot_id == robot_ids_.at(link) &&
           active(fault);
  });
}

void SimulatorCore::step() {
  applyFaults();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    links_[i].advance(clock_);
    world_.setWheelSpeeds(world_index_[i], links_[i].robot().wheelSpeeds());
  }
  clock_ += config_.physics_step;
  if (mission_started_) {
    world_.step(config_.physics_step);
    recorder_.observe(world_);
    if (world_.time() + kTimeEpsilon >= next_trace_time_) {
      world::writeTraceRows(world_, trace_);
      last_trace_time_ = world_.time();
      next_trace_time_ += trace_period_;
    }
  }
  for (RobotLink& link : links_) link.advance(clock_);
}

bool SimulatorCore::setGoal(int robot_id, const Eigen::Vector2d& goal_W) {
  const auto& robots = world_.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].spec.id != robot_id) continue;
    if (!robots[i].spec.goal_W || !goal_W.allFinite()) return false;
    world_.setGoal(static_cast<int>(i), goal_W);
    return true;
  }
  return false;
}

bool SimulatorCore::finished() const {
  return mission_started_ && !endless_ &&
         (world_.allArrived() || world_.time() + kTimeEpsilon >= scenario_.max_time);
}

bool SimulatorCore::frameDue() {
  while (clock_ + kTimeEpsilon >= next_frame_index_ * frame_period_) {
    bool stalled = false;
    for (const FaultSpec& fault : config_.faults) {
      if (fault.kind == FaultSpec::Kind::kCameraStall && active(fault)) stalled = true;
    }
    if (!stalled) return true;
    ++next_frame_index_;
  }
  return false;
}

std::uint32_t SimulatorCore::renderFrame(cv::Mat& frame) {
  appearances_.clear();
  for (std::size_t i = 0; i < world_.robots().size(); ++i) {
    const world::RobotTruth& robot = world_.robots()[i];
    vision::RobotAppearance appearance;
    appearance.tag_id = tagHidden(robot.spec.id) ? -1 : tag_ids_[i];
    appearance.x = robot.pose.x;
    appearance.y = robot.pose.y;
    appearance.heading = robot.pose.theta;
    appearance.radius = robot.spec.radius;
    appearance.height = config_.appearance.robot_height;
    appearance.tag_size = config_.appearance.tag_size;
    appearances_.push_back(appearance);
  }
  renderer_.render(appearances_, frame);
  last_frame_time_ = clock_;
  return next_frame_index_++;
}

std::string SimulatorCore::cameraViewYaml() const {
  const vision::CameraModel& camera = renderer_.camera();
  const vision::Intrinsics& k = camera.intrinsics();
  const vision::Distortion& d = camera.distortion();
  const Eigen::Vector3d p = camera.X_FloorCamera().translation();
  std::ostringstream out;
  out.precision(17);
  out << "# Written by hrvo-simulator: what its camera sees, in hrvo-localization's schema.\n"
      << "camera:\n"
      << "  width: " << camera.width() << "\n  height: " << camera.height() << "\n"
      << "  intrinsics: {fx: " << k.fx << ", fy: " << k.fy << ", cx: " << k.cx
      << ", cy: " << k.cy << "}\n"
      << "  distortion: {k1: " << d.k1 << ", k2: " << d.k2 << ", p1: " << d.p1
      << ", p2: " << d.p2 << ", k3: " << d.k3 << "}\n"
      << "  position: [" << p.x() << ", " << p.y() << ", " << p.z() << "]\n"
      << "  yaw: " << config_.camera.yaw << "\n"
      << "tags:\n";
  for (std::size_t i = 0; i < world_.robots().size(); ++i) {
    const config::RobotSpec& spec = world_.robots()[i].spec;
    out << "  - {tag_id: " << tag_ids_[i] << ", robot_id: " << spec.id
        << ", radius: " << spec.radius << ", cooperative: " << (spec.cooperative ? "true" : "false")
        << ", height: " << config_.appearance.robot_height
        << ", size: " << config_.appearance.tag_size << "}\n";
  }
  return out.str();
}

void SimulatorCore::fromHost(std::size_t link, std::span<const std::uint8_t> bytes) {
  links_.at(link).fromHost(bytes, clock_);
}

std::vector<std::uint8_t> SimulatorCore::toHost(std::size_t link) {
  return links_.at(link).toHost(clock_);
}

void SimulatorCore::dropLink(std::size_t link) { links_.at(link).drop(); }

std::string SimulatorCore::trace() const {
  if (world_.time() <= last_trace_time_ + kTimeEpsilon) return trace_.str();
  std::ostringstream last;
  world::writeTraceRows(world_, last);
  return trace_.str() + last.str();
}

world::Metrics SimulatorCore::metrics() const {
  world::Metrics metrics = recorder_.finish(world_);
  metrics.scenario = scenario_.name;
  metrics.mode = "simulator";
  return metrics;
}

}  // namespace hrvo::simulator
