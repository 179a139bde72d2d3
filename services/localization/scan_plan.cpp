// SPDX-License-Identifier: Apache-2.0
#include "scan_plan.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace hrvo::localization {
namespace {

// [px] added around every window: the detector needs the tag's white ring and some floor.
constexpr int kWindowPadding = 4;

// The pixel bounding box of the horizontal square of half-edge `half` [m] centred at `centre`,
// nullopt if a corner does not project.
std::optional<cv::Rect> boxOf(const vision::CameraModel& camera, const Eigen::Vector3d& centre,
                              double half) {
  double u_min = 1e300, u_max = -1e300, v_min = 1e300, v_max = -1e300;
  for (const double dx : {-half, half}) {
    for (const double dy : {-half, half}) {
      const auto pixel = camera.project(centre + Eigen::Vector3d(dx, dy, 0.0));
      if (!pixel || !pixel->allFinite()) return std::nullopt;
      u_min = std::min(u_min, pixel->x());
      u_max = std::max(u_max, pixel->x());
      v_min = std::min(v_min, pixel->y());
      v_max = std::max(v_max, pixel->y());
    }
  }
  // Far outside the image a box is only clipped away; keep the numbers in int range.
  const auto clamp_pixel = [](double value) { return std::clamp(value, -1e6, 1e6); };
  return cv::Rect(cv::Point(static_cast<int>(std::floor(clamp_pixel(u_min))),
                            static_cast<int>(std::floor(clamp_pixel(v_min)))),
                  cv::Point(static_cast<int>(std::ceil(clamp_pixel(u_max))) + 1,
                            static_cast<int>(std::ceil(clamp_pixel(v_max))) + 1));
}

}  // namespace

int ScanPlanner::alignmentFor(const vision::TagDetectorParams& detector) {
  constexpr int kThresholdTile = 4;  // libapriltag's tilesz
  return kThresholdTile * static_cast<int>(std::ceil(detector.quad_decimate));
}

ScanPlanner::ScanPlanner(const vision::CameraModel& camera, const ScanConfig& config,
                         const TagExtent& tags, int alignment)
    : camera_(camera),
      config_(config),
      width_(camera.width()),
      height_(camera.height()),
      alignment_(std::max(alignment, 1)) {
  config_.bands = std::max(config_.bands, 1);
  // The tallest a tag can appear: its square turned 45 degrees (the diagonal), at the image's
  // corners and centre (where a tilted or wide-angle camera shows the floor largest).
  const double diagonal = tags.outer_size * std::sqrt(2.0);
  double tallest = 0.0;
  for (const double u : {0.0, 0.5, 1.0}) {
    for (const double v : {0.0, 0.5, 1.0}) {
      const auto point =
          camera_.floorPoint(Eigen::Vector2d(u * (width_ - 1), v * (height_ - 1)), tags.height);
      if (!point) continue;
      if (const auto box = boxOf(camera_, *point, 0.5 * diagonal)) {
        tallest = std::max(tallest, static_cast<double>(box->height));
      }
    }
  }
  band_overlap_ = static_cast<int>(std::ceil(tallest)) + 2 * kWindowPadding;
}

cv::Rect ScanPlanner::band(int k) const {
  const int top = k * height_ / config_.bands / alignment_ * alignment_;
  const int bottom = (k + 1) * height_ / config_.bands + band_overlap_;
  return cv::Rect(0, top, width_, std::min(bottom, height_) - top);
}

std::vector<cv::Rect> ScanPlanner::plan(std::span<const PredictedTag> tags) {
  std::vector<cv::Rect> areas;
  areas.reserve(tags.size() + 1);
  const cv::Rect image = wholeImage();
  for (const PredictedTag& tag : tags) {
    // The printed square may be turned any way: its half-diagonal, plus the margin for the
    // prediction's error.
    const double half = 0.5 * std::sqrt(2.0) * tag.outer_size + config_.window_margin;
    const auto box = boxOf(camera_, Eigen::Vector3d(tag.p_W.x(), tag.p_W.y(), tag.height), half);
    if (!box) return {image};
    cv::Point top_left = box->tl() - cv::Point(kWindowPadding, kWindowPadding);
    top_left.x = std::max(top_left.x, 0) / alignment_ * alignment_;
    top_left.y = std::max(top_left.y, 0) / alignment_ * alignment_;
    const cv::Rect padded(top_left, box->br() + cv::Point(kWindowPadding, kWindowPadding));
    const cv::Rect inside = padded & image;
    if (!inside.empty()) areas.push_back(inside);
  }
  areas.push_back(band(next_band_));
  next_band_ = (next_band_ + 1) % config_.bands;
  return merged(std::move(areas));
}

std::vector<cv::Rect> ScanPlanner::merged(std::vector<cv::Rect> areas) const {
  // Each detector call has a fixed cost: areas that overlap are detected as their bounding box
  // (which stays aligned), and when the areas would cover much of the image it is cheaper to
  // detect it whole.
  constexpr double kWholeImageShare = 0.5;
  for (bool merging = true; merging;) {
    merging = false;
    for (std::size_t i = 0; i < areas.size() && !merging; ++i) {
      for (std::size_t j = i + 1; j < areas.size(); ++j) {
        if ((areas[i] & areas[j]).empty()) continue;
        areas[i] |= areas[j];
        areas.erase(areas.begin() + static_cast<std::ptrdiff_t>(j));
        merging = true;
        break;
      }
    }
  }
  double covered = 0.0;
  for (const cv::Rect& area : areas) covered += area.area();
  if (covered > kWholeImageShare * width_ * height_) return {wholeImage()};
  return areas;
}

std::vector<vision::TagDetection> detectInAreas(vision::TagDetector& detector, const cv::Mat& image,
                                                std::span<const cv::Rect> areas) {
  // Centres of one tag found in two areas differ by rounding only.
  constexpr double kSameTag = 1.5;  // [px]
  std::vector<vision::TagDetection> all;
  for (const cv::Rect& area : areas) {
    const Eigen::Vector2d offset(area.x, area.y);
    for (vision::TagDetection& detection : detector.detect(image(area))) {
      detection.centre += offset;
      for (Eigen::Vector2d& corner : detection.corners) corner += offset;
      const auto same = std::find_if(all.begin(), all.end(), [&](const vision::TagDetection& d) {
        return d.id == detection.id && (d.centre - detection.centre).norm() < kSameTag;
      });
      if (same == all.end()) {
        all.push_back(detection);
      } else if (detection.decision_margin > same->decision_margin) {
        *same = detection;
      }
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const vision::TagDetection& a, const vision::TagDetection& b) {
                     return a.id < b.id;
                   });
  return all;
}

}  // namespace hrvo::localization
