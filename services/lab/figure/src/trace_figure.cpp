// SPDX-License-Identifier: Apache-2.0
#include "hrvo/lab/trace_figure.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include "hrvo/base/check.h"

namespace hrvo::lab {
namespace {

// Gutters around the plot area: tick labels left and below, the title above.
constexpr int kLeftPx = 48;
constexpr int kRightPx = 16;
constexpr int kTopPx = 46;
constexpr int kBottomPx = 40;
constexpr int kMinPlotHeightPx = 150;
constexpr double kMinSpan = 1.0;          // [m] a single point still gets a readable plot
constexpr double kMinGridStepPx = 30.0;   // below this the 1 m grid turns into a grey wash
constexpr double kMaxCoordinatePx = 1e6;  // farther points are not drawn (int overflow in cv)
constexpr int kShift = 4;                 // sub-pixel bits for cv drawing
constexpr double kSubPixel = 1 << kShift;

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGridColour(225, 225, 225);
const cv::Scalar kFrameColour(140, 140, 140);
const cv::Scalar kTextColour(40, 40, 40);
const cv::Scalar kObstacleColour(120, 120, 120);
// The static map: the floor beyond the arena's walls, the walls, the obstacles and their edges.
const cv::Scalar kOutsideColour(236, 236, 236);
const cv::Scalar kWallColour(70, 70, 70);
const cv::Scalar kMapObstacleColour(170, 170, 170);
const cv::Scalar kMapEdgeColour(110, 110, 110);
const int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct Track {
  const config::RobotSpec* spec = nullptr;
  cv::Scalar colour;
  std::vector<TraceRow> rows;  // sorted by t
};

struct Disc {
  double t = 0.0;
  Eigen::Vector2d p_W;
  double radius = 0.0;
  cv::Scalar colour;
};

void checkOptions(const FigureOptions& options) {
  HRVO_CHECK(std::isfinite(options.disc_period) && options.disc_period > 0.0,
             "FigureOptions::disc_period must be finite and > 0");
  HRVO_CHECK(options.width_px >= 200 && options.width_px <= 10000,
             "FigureOptions::width_px must be in [200, 10000]");
  HRVO_CHECK(std::isfinite(options.margin_m) && options.margin_m >= 0.0,
             "FigureOptions::margin_m must be finite and >= 0");
}

std::vector<Track> tracksOf(const config::Scenario& scenario, const std::vector<TraceRow>& rows) {
  std::vector<Track> tracks;
  std::unordered_map<int, std::size_t> index_of_id;
  std::size_t cooperative = 0;
  for (const config::RobotSpec& spec : scenario.robots) {
    index_of_id.emplace(spec.id, tracks.size());
    tracks.push_back({&spec, spec.cooperative ? robotColour(cooperative++) : kObstacleColour, {}});
  }
  for (const TraceRow& row : rows) {
    const auto found = index_of_id.find(row.id);
    if (found != index_of_id.end()) tracks[found->second].rows.push_back(row);
  }
  for (Track& track : tracks) {
    std::stable_sort(track.rows.begin(), track.rows.end(),
                     [](const TraceRow& a, const TraceRow& b) { return a.t < b.t; });
  }
  return tracks;
}

FigureLayout layoutOf(const std::vector<Track>& tracks, const arena::StaticMap& map,
                      const FigureOptions& options) {
  checkOptions(options);
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  double max_radius = 0.0;
  const auto include = [&](const Eigen::Vector2d& p_W) {
    low = low.cwiseMin(p_W);
    high = high.cwiseMax(p_W);
  };
  for (const Track& track : tracks) {
    max_radius = std::max(max_radius, track.spec->radius);
    include(track.spec->start_W);
    if (track.spec->goal_W) include(*track.spec->goal_W);
    for (const TraceRow& row : track.rows) include({row.x, row.y});
  }
  // The whole static map in view, its walls too.
  if (map.arena) {
    for (const Eigen::Vector2d& vertex : *map.arena) include(vertex);
  }
  for (const arena::Polygon& obstacle : map.obstacles) {
    for (const Eigen::Vector2d& vertex : obstacle) include(vertex);
  }
  if (!(low.x() <= high.x())) low = high = Eigen::Vector2d::Zero();  // nothing to draw
  const Eigen::Vector2d centre = 0.5 * (low + high);
  const Eigen::Vector2d span =
      ((high - low).array() + 2.0 * (max_radius + options.margin_m)).max(kMinSpan).matrix();

  FigureLayout layout;
  layout.width_px = options.width_px;
  const double plot_width = options.width_px - kLeftPx - kRightPx;
  const double max_plot_height = 2.0 * options.width_px - kTopPx - kBottomPx;
  double scale = std::min(plot_width / span.x(), max_plot_height / span.y());
  // Points near the double range overflow the span; fall back to a scale that draws nothing.
  if (!(std::isfinite(scale) && scale > 0.0)) scale = 1.0;
  const int plot_height = static_cast<int>(std::clamp(
      std::ceil(span.y() * scale), static_cast<double>(kMinPlotHeightPx), max_plot_height));
  layout.height_px = kTopPx + plot_height + kBottomPx;
  layout.px_per_m = scale;
  // The unused direction grows around the centre so both axes keep one scale.
  const Eigen::Vector2d half(0.5 * plot_width / scale, 0.5 * plot_height / scale);
  layout.min_W = centre - half;
  layout.max_W = centre + half;
  layout.plot_top_left_px = cv::Point2d(kLeftPx, kTopPx);
  return layout;
}

cv::Scalar scaled(const cv::Scalar& colour, double factor) { return colour * factor; }

// cv's drawing takes fixed-point ints: drop what would overflow them.
std::optional<cv::Point> fixedPoint(const cv::Point2d& p) {
  if (!(std::abs(p.x) < kMaxCoordinatePx && std::abs(p.y) < kMaxCoordinatePx)) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(p.x * kSubPixel)),
                   static_cast<int>(std::lround(p.y * kSubPixel)));
}

// Fill blended over what is already drawn so overlapping discs stay readable, then an outline.
// `shade` in [0, 1]: 0 the first instant of the run (light), 1 the last (dark, opaque).
void drawDisc(cv::Mat& image, const cv::Point2d& centre, double radius_px, const cv::Scalar& colour,
              double shade) {
  const std::optional<cv::Point> fixed = fixedPoint(centre);
  if (!fixed) return;
  radius_px = std::max(radius_px, 1.0);
  const int radius = static_cast<int>(std::lround(radius_px * kSubPixel));
  const int reach = static_cast<int>(std::ceil(radius_px)) + 2;
  const cv::Rect box =
      cv::Rect(static_cast<int>(std::floor(centre.x)) - reach,
               static_cast<int>(std::floor(centre.y)) - reach, 2 * reach + 1, 2 * reach + 1) &
      cv::Rect(0, 0, image.cols, image.rows);
  if (box.empty()) return;
  cv::Mat under = image(box);
  cv::Mat layer = under.clone();
  const cv::Point offset(box.x * static_cast<int>(kSubPixel), box.y * static_cast<int>(kSubPixel));
  cv::circle(layer, *fixed - offset, radius, scaled(colour, 1.0 - 0.4 * shade), cv::FILLED,
             cv::LINE_AA, kShift);
  const double alpha = 0.3 + 0.55 * shade;
  cv::addWeighted(layer, alpha, under, 1.0 - alpha, 0.0, under);
  cv::circle(image, *fixed, radius, scaled(colour, 0.8 - 0.4 * shade), 1, cv::LINE_AA, kShift);
}

// The polygon's outline in fixed point; nullopt if a vertex would overflow.
std::optional<std::vector<cv::Point>> outlineOf(const FigureLayout& layout,
                                                const arena::Polygon& polygon) {
  std::vector<cv::Point> outline;
  for (const Eigen::Vector2d& vertex : polygon) {
    const std::optional<cv::Point> fixed = fixedPoint(layout.toPixel(vertex));
    if (!fixed) return std::nullopt;
    outline.push_back(*fixed);
  }
  return outline;
}

// The floor beyond the arena's walls, shaded inside the plot area (before the grid).
void drawOutside(cv::Mat& image, const FigureLayout& layout, const arena::StaticMap& map) {
  if (!map.arena) return;
  const std::optional<std::vector<cv::Point>> arena = outlineOf(layout, *map.arena);
  if (!arena) return;
  const cv::Rect plot(kLeftPx, kTopPx, layout.width_px - kLeftPx - kRightPx,
                      layout.height_px - kTopPx - kBottomPx);
  cv::Mat mask(image.size(), CV_8UC1, cv::Scalar(255));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{*arena}, cv::Scalar(0), cv::LINE_8,
               kShift);
  cv::Mat outside(image.size(), CV_8UC1, cv::Scalar(0));
  mask(plot).copyTo(outside(plot));
  image.setTo(kOutsideColour, outside);
}

// The obstacles filled and the arena's walls, over the grid and under the traces.
void drawMap(cv::Mat& image, const FigureLayout& layout, const arena::StaticMap& map) {
  for (const arena::Polygon& obstacle : map.obstacles) {
    const std::optional<std::vector<cv::Point>> outline = outlineOf(layout, obstacle);
    if (!outline) continue;
    const std::vector<std::vector<cv::Point>> polygons{*outline};
    cv::fillPoly(image, polygons, kMapObstacleColour, cv::LINE_AA, kShift);
    cv::polylines(image, polygons, true, kMapEdgeColour, 1, cv::LINE_AA, kShift);
  }
  if (map.arena) {
    const std::optional<std::vector<cv::Point>> arena = outlineOf(layout, *map.arena);
    if (arena) {
      cv::polylines(image, std::vector<std::vector<cv::Point>>{*arena}, true, kWallColour, 2,
                    cv::LINE_AA, kShift);
    }
  }
}

void drawCross(cv::Mat& image, const cv::Point2d& centre, double half_px,
               const cv::Scalar& colour) {
  const std::optional<cv::Point> a = fixedPoint(centre + cv::Point2d(-half_px, -half_px));
  const std::optional<cv::Point> b = fixedPoint(centre + cv::Point2d(half_px, half_px));
  const std::optional<cv::Point> c = fixedPoint(centre + cv::Point2d(-half_px, half_px));
  const std::optional<cv::Point> d = fixedPoint(centre + cv::Point2d(half_px, -half_px));
  if (!a || !b || !c || !d) return;
  cv::line(image, *a, *b, colour, 2, cv::LINE_AA, kShift);
  cv::line(image, *c, *d, colour, 2, cv::LINE_AA, kShift);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a size, then a fraction of the width.
void drawText(cv::Mat& image, const std::string& text, cv::Point at, double font_scale,
              double align_x) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, font_scale, 1, &baseline);
  at.x -= static_cast<int>(align_x * size.width);
  cv::putText(image, text, at, kFont, font_scale, kTextColour, 1, cv::LINE_AA);
}

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value + 0.0);  // + 0.0: no "-0"
  return text;
}

void drawGrid(cv::Mat& image, const FigureLayout& layout) {
  double step = 1.0;  // [m]
  for (int i = 0; i < 400 && step * layout.px_per_m < kMinGridStepPx; ++i) {
    step *= (i % 3 == 1) ? 2.5 : 2.0;  // 1, 2, 5, 10, 20, 50, ...
  }
  const int left = kLeftPx;
  const int right = layout.width_px - kRightPx;
  const int top = kTopPx;
  const int bottom = layout.height_px - kBottomPx;
  // At most one line per kMinGridStepPx of plot, so garbage coordinates cannot spin the loops.
  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a range in m, then its length in px.
  const auto lines = [&](double low, double high, int length_px) {
    const double first = std::ceil(low / step);
    const double last = std::floor(high / step);
    std::vector<double> at;
    if (!(std::isfinite(first) && std::isfinite(last))) return at;
    const double count = std::min(last - first + 1.0, length_px / kMinGridStepPx + 2.0);
    for (int i = 0; i < count; ++i) at.push_back((first + i) * step);
    return at;
  };
  for (const double x_W : lines(layout.min_W.x(), layout.max_W.x(), right - left)) {
    const int x = static_cast<int>(std::lround(layout.toPixel({x_W, 0.0}).x));
    cv::line(image, cv::Point(x, top), cv::Point(x, bottom), kGridColour, 1);
    drawText(image, metres(x_W), cv::Point(x, bottom + 14), 0.4, 0.5);
  }
  for (const double y_W : lines(layout.min_W.y(), layout.max_W.y(), bottom - top)) {
    const int y = static_cast<int>(std::lround(layout.toPixel({0.0, y_W}).y));
    cv::line(image, cv::Point(left, y), cv::Point(right, y), kGridColour, 1);
    drawText(image, metres(y_W), cv::Point(left - 4, y + 4), 0.4, 1.0);
  }
  cv::rectangle(image, cv::Point(left, top), cv::Point(right, bottom), kFrameColour, 1);
  drawText(image, "x [m]", cv::Point(right, layout.height_px - 8), 0.45, 1.0);
  drawText(image, "y [m]", cv::Point(4, top - 8), 0.45, 0.0);
}

// Per robot: the row nearest to each multiple of the period, and the last row.
std::vector<Disc> discsOf(const std::vector<Track>& tracks, double period) {
  std::vector<Disc> discs;
  for (const Track& track : tracks) {
    const std::vector<TraceRow>& rows = track.rows;
    const auto add = [&](const TraceRow& row) {
      discs.push_back({row.t, {row.x, row.y}, track.spec->radius, track.colour});
    };
    // Sorted rows: those nearest to one multiple are contiguous; keep the best of each run.
    std::size_t i = 0;
    while (i < rows.size()) {
      const double multiple = std::round(rows[i].t / period);
      std::size_t best = i;
      for (++i; i < rows.size() && std::round(rows[i].t / period) == multiple; ++i) {
        if (std::abs(rows[i].t - multiple * period) < std::abs(rows[best].t - multiple * period)) {
          best = i;
        }
      }
      if (best != rows.size() - 1) add(rows[best]);  // the last row is added below, once
    }
    if (!rows.empty()) add(rows.back());
  }
  // Later discs on top, whichever robot they belong to.
  std::stable_sort(discs.begin(), discs.end(),
                   [](const Disc& a, const Disc& b) { return a.t < b.t; });
  return discs;
}

}  // namespace

cv::Scalar robotColour(std::size_t k) {
  // Tableau 10 without its grey (kept for obstacles), as BGR.
  static const std::array<cv::Scalar, 9> kPalette = {
      cv::Scalar(180, 119, 31),  cv::Scalar(14, 127, 255),  cv::Scalar(44, 160, 44),
      cv::Scalar(40, 39, 214),   cv::Scalar(189, 103, 148), cv::Scalar(75, 86, 140),
      cv::Scalar(194, 119, 227), cv::Scalar(34, 189, 188),  cv::Scalar(207, 190, 23)};
  return kPalette[k % kPalette.size()];
}

FigureLayout layoutTraceFigure(const config::Scenario& scenario, const std::vector<TraceRow>& rows,
                               const FigureOptions& options) {
  return layoutOf(tracksOf(scenario, rows), scenario.map, options);
}

cv::Mat drawTraceFigure(const config::Scenario& scenario, const std::vector<TraceRow>& rows,
                        const FigureOptions& options) {
  const std::vector<Track> tracks = tracksOf(scenario, rows);
  const FigureLayout layout = layoutOf(tracks, scenario.map, options);
  cv::Mat image(layout.height_px, layout.width_px, CV_8UC3, kWhite);
  drawOutside(image, layout, scenario.map);
  drawGrid(image, layout);
  drawMap(image, layout, scenario.map);

  for (const Track& track : tracks) {
    const std::optional<cv::Point> start = fixedPoint(layout.toPixel(track.spec->start_W));
    if (!start) continue;
    const double radius_px = std::max(track.spec->radius * layout.px_per_m, 1.0);
    cv::circle(image, *start, static_cast<int>(std::lround(radius_px * kSubPixel)),
               scaled(track.colour, 0.8), 1, cv::LINE_AA, kShift);
  }

  const std::vector<Disc> discs = discsOf(tracks, options.disc_period);
  if (!discs.empty()) {
    const double t_first = discs.front().t;
    const double duration = discs.back().t - t_first;
    for (const Disc& disc : discs) {
      const double shade = duration > 0.0 ? (disc.t - t_first) / duration : 1.0;
      drawDisc(image, layout.toPixel(disc.p_W), disc.radius * layout.px_per_m, disc.colour, shade);
    }
  }

  // Goals last, so a robot that reached its goal does not hide the marker.
  for (const Track& track : tracks) {
    if (!track.spec->goal_W) continue;
    const double half_px = std::max(4.0, 0.5 * track.spec->radius * layout.px_per_m);
    drawCross(image, layout.toPixel(*track.spec->goal_W), half_px, scaled(track.colour, 0.35));
  }

  const std::string title = scenario.name.empty() ? "(unnamed scenario)" : scenario.name;
  char period[64];
  std::snprintf(period, sizeof period, "   discs every %g s", options.disc_period);
  drawText(image, title + period, cv::Point(kLeftPx, 22), 0.6, 0.0);
  return image;
}

void writeTraceFigure(const std::filesystem::path& png, const config::Scenario& scenario,
                      const std::vector<TraceRow>& rows, const FigureOptions& options) {
  const cv::Mat image = drawTraceFigure(scenario, rows, options);
  // imencode, not imwrite: imwrite picks the format from the file name, and the temporary file's
  // does not end in .png.
  std::vector<uchar> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& error) {
    throw TraceFigureError(png.string() + ": cannot encode PNG: " + error.what());
  }
  if (!encoded) throw TraceFigureError(png.string() + ": cannot encode PNG");
  std::filesystem::path temporary = png;
  temporary += ".partial";
  std::error_code ignored;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) {
      std::filesystem::remove(temporary, ignored);
      throw TraceFigureError(png.string() + ": cannot write file");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, png, error);
  if (error) {
    std::filesystem::remove(temporary, ignored);
    throw TraceFigureError(png.string() +
                           ": cannot move the written file into place: " + error.message());
  }
}

std::size_t countUnknownRows(const config::Scenario& scenario, const std::vector<TraceRow>& rows) {
  std::unordered_set<int> known;
  for (const config::RobotSpec& spec : scenario.robots) known.insert(spec.id);
  return static_cast<std::size_t>(std::count_if(
      rows.begin(), rows.end(), [&](const TraceRow& row) { return !known.contains(row.id); }));
}

}  // namespace hrvo::lab
