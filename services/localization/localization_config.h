// SPDX-License-Identifier: Apache-2.0
#pragma once

// Strict loading of the localization YAML (schema in README.md).

#include <filesystem>
#include <string>

#include "hrvo/base/stamp_window.h"
#include "hrvo/dds/participant_config.h"
#include "localization_core.h"

namespace hrvo::config {
class YamlMap;
}  // namespace hrvo::config

namespace hrvo::localization {

/// Where frames come from.
enum class SourceKind {
  kDds,     ///< the CameraFrame topic (the simulator or a camera driver)
  kCamera,  ///< a camera through OpenCV VideoCapture (V4L2 index or device path)
  kFile,    ///< a video file or an image sequence (OpenCV pattern, e.g. frame_%04d.png)
};

struct SourceConfig {
  SourceKind kind = SourceKind::kDds;
  int camera_id = 0;            ///< dds: the CameraFrame.camera_id taken (others are dropped)
  std::string device = "0";     ///< camera: V4L2 index ("0") or path ("/dev/video2")
  std::filesystem::path path;   ///< file: video or image-sequence pattern (relative: to the YAML)
  double frame_rate = 15.0;     ///< [Hz] camera: requested rate; file: replay rate
  /// dds: a CameraFrame stamped further ahead of this machine's clock, or older, is dropped.
  StampWindow accepted_stamps{0.25, 1.0};
};

/// Everything hrvo-localization reads from its YAML.
struct LocalizationSettings {
  LocalizationConfig core;
  dds::ParticipantConfig dds;
  SourceConfig source;
  double health_period = 1.0;          ///< [s]
  std::string instance = "localization";  ///< Health.instance
};

/// Reads the whole file strictly. @throws config::ConfigError or dds::DdsConfigError, one line
/// naming file, key and value.
LocalizationSettings loadLocalizationSettings(const std::filesystem::path& file);
/// The same for YAML text; `origin` names it in messages; relative paths: the working directory.
LocalizationSettings parseLocalizationSettings(const std::string& text, const std::string& origin);

/// The `camera` mapping: width, height, intrinsics, distortion and, when `with_pose`, the pose
/// (`position` plus `yaw` looking straight down, as the simulator's camera, or `orientation`
/// [w, x, y, z] of R_FloorCamera). Does not call finish(). @throws config::ConfigError
CameraConfig parseCameraConfig(const config::YamlMap& camera, bool with_pose);

}  // namespace hrvo::localization
