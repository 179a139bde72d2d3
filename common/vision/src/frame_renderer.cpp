// SPDX-License-Identifier: Apache-2.0
#include "hrvo/vision/frame_renderer.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "hrvo/base/check.h"

namespace hrvo::vision {
namespace {

// Points on each rim of a robot's cylinder; its silhouette is their convex hull.
constexpr int kRimPoints = 48;
// Sub-pixel bits of the polygon vertices given to OpenCV's anti-aliased fill.
constexpr int kShiftBits = 4;
// The noise bank holds this many frames' worth of samples; each frame starts at a random offset.
constexpr int kNoiseBankFrames = 2;
// Floor texture: random values on a grid this many pixels apart, smoothly interpolated.
constexpr int kTextureCell = 24;

// [m] Longest piece of a floor-plan edge drawn as one straight segment: through a distorting lens
// a straight wall is curved in the image.
constexpr double kEdgePiece = 0.02;
constexpr int kMaxPiecesPerEdge = 1024;
// [px] Outlines reaching further out than this are left out (fixed point must not overflow).
constexpr double kMaxOutlinePixel = 1e6;

// The outline of a floor polygon in the image, in kShiftBits fixed point; empty if a point of it
// does not project.
std::vector<cv::Point> imageOutline(const CameraModel& camera,
                                    const std::vector<Eigen::Vector2d>& polygon_W) {
  std::vector<cv::Point> outline;
  const double scale = 1 << kShiftBits;
  const bool straight = camera.distortion().isZero();
  for (std::size_t i = 0; i < polygon_W.size(); ++i) {
    const Eigen::Vector2d& a = polygon_W[i];
    const Eigen::Vector2d& b = polygon_W[(i + 1) % polygon_W.size()];
    const int pieces = straight
                           ? 1
                           : std::clamp(static_cast<int>(std::ceil((b - a).norm() / kEdgePiece)), 1,
                                        kMaxPiecesPerEdge);
    for (int k = 0; k < pieces; ++k) {
      const Eigen::Vector2d p_W = a + (b - a) * (static_cast<double>(k) / pieces);
      const auto pixel = camera.project(Eigen::Vector3d(p_W.x(), p_W.y(), 0.0));
      if (!pixel || !pixel->allFinite() || pixel->cwiseAbs().maxCoeff() > kMaxOutlinePixel) {
        return {};
      }
      outline.emplace_back(static_cast<int>(std::lround(pixel->x() * scale)),
                           static_cast<int>(std::lround(pixel->y() * scale)));
    }
  }
  return outline;
}

// Blends `grey` into `image` by `alpha` (255: all grey), pixel by pixel.
void blendGrey(cv::Mat& image, const cv::Mat& alpha, std::uint8_t grey) {
  for (int r = 0; r < image.rows; ++r) {
    auto* row = image.ptr<std::uint8_t>(r);
    const auto* a = alpha.ptr<std::uint8_t>(r);
    for (int c = 0; c < image.cols; ++c) {
      row[c] = static_cast<std::uint8_t>((row[c] * (255 - a[c]) + grey * a[c] + 127) / 255);
    }
  }
}

// splitmix64: cheap, seeded, good enough to pick offsets into the noise bank.
std::uint64_t nextRandom(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

}  // namespace

FrameRenderer::FrameRenderer(const CameraModel& camera, const FrameStyle& style,
                             const FloorPlan& plan)
    : camera_(camera), style_(style), tags_(TagFamily::tag36h11(), style.tag),
      noise_state_(style.seed) {
  HRVO_CHECK(style.blur_sigma >= 0.0 && style.noise_sigma >= 0.0 &&
                        style.floor_texture >= 0.0,
                    "blur, noise and texture must be >= 0");
  HRVO_CHECK(style.gain > 0.0 && std::isfinite(style.gain), "gain must be finite and > 0");
  const int width = camera.width();
  const int height = camera.height();
  std::mt19937_64 random(style.seed);

  // 3 sigma each side: what OpenCV picks for 8-bit images when given no size.
  if (style.blur_sigma > 0.0) blur_kernel_ = 2 * static_cast<int>(std::ceil(3.0 * style.blur_sigma)) + 1;

  floor_ = cv::Mat(height, width, CV_8UC1, cv::Scalar(style.floor_grey));
  if (style.floor_texture > 0.0) {
    cv::Mat coarse(height / kTextureCell + 2, width / kTextureCell + 2, CV_32FC1);
    std::uniform_real_distribution<float> uniform(-1.0F, 1.0F);
    for (int r = 0; r < coarse.rows; ++r) {
      for (int c = 0; c < coarse.cols; ++c) coarse.at<float>(r, c) = uniform(random);
    }
    cv::Mat smooth;
    cv::resize(coarse, smooth, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
    smooth.convertTo(floor_, CV_8UC1, style.floor_texture, style.floor_grey);
  }
  paintPlan(plan);

  floor_.copyTo(canvas_);
  if (blur_kernel_ > 0) {
    blurred_floor_.create(height, width, CV_8UC1);
    blur(floor_, blurred_floor_, cv::Rect(0, 0, width, height));
  }

  if (style.noise_sigma > 0.0) {
    noise_bank_.resize(static_cast<std::size_t>(kNoiseBankFrames) * width * height);
    std::normal_distribution<double> normal(0.0, style.noise_sigma);
    for (std::int8_t& sample : noise_bank_) {
      sample = static_cast<std::int8_t>(std::clamp(std::lround(normal(random)), -127L, 127L));
    }
  }
}

void FrameRenderer::paintPlan(const FloorPlan& plan) {
  if (plan.empty()) return;
  cv::Mat alpha(floor_.size(), CV_8UC1);
  // Fills the polygon into alpha (anti-aliased); false if it is left out.
  const auto coverage = [&](const std::vector<Eigen::Vector2d>& polygon_W) {
    alpha.setTo(cv::Scalar(0));
    const std::vector<cv::Point> outline = imageOutline(camera_, polygon_W);
    if (outline.size() < 3) return false;
    cv::fillPoly(alpha, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255), cv::LINE_AA,
                 kShiftBits);
    return true;
  };
  if (plan.arena_W && coverage(*plan.arena_W)) {
    // Beyond the walls: everything the arena does not cover.
    cv::bitwise_not(alpha, alpha);
    blendGrey(floor_, alpha, style_.outside_grey);
  }
  for (const std::vector<Eigen::Vector2d>& obstacle_W : plan.obstacles_W) {
    if (coverage(obstacle_W)) blendGrey(floor_, alpha, style_.obstacle_grey);
  }
}

void FrameRenderer::blur(const cv::Mat& source, cv::Mat& target, const cv::Rect& area) const {
  // On a sub-matrix OpenCV reads the pixels around it, so an area's blur equals the whole
  // image's there; BORDER_REPLICATE applies at the image's own edges only.
  const cv::Mat in = source(area);
  cv::Mat out = target(area);
  cv::GaussianBlur(in, out, cv::Size(blur_kernel_, blur_kernel_), style_.blur_sigma,
                   style_.blur_sigma, cv::BORDER_REPLICATE);
}

cv::Rect FrameRenderer::drawDisc(const RobotAppearance& robot, cv::Mat& frame) const {
  std::vector<cv::Point> rims;
  rims.reserve(2 * static_cast<std::size_t>(kRimPoints));
  const double scale = 1 << kShiftBits;
  for (const double z : {0.0, robot.height}) {
    for (int i = 0; i < kRimPoints; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / kRimPoints;
      const Eigen::Vector3d p_W(robot.x + robot.radius * std::cos(angle),
                                robot.y + robot.radius * std::sin(angle), z);
      const auto pixel = camera_.project(p_W);
      if (!pixel) return {};
      rims.emplace_back(static_cast<int>(std::lround(pixel->x() * scale)),
                        static_cast<int>(std::lround(pixel->y() * scale)));
    }
  }
  std::vector<cv::Point> hull;
  cv::convexHull(rims, hull);
  cv::fillConvexPoly(frame, hull, cv::Scalar(style_.disc_grey), cv::LINE_AA, kShiftBits);
  // The hull's pixel box, grown for the anti-aliased edge (OpenCV's reaches 2 px out).
  constexpr int kEdge = 3;
  const cv::Rect box = cv::boundingRect(hull);
  const cv::Rect pixels(cv::Point((box.x >> kShiftBits) - kEdge, (box.y >> kShiftBits) - kEdge),
                        cv::Point(((box.x + box.width) >> kShiftBits) + kEdge + 1,
                                  ((box.y + box.height) >> kShiftBits) + kEdge + 1));
  return pixels & cv::Rect(0, 0, frame.cols, frame.rows);
}

void FrameRenderer::addNoise(cv::Mat& frame) {
  const std::size_t frame_size = static_cast<std::size_t>(frame.rows) * frame.cols;
  const std::size_t span = noise_bank_.size() - frame_size + 1;
  const std::size_t offset = nextRandom(noise_state_) % span;
  // A view of the bank as an image (rows of frame.cols samples); OpenCV adds it with
  // saturation, vectorised.
  const cv::Mat noise(frame.rows, frame.cols, CV_8SC1, noise_bank_.data() + offset);
  cv::add(frame, noise, frame, cv::noArray(), CV_8U);
}

void FrameRenderer::render(std::span<const RobotAppearance> robots, cv::Mat& frame) {
  for (const cv::Rect& area : drawn_) floor_(area).copyTo(canvas_(area));
  drawn_.clear();
  for (const RobotAppearance& robot : robots) {
    drawn_.push_back(drawDisc(robot, canvas_));
    if (robot.tag_id >= 0) {
      drawn_.push_back(tags_.draw(robot.tag_id, robot.tag_size,
                                  TagRenderer::poseOnRobot(robot.x, robot.y, robot.heading,
                                                           robot.height),
                                  camera_, canvas_));
    }
  }
  std::erase_if(drawn_, [](const cv::Rect& area) { return area.empty(); });

  if (blur_kernel_ == 0) {
    canvas_.copyTo(frame);
  } else {
    blurred_floor_.copyTo(frame);
    // The blur changes pixels up to half a kernel away from what was drawn.
    const int reach = blur_kernel_ / 2;
    const cv::Rect image(0, 0, canvas_.cols, canvas_.rows);
    for (const cv::Rect& area : drawn_) {
      blur(canvas_, frame, (area + cv::Size(2 * reach, 2 * reach) - cv::Point(reach, reach)) & image);
    }
  }
  // The light reaching the sensor scales the scene; the sensor's noise does not.
  if (style_.gain != 1.0) frame.convertTo(frame, CV_8U, style_.gain);
  if (!noise_bank_.empty()) addNoise(frame);
}

}  // namespace hrvo::vision
