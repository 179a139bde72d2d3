// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "hrvo/config/scenario.h"
#include "hrvo/lab/trace_csv.h"

namespace hrvo::lab {

/// How a trace figure is drawn (Snape et al., IROS 2009, Fig. 6 style).
struct FigureOptions {
  double disc_period = 1.25;  ///< [s] between drawn discs of one robot, finite and > 0
  int width_px = 800;         ///< [px] image width, in [200, 10000]
  double margin_m = 0.3;      ///< [m] around the discs, finite and >= 0
};

/// Where the world frame W lands in the image: x right, y up, the same scale on both axes.
struct FigureLayout {
  int width_px = 0;
  int height_px = 0;
  double px_per_m = 0.0;
  Eigen::Vector2d min_W = Eigen::Vector2d::Zero();  ///< [m] lower-left corner of the plot area
  Eigen::Vector2d max_W = Eigen::Vector2d::Zero();  ///< [m] upper-right corner of the plot area
  cv::Point2d plot_top_left_px;                     ///< [px] image point of (min_W.x, max_W.y)

  /// Image point (column, row) [px] of a point p_W [m]; rows grow downwards, so y is flipped.
  [[nodiscard]] cv::Point2d toPixel(const Eigen::Vector2d& p_W) const {
    return {plot_top_left_px.x + (p_W.x() - min_W.x()) * px_per_m,
            plot_top_left_px.y + (max_W.y() - p_W.y()) * px_per_m};
  }
};

/// A figure that could not be written. what() is "<png path>: <problem>".
class TraceFigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Base colour (BGR) of the k-th cooperative robot in scenario order: a fixed palette of nine
/// distinguishable hues, cycling. Moving obstacles (cooperative == false) are grey.
[[nodiscard]] cv::Scalar robotColour(std::size_t k);

/// The layout drawTraceFigure uses: the bounding box of the trace points of scenario robots, their
/// starts and goals and the vertices of the static map (scenario.map), grown by the largest radius
/// plus options.margin_m, scaled to options.width_px; the height follows the aspect, clamped to
/// [150 px of plot, 2 * width_px]. Aborts (HRVO_CHECK) on options out of range.
[[nodiscard]] FigureLayout layoutTraceFigure(const config::Scenario& scenario,
                                             const std::vector<TraceRow>& rows,
                                             const FigureOptions& options = {});

/// Draws the run: per robot, its disc at the row nearest to each multiple of
/// options.disc_period and at its last row, later discs darker (shade by time over the whole
/// run); a cross at each goal; starts outlined (so robots without rows still show); moving
/// obstacles grey; under them the static map: the floor beyond the arena's walls shaded light
/// grey, the walls a dark grey line, the obstacles filled grey; a 1 m grid (coarser when 1 m would
/// be under 30 px) labelled in metres; the scenario name as title; white background. Rows whose id
/// is not in the scenario are skipped (see countUnknownRows). Returns an 8UC3 BGR image of
/// layoutTraceFigure's size.
[[nodiscard]] cv::Mat drawTraceFigure(const config::Scenario& scenario,
                                      const std::vector<TraceRow>& rows,
                                      const FigureOptions& options = {});

/// Draws the figure and writes it as PNG to `png`, through a temporary file in the same folder
/// renamed into place, so a failure never leaves a partial file.
/// @throws TraceFigureError naming `png`
void writeTraceFigure(const std::filesystem::path& png, const config::Scenario& scenario,
                      const std::vector<TraceRow>& rows, const FigureOptions& options = {});

/// How many rows have an id that is not in the scenario (the figure skips them).
[[nodiscard]] std::size_t countUnknownRows(const config::Scenario& scenario,
                                           const std::vector<TraceRow>& rows);

}  // namespace hrvo::lab
