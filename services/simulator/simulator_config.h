// SPDX-License-Identifier: Apache-2.0
#pragma once

// The simulator's YAML settings, read strictly with hrvo::config::YamlMap (schema in README.md).
// The scenario itself (robots, goals, max_time) stays in the hrvo::config scenario file that
// this file names.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/participant_config.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/oi/packets.h"
#include "hrvo/vision/camera_model.h"

namespace hrvo::simulator {

/// Highest tag36h11 id (the family has 587 codes).
inline constexpr int kMaxTagId = 586;

/// The simulated camera. Absent pose or intrinsics: an overhead camera `mount_height` above the
/// centre of the bounding box of all starts and goals, its view covering the box plus `margin`.
struct CameraConfig {
  int id = 0;                     ///< CameraFrame.camera_id, >= 0
  double frame_rate = 15.0;       ///< [Hz] in (0, 100]
  int width = 1024;               ///< [px] in [64, 4096]
  int height = 768;               ///< [px] in [64, 4096]
  std::optional<Eigen::Vector3d> position;        ///< [m] in W; z > 0
  double yaw = 0.0;               ///< [rad] rotation of the image about the vertical
  double mount_height = 3.5;      ///< [m] for the default pose, > 0
  double margin = 0.5;            ///< [m] around the starts/goals for the default view, >= 0
  std::optional<vision::Intrinsics> intrinsics;   ///< absent: cover the box
  vision::Distortion distortion;
  double noise_sigma = 2.0;       ///< [grey] >= 0
  double blur_sigma = 0.8;        ///< [px] >= 0
  int supersampling = 4;          ///< [1, 16]
  std::uint64_t seed = 1;
  int floor_grey = 150;           ///< [grey] 0..255
  double floor_texture = 0.0;     ///< [grey] >= 0
  int disc_grey = 70;             ///< [grey] 0..255
};

/// [bytes] One CameraFrame of `camera` on the wire: its mono8 image and room for the header.
inline std::uint64_t cameraFrameBytes(const CameraConfig& camera) {
  constexpr std::uint64_t kHeaderBytes = 4096;
  return static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height) +
         kHeaderBytes;
}

/// How robots look: a cylinder with a tag on top.
struct AppearanceConfig {
  double robot_height = 0.08;  ///< [m] top of the robot, where the tag lies, >= 0
  double tag_size = 0.15;      ///< [m] edge of the tag's detected square, (0, 2 * radius)
  /// Robot id -> tag36h11 id; robots not listed use their id (which must then be in
  /// [0, kMaxTagId]).
  std::map<int, int> tag_ids;
};

/// The emulated serial links.
struct LinkConfig {
  double latency = 0.05;           ///< [s] each direction, in [0, 5]
  oi::Model model = oi::Model::kCreate1;
  oi::OiModeEncoding mode_encoding = oi::OiModeEncoding::kSpec;
  double command_timeout = 0.25;   ///< [s] partial commands dropped after this; 0: never
};

/// A fault injected for tests.
struct FaultSpec {
  enum class Kind { kLinkDrop, kCameraStall, kLatency, kWheelDrop, kTagHidden };
  Kind kind = Kind::kLinkDrop;
  /// link_drop, latency, wheel_drop: the robot; tag_hidden: the robot or moving obstacle whose
  /// tag the camera does not see (covered: a person's arm, glare), while the body still shows and
  /// the robot goes on as it was commanded; camera_stall: unused
  int robot_id = -1;
  double start = 0.0;     ///< [s] simulator time, >= 0
  double duration = 0.0;  ///< [s] > 0
  double latency = 0.0;   ///< [s] latency fault only: the latency while it lasts
};

struct SimulatorConfig {
  std::filesystem::path scenario;   ///< scenario file (relative paths: to the config file)
  std::filesystem::path run_dir = "hrvo-sim-run";  ///< robot_<id>.tty links and ports.yaml
  std::filesystem::path trace;      ///< empty: no trace
  std::filesystem::path metrics;    ///< empty: no metrics file
  double physics_step = 0.005;      ///< [s] in (0, 0.05]
  double real_time_factor = 1.0;    ///< sim seconds per wall second, in (0, 100]
  double trace_period = 0.0;        ///< [s] >= 0; 0: the scenario's time_step
  std::optional<dds::ParticipantConfig> dds;  ///< absent: profiles file given by the build
  CameraConfig camera;
  AppearanceConfig appearance;
  LinkConfig link;
  std::vector<FaultSpec> faults;
};

/// Loads `file` strictly (unknown keys, wrong types, out-of-range values are errors). Relative
/// paths in it (scenario, run_dir, outputs, dds.profiles_file, dds.security.dir) are taken
/// relative to the file. An empty file means every default (the scenario then comes from the
/// command line).
/// @throws config::ConfigError, one line: "<file>: <key>: <problem> (got '<value>')", e.g.
/// "sim.yaml: camera.frame_rate: must be in (0, 100] (got '0')"; also "<file>: cannot open
/// file" and "<file>: line <n>, column <m>: YAML syntax error: <message>".
SimulatorConfig loadSimulatorConfig(const std::filesystem::path& file);

/// Same for YAML text; `origin` names it in messages; relative paths are taken from `base_dir`.
/// @throws config::ConfigError
SimulatorConfig parseSimulatorConfig(const std::string& yaml_text, const std::string& origin,
                                     const std::filesystem::path& base_dir = {});

/// The forms parseFault() takes, for messages.
inline constexpr const char* kFaultSyntax =
    "link_drop:ROBOT:START:DURATION, camera_stall:START:DURATION, "
    "latency:ROBOT:START:DURATION:LATENCY, wheel_drop:ROBOT:START:DURATION or "
    "tag_hidden:ROBOT:START:DURATION";

/// A fault from the command line: "link_drop:ROBOT:START:DURATION",
/// "camera_stall:START:DURATION", "latency:ROBOT:START:DURATION:LATENCY",
/// "wheel_drop:ROBOT:START:DURATION" or "tag_hidden:ROBOT:START:DURATION" (kFaultSyntax). Times in
/// seconds (mission time). nullopt if malformed.
std::optional<FaultSpec> parseFault(const std::string& text);

}  // namespace hrvo::simulator
