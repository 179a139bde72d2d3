// SPDX-License-Identifier: Apache-2.0
#pragma once

// Rendered frames at reduced exposure (FrameStyle::gain) and sensor noise, and what the
// localization's margin rule keeps of them: the recall on true tags, and false accepts on frames
// of texture, tagless robots, tags whose bits are washed out and tags whose bits are random
// texture. Shared by localization_core_test (LocalizationLight.*) and localization_light_bench.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "hrvo/vision/frame_renderer.h"
#include "localization_core.h"
#include "test_scenes.h"

namespace hrvo::localization::test {

/// The rule before the relative margin: a fixed decision margin of 30 grey, nothing relative.
inline DetectionRules fixedMarginRules() {
  DetectionRules rules;
  rules.min_decision_margin = 30.0;
  rules.min_relative_margin = 0.0;
  return rules;
}

/// A config of the simulator's camera knowing every tag36h11 id (robot id = tag id), so that a
/// misdecoded tag is a false accept rather than an unknown id dropped for free; the whole image
/// detected every frame.
inline LocalizationConfig everyIdConfig(const DetectionRules& rules,
                                        const vision::CameraModel& camera = simulatorCamera()) {
  LocalizationConfig config = configWithTags(587);
  config.camera = cameraConfigOf(camera);
  config.rules = rules;
  config.scan.windows = false;
  return config;
}

/// What a margin rule kept of some frames.
struct LightTally {
  int tags = 0;            ///< true tags in the frames
  int detected = 0;        ///< of those, found by the detector (with their id), whatever the rule
  int accepted = 0;        ///< of those, used: the rule passed and the pose is the true one
  int refused_margin = 0;  ///< of those detected, refused by the margin rule (judgeMargin)
  int false_accepts = 0;   ///< used detections of an id not in the frame, or away from its tag
  int refused_fakes = 0;   ///< detections of washed-out or textured tags that were refused
  int detected_fakes = 0;  ///< detections of washed-out or textured tags (any verdict)
  std::vector<double> margins;      ///< [grey] of the true tags detected
  std::vector<double> ratios;       ///< margin / contrast of the true tags detected and measured
  std::vector<double> fake_ratios;  ///< margin / contrast of the fake tags detected

  void add(const LightTally& other) {
    tags += other.tags;
    detected += other.detected;
    accepted += other.accepted;
    refused_margin += other.refused_margin;
    false_accepts += other.false_accepts;
    refused_fakes += other.refused_fakes;
    detected_fakes += other.detected_fakes;
    margins.insert(margins.end(), other.margins.begin(), other.margins.end());
    ratios.insert(ratios.end(), other.ratios.begin(), other.ratios.end());
    fake_ratios.insert(fake_ratios.end(), other.fake_ratios.begin(), other.fake_ratios.end());
  }
  [[nodiscard]] double recall() const { return tags == 0 ? 0.0 : double(accepted) / tags; }
};

/// How a frame is exposed and how sharp it is.
struct LightCase {
  double gain = 1.0;         ///< FrameStyle::gain
  double noise_sigma = 2.0;  ///< [grey]
  double blur_sigma = 0.8;   ///< [px] the lab's optics
};

/// The lab's look (a lightly textured floor) in `light`.
inline vision::FrameStyle lightStyle(const LightCase& light, std::uint64_t seed) {
  vision::FrameStyle style;
  style.gain = light.gain;
  style.noise_sigma = light.noise_sigma;
  style.blur_sigma = light.blur_sigma;
  style.floor_texture = 10.0;
  style.seed = seed;
  return style;
}

/// Judges the sightings of one frame against the robots in it (tag id = index in `robots` for
/// true tags; `fake` marks the robots whose tag was washed out or textured).
inline LightTally tallyFrame(const FrameResult& result,
                             const std::vector<vision::RobotAppearance>& robots,
                             const std::vector<bool>& fake) {
  constexpr double kAtItsPlace = 0.02;  // [m] a used detection farther from its tag is false
  LightTally tally;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].tag_id >= 0 && !fake[i]) ++tally.tags;
  }
  for (const TagSighting& s : result.sightings) {
    const auto truth = std::find_if(robots.begin(), robots.end(),
                                    [&](const auto& robot) { return robot.tag_id == s.tag_id; });
    const bool present = truth != robots.end();
    const bool is_fake = present && fake[static_cast<std::size_t>(truth - robots.begin())];
    const double ratio = s.contrast ? s.decision_margin / s.contrast->contrast() : -1.0;
    if (is_fake) {
      ++tally.detected_fakes;
      if (s.contrast) tally.fake_ratios.push_back(ratio);
      if (s.used) {
        ++tally.false_accepts;
      } else {
        ++tally.refused_fakes;
      }
      continue;
    }
    if (present) {
      ++tally.detected;
      if (s.verdict != MarginVerdict::kAccepted) ++tally.refused_margin;
      tally.margins.push_back(s.decision_margin);
      if (s.contrast) tally.ratios.push_back(ratio);
    }
    if (!s.used) continue;
    const bool at_place = present && s.pose &&
                          (s.pose->p_W - Eigen::Vector2d(truth->x, truth->y)).norm() < kAtItsPlace;
    if (at_place) {
      ++tally.accepted;
    } else {
      ++tally.false_accepts;
    }
  }
  return tally;
}

/// The 16 robots of the test grid (seeded poses), spread `spread` times as far apart (a camera
/// that sees a wider floor: smaller tags).
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a seed, then a scale factor.
inline std::vector<vision::RobotAppearance> lightScene(std::uint32_t seed, double spread) {
  auto robots = gridScene(16, seed);
  for (auto& robot : robots) {
    robot.x *= spread;
    robot.y *= spread;
  }
  return robots;
}

/// `frames` frames of 16 robots on the test grid (fresh seeded poses each frame, spread by
/// `spread`) in `light`, through `core` (processFrame: detection, contrast, margin rule, floor
/// pose). `time` [s] is the capture time of the previous frame; advanced past lost_after per
/// frame, so every frame starts fresh tracks.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a count, then a seed, as gridScene.
inline LightTally tallyTrueTags(LocalizationCore& core, const LightCase& light, int frames,
                                std::uint32_t seed, double& time, double spread = 1.0) {
  vision::FrameRenderer renderer(core.camera(), lightStyle(light, seed));
  LightTally tally;
  cv::Mat frame;
  for (int k = 0; k < frames; ++k) {
    const auto robots = lightScene(seed * 1000 + static_cast<std::uint32_t>(k), spread);
    renderer.render(robots, frame);
    time += 1.0;
    tally.add(tallyFrame(core.processFrame(viewOf(frame), at(time)), robots,
                         std::vector<bool>(robots.size(), false)));
  }
  return tally;
}

/// Repaints the data cells (inside the black border) of a robot's tag in a rendered frame:
/// `paint(col, row, grey)` gives the new grey level of a pixel of cell (col, row) of the tag's
/// totalWidth grid that was `grey`. The camera must have no lens distortion (one homography).
template <typename Paint>
void repaintDataCells(const vision::CameraModel& camera, const vision::RobotAppearance& robot,
                      int total_width, int width_at_border, cv::Mat& frame, Paint paint) {
  const double cell = robot.tag_size / width_at_border;  // [m]
  const Eigen::Isometry3d X_FloorTag =
      vision::TagRenderer::poseOnRobot(robot.x, robot.y, robot.heading, robot.height);
  // Pixel ~ H [col row 1] for cell-grid coordinates (col right, row down from the top-left).
  const auto pixel_of = [&](double col, double row) {
    const double x = (col - 0.5 * total_width) * cell;
    const double y = (0.5 * total_width - row) * cell;
    return *camera.project(X_FloorTag * Eigen::Vector3d(x, y, 0.0));
  };
  // The homography pixel ~ H [col row 1] from the corners of the grid (direct linear transform).
  const double t = total_width;
  const std::array<Eigen::Vector2d, 4> grid{Eigen::Vector2d(0, 0), Eigen::Vector2d(t, 0),
                                            Eigen::Vector2d(t, t), Eigen::Vector2d(0, t)};
  Eigen::Matrix<double, 8, 8> A;
  Eigen::Matrix<double, 8, 1> b;
  for (Eigen::Index i = 0; i < 4; ++i) {
    const Eigen::Vector2d& g = grid[static_cast<std::size_t>(i)];
    const Eigen::Vector2d p = pixel_of(g.x(), g.y());
    A.row(2 * i) << g.x(), g.y(), 1, 0, 0, 0, -p.x() * g.x(), -p.x() * g.y();
    A.row(2 * i + 1) << 0, 0, 0, g.x(), g.y(), 1, -p.y() * g.x(), -p.y() * g.y();
    b(2 * i) = p.x();
    b(2 * i + 1) = p.y();
  }
  const Eigen::Matrix<double, 8, 1> h = A.fullPivLu().solve(b);
  Eigen::Matrix3d H;
  H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  const Eigen::Matrix3d H_inv = H.inverse();
  const int first = (total_width - width_at_border) / 2 + 1;  // first data cell
  const int last = total_width - first - 1;
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (const double c : {double(first), double(last + 1)}) {
    for (const double r : {double(first), double(last + 1)}) {
      const Eigen::Vector2d p = pixel_of(c, r);
      u_min = std::min(u_min, p.x());
      u_max = std::max(u_max, p.x());
      v_min = std::min(v_min, p.y());
      v_max = std::max(v_max, p.y());
    }
  }
  for (int v = std::max(0, int(v_min) - 1); v <= std::min(frame.rows - 1, int(v_max) + 1); ++v) {
    for (int u = std::max(0, int(u_min) - 1); u <= std::min(frame.cols - 1, int(u_max) + 1); ++u) {
      const Eigen::Vector2d g = (H_inv * Eigen::Vector3d(u, v, 1.0)).hnormalized();
      const int col = static_cast<int>(std::floor(g.x()));
      const int row = static_cast<int>(std::floor(g.y()));
      if (col < first || col > last || row < first || row > last) continue;
      auto& grey = frame.at<std::uint8_t>(v, u);
      grey = cv::saturate_cast<std::uint8_t>(paint(col, row, grey));
    }
  }
}

/// Frames that must give no accepted detection, `frames` each of three kinds in `light`: (1) a
/// strongly textured floor with tagless robots; (2) the 16 tags with their data bits washed out to
/// `fade` of their contrast (a faded print, glare: the border sharp, the bits near the threshold);
/// (3) the 16 tags with their data cells random grey levels between black and white (a texture
/// patch inside a tag-like border). Rendered at full exposure without noise, then repainted, then
/// scaled by the gain and given seeded Gaussian noise, as the renderer does.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a fraction, then tallyTrueTags' order.
inline LightTally tallyFakes(LocalizationCore& core, const LightCase& light, double fade,
                             int frames, std::uint32_t seed, double& time, double spread = 1.0) {
  const vision::CameraModel& camera = core.camera();
  vision::FrameStyle clean = lightStyle({1.0, 0.0, light.blur_sigma}, seed);
  const vision::TagStyle& tag_style = clean.tag;
  const double mid = 0.5 * (tag_style.black + tag_style.white);
  vision::FrameRenderer renderer(camera, clean);
  vision::FrameStyle textured_style = clean;
  textured_style.floor_texture = 60.0;
  vision::FrameRenderer textured(camera, textured_style);
  const int total = renderer.tagRenderer().totalWidth();
  const int border = renderer.tagRenderer().widthAtBorder();
  std::mt19937 rng(seed);
  cv::RNG noise(seed);
  LightTally tally;
  cv::Mat frame;
  cv::Mat grain(camera.height(), camera.width(), CV_32FC1);
  for (int k = 0; k < frames; ++k) {
    for (int kind = 0; kind < 3; ++kind) {
      auto robots = lightScene(seed * 1000 + static_cast<std::uint32_t>(k), spread);
      std::vector<bool> fake(robots.size(), kind != 0);
      if (kind == 0) {
        for (auto& robot : robots) robot.tag_id = -1;
        textured.render(robots, frame);
      } else {
        renderer.render(robots, frame);
        for (const auto& robot : robots) {
          std::uniform_real_distribution<double> grey(tag_style.black, tag_style.white);
          std::vector<double> cells(static_cast<std::size_t>(total * total));
          for (double& c : cells) c = grey(rng);
          repaintDataCells(camera, robot, total, border, frame, [&](int col, int row, double g) {
            return kind == 1
                       ? mid + fade * (g - mid)
                       : cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(total) +
                               static_cast<std::size_t>(col)];
          });
        }
      }
      frame.convertTo(frame, CV_8U, light.gain);
      if (light.noise_sigma > 0.0) {
        noise.fill(grain, cv::RNG::NORMAL, 0.0, light.noise_sigma);
        cv::Mat exposed;
        frame.convertTo(exposed, CV_32F);
        exposed += grain;
        exposed.convertTo(frame, CV_8U);
      }
      time += 1.0;
      tally.add(tallyFrame(core.processFrame(viewOf(frame), at(time)), robots, fake));
    }
  }
  return tally;
}

}  // namespace hrvo::localization::test
