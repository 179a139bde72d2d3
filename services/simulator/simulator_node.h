// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "hrvo/dds/participant_config.h"
#include "pty_port.h"
#include "simulator_core.h"

namespace hrvo::simulator {

struct NodeOptions {
  bool quiet = false;  ///< no progress lines on stdout besides the port list
  /// Start the mission (SimulatorCore::Start::kOnRequest) once a Goal has arrived over DDS for
  /// every robot of the scenario that has one.
  bool start_on_goals = false;
  /// With start_on_goals: after the start, every Goal received moves its robot's goal in the
  /// world too, and the run ends only when stopped (SIGINT/SIGTERM): the launcher's soak run.
  bool endless = false;
  /// If set: the ground truth at every frame captured during the mission, CSV with the columns
  /// of run_logs::kFrameTruthHeader (t = mission time), to compare estimates with.
  std::filesystem::path frame_truth;
};

/// The simulator's adapter to the outside: a wall-clock loop that keeps the core's simulator
/// time in lock-step with wall time (times real_time_factor), serves one pty per robot with
/// poll(), and publishes CameraFrame on DDS.
///
/// Clock: simulator clock t = 0 is the wall-clock instant T0 (CLOCK_REALTIME) at which run()
/// starts; a frame rendered at clock t carries capture_stamp = T0 + t / real_time_factor, the
/// wall time at which the world was in that state.
///
/// Start-up files in run_dir: camera.yaml (SimulatorCore::cameraViewYaml), then ports.yaml,
/// each written atomically; ports.yaml appearing means the ports are open.
class SimulatorNode {
 public:
  /// Creates the participant and the CameraFrame writer and opens the ports
  /// (<run_dir>/robot_<id>.tty), writing <run_dir>/ports.yaml.
  /// @throws dds::DdsError, std::system_error
  SimulatorNode(SimulatorCore& core, const SimulatorConfig& config,
                const dds::ParticipantConfig& participant, const NodeOptions& options);
  ~SimulatorNode();
  SimulatorNode(const SimulatorNode&) = delete;
  SimulatorNode& operator=(const SimulatorNode&) = delete;

  /// Runs until the core is finished or stop() is called.
  void run();
  /// Async-signal-safe.
  void stop() { stop_requested_.store(true); }

  /// Port symlinks, in link order.
  [[nodiscard]] std::vector<std::filesystem::path> portPaths() const;

 private:
  struct Dds;

  void serviceLinks();
  void publishFrame();
  void onGoal(int robot_id, double x, double y);
  void applyGoalChanges();

  SimulatorCore& core_;
  SimulatorConfig config_;
  NodeOptions options_;
  std::unique_ptr<Dds> dds_;
  std::vector<PtyPort> ports_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> all_goals_received_{false};
  std::mutex goals_mutex_;
  std::set<int> goals_received_;  // guarded by goals_mutex_
  std::set<int> goals_expected_;
  std::map<int, Eigen::Vector2d> goal_changes_;  // guarded by goals_mutex_; applied by run()
  std::ostringstream frame_truth_;
  std::uint64_t frames_published_ = 0;
  std::uint64_t frames_refused_ = 0;
  std::uint64_t bytes_dropped_ = 0;
  std::uint64_t frames_dropped_late_ = 0;  // due while the world was a frame period behind
  double max_lag_ = 0.0;                   // [s] furthest the world fell behind the wall clock
  double paused_ = 0.0;                    // [s] wall time the world stood still, starved
  std::uint64_t pauses_ = 0;
};

}  // namespace hrvo::simulator
