// SPDX-License-Identifier: Apache-2.0
#include "tag_contrast.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "hrvo/base/check.h"

namespace hrvo::localization {
namespace {

double median(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  const double upper = *middle;
  const double lower = *std::max_element(values.begin(), middle);
  return 0.5 * (lower + upper);
}

// Bilinear grey level at (u, v), OpenCV convention (pixel centres at integers); nullopt outside
// the image's pixel centres.
std::optional<double> sample(const cv::Mat& image, double u, double v) {
  if (!(u >= 0.0 && v >= 0.0 && u <= image.cols - 1 && v <= image.rows - 1)) return std::nullopt;
  const int u0 = static_cast<int>(u);
  const int v0 = static_cast<int>(v);
  const int u1 = std::min(u0 + 1, image.cols - 1);
  const int v1 = std::min(v0 + 1, image.rows - 1);
  const double a = u - u0;
  const double b = v - v0;
  const auto at = [&](int row, int col) {
    return static_cast<double>(image.ptr<std::uint8_t>(row)[col]);
  };
  return (1.0 - b) * ((1.0 - a) * at(v0, u0) + a * at(v0, u1)) +
         b * ((1.0 - a) * at(v1, u0) + a * at(v1, u1));
}

// The homography H (h33 = 1) with pixel ~ H [x y 1] for the four correspondences, by the direct
// linear transform (Hartley & Zisserman, Sec. 4.1: two rows per point); nullopt if degenerate.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): from, then to, as the mapping reads.
std::optional<Eigen::Matrix3d> homography(const std::array<Eigen::Vector2d, 4>& from,
                                          const std::array<Eigen::Vector2d, 4>& to) {
  Eigen::Matrix<double, 8, 8> A;
  Eigen::Matrix<double, 8, 1> b;
  for (Eigen::Index i = 0; i < 4; ++i) {
    const double x = from[static_cast<std::size_t>(i)].x();
    const double y = from[static_cast<std::size_t>(i)].y();
    const double u = to[static_cast<std::size_t>(i)].x();
    const double v = to[static_cast<std::size_t>(i)].y();
    A.row(2 * i) << x, y, 1.0, 0.0, 0.0, 0.0, -u * x, -u * y;
    A.row(2 * i + 1) << 0.0, 0.0, 0.0, x, y, 1.0, -v * x, -v * y;
    b(2 * i) = u;
    b(2 * i + 1) = v;
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(A);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  if (!h.allFinite()) return std::nullopt;
  Eigen::Matrix3d H;
  H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  return H;
}

}  // namespace

BorderSampler::BorderSampler(const vision::TagFamily& family) {
  const int total = family.totalWidth();
  const int border = family.widthAtBorder();
  const int start = (total - border) / 2;  // first cell of the detected square
  HRVO_CHECK(start >= 1, "the tag family has no ring outside its detected square");
  half_border_ = 0.5 * border;
  const std::vector<std::uint8_t> first = family.cells(0);
  std::vector<int> ring_cells;  // row-major indices of both rings
  for (int row = start - 1; row <= total - start; ++row) {
    for (int col = start - 1; col <= total - start; ++col) {
      const int ring = std::min(
          {row - (start - 1), col - (start - 1), total - start - row, total - start - col});
      if (ring <= 1) ring_cells.push_back(row * total + col);
    }
  }
  for (int id = 1; id < family.codeCount(); ++id) {
    const std::vector<std::uint8_t> cells = family.cells(id);
    for (const int index : ring_cells) {
      HRVO_CHECK(cells[static_cast<std::size_t>(index)] == first[static_cast<std::size_t>(index)],
                 "the tag family's border rings differ between codes");
    }
  }
  int dark = 0;
  int light = 0;
  for (const int index : ring_cells) {
    const int row = index / total;
    const int col = index % total;
    Cell cell;
    // Cell (col, row) counts from the top-left of the upright tag; the tag frame's y is up.
    cell.p_T = Eigen::Vector2d(col + 0.5 - 0.5 * total, 0.5 * total - row - 0.5);
    cell.light = first[static_cast<std::size_t>(index)] != 0;
    (cell.light ? light : dark) += 1;
    cells_.push_back(cell);
  }
  HRVO_CHECK(dark > 0 && light > 0, "the tag family's border rings are of one shade");
  min_dark_ = (dark + 3) / 4;
  min_light_ = (light + 3) / 4;
}

std::optional<TagContrast> BorderSampler::measure(const cv::Mat& image,
                                                  const vision::TagDetection& detection) const {
  HRVO_CHECK(image.type() == CV_8UC1, "contrast is measured on CV_8UC1 images");
  const double h = half_border_;
  // TagDetection corner order: (-h, -h), (h, -h), (h, h), (-h, h) in the tag frame (y up).
  const std::array<Eigen::Vector2d, 4> square{Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h),
                                              Eigen::Vector2d(h, h), Eigen::Vector2d(-h, h)};
  for (const Eigen::Vector2d& corner : detection.corners) {
    // Far outside any image: the homography would be meaningless (and could overflow).
    if (!corner.allFinite() || corner.cwiseAbs().maxCoeff() > 1e6) return std::nullopt;
  }
  const std::optional<Eigen::Matrix3d> H = homography(square, detection.corners);
  if (!H) return std::nullopt;
  std::vector<double> dark;
  std::vector<double> light;
  dark.reserve(cells_.size());
  light.reserve(cells_.size());
  for (const Cell& cell : cells_) {
    const Eigen::Vector3d q = *H * cell.p_T.homogeneous();
    // On or beyond the quad's projective horizon (the centre maps to q.z() = 1): not a point of
    // the tag's image.
    if (!(q.z() > 0.0)) continue;
    const Eigen::Vector2d pixel = q.hnormalized();
    if (const std::optional<double> grey = sample(image, pixel.x(), pixel.y())) {
      (cell.light ? light : dark).push_back(*grey);
    }
  }
  if (static_cast<int>(dark.size()) < min_dark_ || static_cast<int>(light.size()) < min_light_) {
    return std::nullopt;
  }
  TagContrast result;
  result.samples = static_cast<int>(dark.size() + light.size());
  result.dark = median(dark);
  result.light = median(light);
  return result;
}

}  // namespace hrvo::localization
