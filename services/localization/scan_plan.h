// SPDX-License-Identifier: Apache-2.0
#pragma once

// Where in a frame the tag detector looks. Detecting the whole of a large frame costs in
// proportion to its pixels (2048x1536: ~4 ms for 4 tags on this machine); once the robots are
// tracked, each tag is looked for in a window around its predicted position, and the rest of the
// image is swept one band per frame so that tags not tracked yet are still found.

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include <span>
#include <vector>

#include "hrvo/vision/camera_model.h"
#include "hrvo/vision/tag_detector.h"

namespace hrvo::localization {

struct ScanConfig {
  /// false: every frame is detected whole.
  bool windows = true;
  /// The image is swept in this many horizontal bands, one per windowed frame (at 15 Hz, 8
  /// bands find a new tag within 0.53 s); >= 1.
  int bands = 8;
  /// [m] a window reaches this far beyond the tag around its predicted position; > 0.
  double window_margin = 0.08;
};

/// A tag the detector should find near a predicted floor position.
struct PredictedTag {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m] predicted tag centre
  double height = 0.0;                            ///< [m] of the tag plane above the floor
  /// [m] edge of the whole printed square, white ring included (TagFamily::totalWidth cells)
  double outer_size = 0.1875;
};

/// The lab's tags as the bands must allow for them.
struct TagExtent {
  double outer_size = 0.0;  ///< [m] the largest whole printed square (white ring included), edge
  double height = 0.0;      ///< [m] the highest tag plane above the floor
};

/// Pure geometry: image areas from predictions. Not thread-safe (it counts bands).
class ScanPlanner {
 public:
  /// `tags`: the largest printed square and the highest tag plane of the lab, for the overlap of
  /// the bands. Areas start on multiples of `alignment` [px] (see alignmentFor()).
  ScanPlanner(const vision::CameraModel& camera, const ScanConfig& config, const TagExtent& tags,
              int alignment = 1);

  /// The alignment that makes libapriltag decimate and threshold an area as it does the whole
  /// image (its threshold tiles are 4 decimated pixels): then a tag's corners come out the
  /// same, not 0.1-0.2 px apart.
  static int alignmentFor(const vision::TagDetectorParams& detector);

  /// The whole image.
  [[nodiscard]] cv::Rect wholeImage() const { return {0, 0, width_, height_}; }

  /// A window around each predicted tag (inside the image), then the next band; areas that
  /// overlap merged into their bounding box, and the whole image instead when they would cover
  /// more than half of it (fewer, larger detector calls are cheaper). A tag that projects
  /// nowhere (behind the camera) gets the whole image too.
  std::vector<cv::Rect> plan(std::span<const PredictedTag> tags);

  /// [px] rows shared by neighbouring bands: the tallest a tag's printed square can be in the
  /// image, so that every tag lies whole inside some band.
  [[nodiscard]] int bandOverlap() const { return band_overlap_; }

  /// Band k of the sweep (k in [0, bands)).
  [[nodiscard]] cv::Rect band(int k) const;

 private:
  [[nodiscard]] std::vector<cv::Rect> merged(std::vector<cv::Rect> areas) const;

  vision::CameraModel camera_;
  ScanConfig config_;
  int width_;
  int height_;
  int alignment_;
  int band_overlap_ = 0;
  int next_band_ = 0;
};

/// Detections in areas of `image` (their pixels in the whole image's coordinates); a tag found
/// whole in two overlapping areas counts once (the one with the larger decision margin).
/// Sorted by id.
std::vector<vision::TagDetection> detectInAreas(vision::TagDetector& detector, const cv::Mat& image,
                                                std::span<const cv::Rect> areas);

}  // namespace hrvo::localization
