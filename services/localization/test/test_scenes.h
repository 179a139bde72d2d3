// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scenes of known ground truth for the localization tests and the benchmark: the simulator's
// default four-corners camera, robots on a grid, rendered with hrvo::vision::FrameRenderer.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "hrvo/kinematics/differential_drive.h"
#include "hrvo/vision/frame_renderer.h"
#include "localization_core.h"

namespace hrvo::localization::test {

/// The capture time `t` [s] after a test epoch (the core takes stamps at the epoch as unset).
inline WallTime at(double t) { return wallTimeAt(1000.0 + t); }

/// The q-quantile of `values` by nearest rank (q in [0, 1]); nothing for no values.
inline std::optional<double> quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const auto index =
      static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  return values[std::min(index, values.size() - 1)];
}

/// The simulator's default camera for four_corners: the box [-2.17, 2.17]^2 from 3.5 m.
inline vision::CameraModel simulatorCamera() {
  return vision::CameraModel::overhead(1024, 768, Eigen::Vector2d(-2.17, -2.17),
                                       Eigen::Vector2d(2.17, 2.17), 3.5);
}

inline CameraConfig cameraConfigOf(const vision::CameraModel& camera) {
  CameraConfig config;
  config.width = camera.width();
  config.height = camera.height();
  config.intrinsics = camera.intrinsics();
  config.distortion = camera.distortion();
  config.X_FloorCamera = camera.X_FloorCamera();
  return config;
}

/// A config that knows tag ids `first`, `first` + 1, ... (robot id = tag id).
inline LocalizationConfig configWithTags(int count, int first = 0) {
  LocalizationConfig config;
  config.camera = cameraConfigOf(simulatorCamera());
  for (int i = 0; i < count; ++i) {
    TagSpec tag;
    tag.tag_id = first + i;
    tag.robot_id = first + i;
    config.tags.push_back(tag);
  }
  return config;
}

/// `count` robots (tag id = index) on a grid filling the view, with seeded jitter and headings.
/// count <= 64: pitch ~0.55 m; more: discs shrink (tags stay 0.15 m) to fit up to 200.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a count, then a seed, in every scene here.
inline std::vector<vision::RobotAppearance> gridScene(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int columns = count <= 4 ? 2 : count <= 16 ? 4 : count <= 64 ? 8 : 20;
  const int rows = (count + columns - 1) / columns;
  const double width = count <= 64 ? 4.0 : 5.5;
  const double height = count <= 64 ? 3.6 : 4.0;
  // Many tags: headings within +-0.3 rad so that neighbouring printed squares never overlap.
  const double heading_range = count <= 64 ? std::numbers::pi : 0.3;
  const double pitch_x = width / columns;
  const double pitch_y = height / rows;
  const double radius = std::min(0.17, 0.45 * std::min(pitch_x, pitch_y));
  const double jitter = std::max(0.0, 0.5 * std::min(pitch_x, pitch_y) - radius - 0.01);
  std::vector<vision::RobotAppearance> robots;
  for (int i = 0; i < count; ++i) {
    const int column = i % columns;
    const int row = i / columns;
    vision::RobotAppearance robot;
    robot.tag_id = i;
    robot.x = -0.5 * width + pitch_x * (0.5 + column) + jitter * unit(rng);
    robot.y = -0.5 * height + pitch_y * (0.5 + row) + jitter * unit(rng);
    robot.heading = heading_range * unit(rng);
    robot.radius = radius;
    robot.height = 0.08;
    robot.tag_size = 0.15;
    robots.push_back(robot);
  }
  return robots;
}

inline FrameView viewOf(const cv::Mat& image) {
  FrameView view;
  view.data = image.data;
  view.width = image.cols;
  view.height = image.rows;
  view.step = image.step[0];
  view.size = view.step * static_cast<std::size_t>(image.rows);
  return view;
}

inline double angleError(double a, double b) { return std::abs(kinematics::wrapAngle(a - b)); }

}  // namespace hrvo::localization::test
