// SPDX-License-Identifier: Apache-2.0
#include "hrvo/vision/tag_renderer.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "hrvo/base/check.h"

namespace hrvo::vision {
namespace {

// [px] Bounding-box margin: anti-aliased edges plus the curvature of distorted edges.
constexpr int kBoxMargin = 2;
// TagRenderer::CellIndex of a point that is not in front of the camera on the tag plane.
constexpr int kBehind = std::numeric_limits<int>::min();

}  // namespace

TagRenderer::TagRenderer(const TagFamily& family, const TagStyle& style)
    : style_(style), total_width_(family.totalWidth()), width_at_border_(family.widthAtBorder()) {
  HRVO_CHECK(style.supersampling >= 1 && style.supersampling <= 16,
                    "supersampling must be in [1, 16]");
  cells_.reserve(static_cast<std::size_t>(family.codeCount()));
  for (int id = 0; id < family.codeCount(); ++id) cells_.push_back(family.cells(id));
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a floor pose (x, y, heading), then height.
Eigen::Isometry3d TagRenderer::poseOnRobot(double x, double y, double heading, double height) {
  Eigen::Isometry3d X_FloorTag = Eigen::Isometry3d::Identity();
  X_FloorTag.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_FloorTag.translation() = Eigen::Vector3d(x, y, height);
  return X_FloorTag;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the tag id, then its edge in m.
cv::Rect TagRenderer::draw(int id, double size, const Eigen::Isometry3d& X_FloorTag,
                           const CameraModel& camera, cv::Mat& image) const {
  HRVO_CHECK(id >= 0 && id < codeCount(), "tag id out of range");
  HRVO_CHECK(image.type() == CV_8UC1, "tags are drawn into CV_8UC1 images");
  const double outer = size * total_width_ / width_at_border_;  // [m] whole printed square

  // The camera must be on the printed side.
  const Eigen::Isometry3d X_CameraTag = camera.X_CameraFloor() * X_FloorTag;
  const Eigen::Vector3d p_TCamera = X_CameraTag.inverse().translation();
  if (!(p_TCamera.z() > 0.0)) return {};

  // Pixel bounding box of the whole square.
  double u_min = 1e300;
  double u_max = -1e300;
  double v_min = 1e300;
  double v_max = -1e300;
  const double h = 0.5 * outer;
  for (const Eigen::Vector3d& corner_T :
       {Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
        Eigen::Vector3d(-h, h, 0)}) {
    const auto pixel = camera.project(X_FloorTag * corner_T);
    if (!pixel) return {};
    u_min = std::min(u_min, pixel->x());
    u_max = std::max(u_max, pixel->x());
    v_min = std::min(v_min, pixel->y());
    v_max = std::max(v_max, pixel->y());
  }
  const int u0 = std::max(0, static_cast<int>(std::floor(u_min)) - kBoxMargin);
  const int u1 = std::min(image.cols - 1, static_cast<int>(std::ceil(u_max)) + kBoxMargin);
  const int v0 = std::max(0, static_cast<int>(std::floor(v_min)) - kBoxMargin);
  const int v1 = std::min(image.rows - 1, static_cast<int>(std::ceil(v_max)) + kBoxMargin);
  if (u0 > u1 || v0 > v1) return {};

  // Normalised image coordinates n ~ M [a b 1] with M = [r1 r2 t] of X_CameraTag, for a point
  // (a, b, 0) of the tag plane; cells (col, row) ~ A [a b 1]. So cells ~ A M^-1 n, and without
  // distortion n = K^-1 pixel: one homography per tag.
  Eigen::Matrix3d M;
  M.col(0) = X_CameraTag.linear().col(0);
  M.col(1) = X_CameraTag.linear().col(1);
  M.col(2) = X_CameraTag.translation();
  const double w = total_width_;
  Eigen::Matrix3d A;
  A << w / outer, 0.0, 0.5 * w, 0.0, -w / outer, 0.5 * w, 0.0, 0.0, 1.0;
  const Eigen::Matrix3d G = A * M.inverse();  // cells from normalised coordinates
  const Intrinsics& k = camera.intrinsics();
  Eigen::Matrix3d K_inv;
  K_inv << 1.0 / k.fx, 0.0, -k.cx / k.fx, 0.0, 1.0 / k.fy, -k.cy / k.fy, 0.0, 0.0, 1.0;
  const Eigen::Matrix3d H = G * K_inv;  // cells from pixels (no distortion)
  const bool distorted = !camera.distortion().isZero();

  // Cell coordinates (col, row, 1) ~ of an image point.
  const auto cells_at = [&](double u, double v) -> Eigen::Vector3d {
    if (!distorted) return H * Eigen::Vector3d(u, v, 1.0);
    const Eigen::Vector2d xy = camera.normalizedFromPixel(Eigen::Vector2d(u, v));
    return G * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
  };
  // The cell of an image point; coordinates left of / above the tag are -1, right of / below
  // it total_width_; kBehind if the point does not map onto the tag plane in front.
  const auto cell_of = [&](double u, double v) -> CellIndex {
    const Eigen::Vector3d c = cells_at(u, v);
    if (!(c.z() > 0.0)) return {kBehind, kBehind};
    const auto index = [&](double x) {
      return x < 0.0 ? -1 : (x >= w ? total_width_ : static_cast<int>(x));
    };
    return {index(c.x() / c.z()), index(c.y() / c.z())};
  };

  const int s = style_.supersampling;
  const int samples = s * s;
  const double step = 1.0 / s;
  const int box_width = u1 - u0 + 1;
  const std::vector<std::uint8_t>& cells = cells_[static_cast<std::size_t>(id)];
  const int black = style_.black;
  const int white = style_.white;
  const auto shade = [&](int col, int row) {
    return cells[(static_cast<std::size_t>(row) * total_width_) + col] != 0 ? white : black;
  };

  // A pixel whose four corners lie in one cell lies in it whole (a homography keeps a pixel a
  // convex quadrilateral, and cells are convex), and one whose corners are all beyond one edge of
  // the tag lies outside: only the pixels across an edge are supersampled. Corners of the pixels
  // of row v: top_ (v - 0.5) and bottom_ (v + 0.5).
  top_.resize(static_cast<std::size_t>(box_width) + 1);
  bottom_.resize(static_cast<std::size_t>(box_width) + 1);
  for (int i = 0; i <= box_width; ++i) {
    top_[static_cast<std::size_t>(i)] = cell_of(u0 - 0.5 + i, v0 - 0.5);
  }
  for (int v = v0; v <= v1; ++v) {
    for (int i = 0; i <= box_width; ++i) {
      bottom_[static_cast<std::size_t>(i)] = cell_of(u0 - 0.5 + i, v + 0.5);
    }
    std::uint8_t* out = image.ptr<std::uint8_t>(v) + u0;
    for (int p = 0; p < box_width; ++p) {
      const std::array<CellIndex, 4> corners = {
          top_[static_cast<std::size_t>(p)], top_[static_cast<std::size_t>(p) + 1],
          bottom_[static_cast<std::size_t>(p)], bottom_[static_cast<std::size_t>(p) + 1]};
      const auto all = [&](auto predicate) {
        return std::all_of(corners.begin(), corners.end(), predicate);
      };
      const CellIndex& first = corners[0];
      if (first.col != kBehind && all([&](const CellIndex& c) { return c == first; })) {
        if (first.col >= 0 && first.col < total_width_ && first.row >= 0 &&
            first.row < total_width_) {
          out[p] = static_cast<std::uint8_t>(shade(first.col, first.row));
          continue;
        }
      }
      if (all([](const CellIndex& c) { return c.col != kBehind; }) &&
          (all([](const CellIndex& c) { return c.col < 0; }) ||
           all([&](const CellIndex& c) { return c.col >= total_width_; }) ||
           all([](const CellIndex& c) { return c.row < 0; }) ||
           all([&](const CellIndex& c) { return c.row >= total_width_; }))) {
        continue;  // beyond one edge of the tag: the image keeps its value
      }
      // Sample centres at pixel - 0.5 + (i + 0.5) / s (OpenCV pixel centres at integers).
      const int u = u0 + p;
      int sum = 0;
      int outside = 0;
      for (int j = 0; j < s; ++j) {
        const double sv = v - 0.5 + (j + 0.5) * step;
        for (int i = 0; i < s; ++i) {
          const Eigen::Vector3d c = cells_at(u - 0.5 + (i + 0.5) * step, sv);
          if (!(c.z() > 0.0)) {
            ++outside;
            continue;
          }
          const double col = c.x() / c.z();
          const double row = c.y() / c.z();
          if (col >= 0.0 && col < w && row >= 0.0 && row < w) {
            sum += shade(static_cast<int>(col), static_cast<int>(row));
          } else {
            ++outside;
          }
        }
      }
      if (outside == samples) continue;
      const int total = sum + outside * out[p];
      out[p] = static_cast<std::uint8_t>((total + samples / 2) / samples);
    }
    std::swap(top_, bottom_);
  }
  return {u0, v0, u1 - u0 + 1, v1 - v0 + 1};
}

}  // namespace hrvo::vision
