// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulated_robot.h"
#include "hrvo/config/scenario.h"
#include "hrvo/vision/frame_renderer.h"
#include "hrvo/world/metrics.h"
#include "hrvo/world/world.h"
#include "simulator_config.h"

namespace hrvo::simulator {

/// The scenario and the settings do not fit together: a scenario that is not differential drive,
/// a robot whose tag id is out of [0, kMaxTagId] or shared, a tag that does not fit on its robot,
/// a fault naming a robot without a link. Not a config::ConfigError: it shows only once both the
/// settings (file and command line) and the scenario are read, and no one file is to blame.
/// what() is one line naming the key and the value, e.g. "faults: robot 77 is not a robot of the
/// scenario (got '77')".
class ScenarioMismatchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The camera a configuration asks for: the configured pose and intrinsics, or the default
/// overhead camera over the bounding box of all starts and goals (see CameraConfig).
vision::CameraModel makeCamera(const config::Scenario& scenario, const CameraConfig& camera);

/// The tag36h11 id of robot `robot_id`: the configured one, or the robot id itself.
int tagIdOf(const AppearanceConfig& appearance, int robot_id);

/// [m] The smallest robot that carries a tag of `tag_size` [m]: the printed square (10 of the 8
/// cells the detected square spans, tag36h11) must fit inside the robot's disc, edge <= radius *
/// sqrt(2).
double minRadiusForTag(double tag_size);

/// Whether `fault` acts on something of `scenario`: a camera stall always; a hidden tag on any
/// robot or moving obstacle; the link, latency and wheel faults on a robot with a serial link
/// (one with a goal).
bool faultActsOn(const FaultSpec& fault, const config::Scenario& scenario);

/// The simulator without I/O, threads or clocks: the world of a scenario driven by emulated
/// Create robots (one RobotLink per robot with a goal; moving obstacles keep their constant
/// velocity), faults, the camera schedule and the ground-truth trace and metrics. Time is the
/// simulator's clock [s] from 0, advanced by step() in fixed physics steps.
///
/// Two times: the clock (links, camera schedule) always runs; the mission time (world, trace,
/// metrics, faults, max_time) starts at 0 when the mission starts. Until then the world stands
/// still — robots and moving obstacles alike — while the camera and the links already work, so
/// the services can lock on before anything moves, and the run is measured from its start.
class SimulatorCore {
 public:
  enum class Start { kNow, kOnRequest };

  /// @throws ScenarioMismatchError if the scenario cannot be run here (not differential drive,
  /// a tag id out of range or shared, a fault naming a robot that is not in the scenario).
  SimulatorCore(const config::Scenario& scenario, const SimulatorConfig& config,
                Start start = Start::kNow);

  /// [s] the simulator's clock.
  [[nodiscard]] double time() const { return clock_; }
  /// [s] clock after the next step().
  [[nodiscard]] double nextStepTime() const { return clock_ + config_.physics_step; }
  /// [s] time since the mission started (0 before).
  [[nodiscard]] double missionTime() const { return world_.time(); }
  [[nodiscard]] bool missionStarted() const { return mission_started_; }
  /// Starts the mission at the current clock (no-op once started).
  void startMission() { mission_started_ = true; }
  /// From now on finished() stays false whatever happens: the run ends when its driver stops
  /// it (a soak run, whose goals keep changing).
  void runEndlessly() { endless_ = true; }
  /// Gives robot `robot_id` a new goal (World::setGoal). False if no robot with a goal has
  /// that id or the goal is not finite.
  bool setGoal(int robot_id, const Eigen::Vector2d& goal_W);

  /// One physics step: faults at the current time, host bytes due delivered to the robots, the
  /// world integrated over physics_step from the robots' wheel speeds, robots advanced, metrics
  /// and (at the trace period) trace rows.
  void step();

  /// The mission started and all robots arrived, or max_time of mission time was reached.
  [[nodiscard]] bool finished() const;
  [[nodiscard]] bool allArrived() const { return world_.allArrived(); }

  /// True when the camera is due to capture at the current time. A frame that falls in a camera
  /// stall is skipped (its sequence number is not used, so receivers see the gap).
  [[nodiscard]] bool frameDue();
  /// Renders the current world and consumes the due frame. Returns its sequence number.
  std::uint32_t renderFrame(cv::Mat& frame);
  /// Consumes the due frame without rendering it: a camera that cannot keep up drops a frame
  /// rather than deliver it late (receivers see the gap in the sequence numbers).
  void dropFrame() { ++next_frame_index_; }
  /// [s] one camera period
  [[nodiscard]] double framePeriod() const { return frame_period_; }
  /// [s] clock at the capture of the last rendered frame.
  [[nodiscard]] double lastFrameTime() const { return last_frame_time_; }
  /// What the camera sees, in the localization service's schema (services/localization/
  /// README.md): the `camera:` block (size, intrinsics, distortion, position, yaw) and the
  /// `tags:` list (tag id, robot id, radius, cooperative, height, size) of every robot.
  [[nodiscard]] std::string cameraViewYaml() const;

  /// Emulated robots, in scenario order.
  [[nodiscard]] std::size_t linkCount() const { return links_.size(); }
  [[nodiscard]] int robotId(std::size_t link) const { return robot_ids_.at(link); }
  /// False while a link_drop fault holds the link down.
  [[nodiscard]] bool linkUp(std::size_t link) const;
  /// True while a tag_hidden fault keeps robot `robot_id`'s tag out of the frames.
  [[nodiscard]] bool tagHidden(int robot_id) const;
  /// Bytes the host wrote on link `link`, read at the current time.
  void fromHost(std::size_t link, std::span<const std::uint8_t> bytes);
  /// Bytes the robot's side of link `link` delivers to the host by the current time.
  std::vector<std::uint8_t> toHost(std::size_t link);
  /// The port closed: bytes in flight are lost.
  void dropLink(std::size_t link);
  [[nodiscard]] const RobotLink& link(std::size_t link) const { return links_.at(link); }
  RobotLink& link(std::size_t link) { return links_.at(link); }

  [[nodiscard]] const world::World& world() const { return world_; }
  [[nodiscard]] const vision::CameraModel& camera() const { return renderer_.camera(); }
  /// Metrics so far ("simulator" mode).
  [[nodiscard]] world::Metrics metrics() const;
  /// The ground-truth trace CSV so far (header and rows as the batch simulator writes them),
  /// ending with the current state (rows come every trace period, and the run may end between).
  [[nodiscard]] std::string trace() const;

 private:
  void applyFaults();
  [[nodiscard]] bool active(const FaultSpec& fault) const;

  config::Scenario scenario_;
  SimulatorConfig config_;
  world::World world_;
  world::MetricsRecorder recorder_;
  std::vector<RobotLink> links_;
  std::vector<int> robot_ids_;
  std::vector<int> world_index_;  // per link
  std::vector<bool> wheel_dropped_;
  std::vector<int> tag_ids_;      // per world robot
  vision::FrameRenderer renderer_;
  std::vector<vision::RobotAppearance> appearances_;
  double frame_period_;
  std::uint32_t next_frame_index_ = 0;
  double last_frame_time_ = 0.0;
  double clock_ = 0.0;
  bool mission_started_;
  bool endless_ = false;
  double trace_period_;
  double next_trace_time_ = 0.0;
  double last_trace_time_ = 0.0;
  std::ostringstream trace_;
};

}  // namespace hrvo::simulator
