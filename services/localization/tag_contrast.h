// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the image shows of a detected tag's printed border: the grey level of its black border
// ring and of the white ring around it. Their difference, the tag's own contrast, is what its
// decision margin is judged against (DetectionRules, README "Lighting").

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <optional>
#include <vector>

#include "hrvo/vision/tag_detector.h"
#include "hrvo/vision/tag_family.h"

namespace hrvo::localization {

/// The grey levels of a tag's border rings as seen in one image.
struct TagContrast {
  double dark = 0.0;   ///< [grey] median over the centres of the dark (black border) ring's cells
  double light = 0.0;  ///< [grey] median over the centres of the light (white ring) cells
  int samples = 0;     ///< ring cells inside the image (both rings)

  /// [grey] light - dark: what the image offers to tell a white cell from a black one. A true
  /// tag's decision margin is about half of it or more (README "Lighting").
  [[nodiscard]] double contrast() const { return light - dark; }
};

/// Measures TagContrast of detections of one family. Cell centres of the two rings that every
/// code of the family shares (for tag36h11: the black border, the outermost ring of the detected
/// 8 x 8 square, and the white ring of the 10 x 10 printed square around it) are mapped into the
/// image through the homography of the detected corners and sampled bilinearly.
class BorderSampler {
 public:
  /// Aborts (programmer error) for a family whose detected square has no ring outside it, or
  /// whose two border rings are not the same in every code or not of two shades.
  explicit BorderSampler(const vision::TagFamily& family);

  /// The contrast of `detection` (corners in OpenCV pixels) in the CV_8UC1 `image`, or nullopt
  /// when the corners are not finite or degenerate, or fewer than a quarter of either ring's
  /// cell centres lie inside the image. Never throws on bad data.
  [[nodiscard]] std::optional<TagContrast> measure(const cv::Mat& image,
                                                   const vision::TagDetection& detection) const;

 private:
  struct Cell {
    Eigen::Vector2d p_T;  // cell centre, in cells, tag frame (x right, y up, origin at centre)
    bool light = false;
  };
  std::vector<Cell> cells_;
  double half_border_ = 4.0;  // [cells] half the edge of the detected square
  int min_dark_ = 0;
  int min_light_ = 0;
};

}  // namespace hrvo::localization
