// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hrvo/vision/camera_model.h"
#include "hrvo/vision/tag_renderer.h"

namespace hrvo::vision {

/// One robot as the camera sees it: a disc (a cylinder of the robot's radius and height) with a
/// tag lying face up on its top, centred, its x axis along the heading. Floor frame W, SI units.
struct RobotAppearance {
  int tag_id = 0;          ///< tag36h11 id, in [0, 586]; < 0 draws no tag
  double x = 0.0;          ///< [m] centre
  double y = 0.0;          ///< [m]
  double heading = 0.0;    ///< [rad] counter-clockwise from +x
  double radius = 0.17;    ///< [m] disc radius, > 0
  double height = 0.08;    ///< [m] top of the disc, where the tag lies, >= 0
  double tag_size = 0.15;  ///< [m] edge of the detected (black-bordered) square, > 0; printed 0.1875
};

/// The static part of the scene, painted flat on the floor (z = 0) under the robots. Polygons
/// in the floor frame W [m], vertices in order (either orientation), not repeated at the end.
struct FloorPlan {
  /// The room: the floor beyond its walls is FrameStyle::outside_grey; absent: floor everywhere.
  std::optional<std::vector<Eigen::Vector2d>> arena_W;
  /// Tables, pillars, wall pieces: filled FrameStyle::obstacle_grey.
  std::vector<std::vector<Eigen::Vector2d>> obstacles_W;

  [[nodiscard]] bool empty() const { return !arena_W && obstacles_W.empty(); }
};

/// What the frame looks like.
struct FrameStyle {
  std::uint8_t floor_grey = 150;  ///< [grey] mean floor level
  std::uint8_t outside_grey = 120;  ///< [grey] the floor beyond the arena's walls (FloorPlan)
  std::uint8_t obstacle_grey = 60;  ///< [grey] the obstacles of the FloorPlan
  /// [grey] amplitude of a smooth seeded floor texture (0: uniform floor).
  double floor_texture = 0.0;
  std::uint8_t disc_grey = 70;    ///< [grey] robot bodies (darker than the floor)
  TagStyle tag;
  double blur_sigma = 0.8;   ///< [px] Gaussian blur of the optics, >= 0 (0: none)
  /// Exposure / lighting, > 0: every grey level of the scene (floor, discs, tags) is multiplied by
  /// this after the blur and before the sensor noise (1: as styled; 0.2: a dim lab).
  double gain = 1.0;
  double noise_sigma = 2.0;  ///< [grey] sensor noise std-dev, >= 0 (0: none)
  std::uint64_t seed = 1;    ///< seeds the floor texture and the noise bank
};

/// Renders simulated camera frames: floor (with the floor plan's walls and obstacles), robot discs,
/// their tags (anti-aliased), then blur, the exposure gain and sensor noise. The noise comes from a
/// bank of Gaussian samples generated once (seeded), read at a random offset per frame, so a frame
/// costs no random number generation. Deterministic for a given seed and sequence of calls.
///
/// Only what the robots cover is drawn and blurred per frame: the floor and the blurred floor
/// are made once, the robots drawn into a copy of the floor (the previous frame's robots wiped
/// from it first), and the blur is recomputed only near them. The result is blurring the whole
/// frame (a pixel's blur reads only pixels within blurKernelSize() / 2), to 1 grey level: OpenCV
/// rounds a sub-image's blur differently at some pixels.
class FrameRenderer {
 public:
  /// The floor plan is painted once, anti-aliased; a polygon with a vertex the camera cannot
  /// project (behind it) is left out.
  FrameRenderer(const CameraModel& camera, const FrameStyle& style = {},
                const FloorPlan& plan = {});

  /// Renders into `frame` (made camera.height() x camera.width() CV_8UC1 if it is not).
  /// Robots are drawn in the given order (later ones on top). Aborts for a tag id out of range.
  void render(std::span<const RobotAppearance> robots, cv::Mat& frame);

  [[nodiscard]] const CameraModel& camera() const { return camera_; }
  [[nodiscard]] const FrameStyle& style() const { return style_; }
  [[nodiscard]] const TagRenderer& tagRenderer() const { return tags_; }
  /// [px] side of the Gaussian kernel of the blur (odd; 0 without blur).
  [[nodiscard]] int blurKernelSize() const { return blur_kernel_; }

 private:
  // Returns the pixels it may have changed (inside the frame; empty if none).
  cv::Rect drawDisc(const RobotAppearance& robot, cv::Mat& frame) const;
  void addNoise(cv::Mat& frame);
  // Paints the floor plan into floor_.
  void paintPlan(const FloorPlan& plan);
  // Blurs `area` of `source` into the same area of `target` (as blurring the whole image).
  void blur(const cv::Mat& source, cv::Mat& target, const cv::Rect& area) const;

  CameraModel camera_;
  FrameStyle style_;
  TagRenderer tags_;
  int blur_kernel_ = 0;
  cv::Mat floor_;
  cv::Mat blurred_floor_;        // floor_ blurred once (empty without blur)
  cv::Mat canvas_;               // floor_ with the last frame's robots drawn in
  std::vector<cv::Rect> drawn_;  // where canvas_ differs from floor_
  std::vector<std::int8_t> noise_bank_;
  std::uint64_t noise_state_;
};

}  // namespace hrvo::vision
