// SPDX-License-Identifier: Apache-2.0
#include "hrvo/lab/trace_figure.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

namespace hrvo::lab {
namespace {

config::RobotSpec robot(int id, Eigen::Vector2d start_W, std::optional<Eigen::Vector2d> goal_W) {
  config::RobotSpec spec;
  spec.id = id;
  spec.start_W = std::move(start_W);
  spec.goal_W = std::move(goal_W);
  spec.radius = 0.17;
  return spec;
}

// Rows every 0.05 s (so 1.25 s multiples are hit exactly) for t in [0, duration].
void addStraightRun(std::vector<TraceRow>& rows, int id, const Eigen::Vector2d& start_W,
                    Eigen::Vector2d v_W, double duration) {
  for (int i = 0; i / 20.0 <= duration + 1e-9; ++i) {
    const double t = i / 20.0;
    const Eigen::Vector2d p_W = start_W + t * v_W;
    rows.push_back({t, id, p_W.x(), p_W.y(), std::atan2(v_W.y(), v_W.x()), v_W.x(), v_W.y()});
  }
}

// Robot 1 drives +x from (0, 0) to its goal (4, 0); robot 2 drives +y from (0, 3) and stops short
// of its goal (2, 6); robot 3 has no rows; obstacle 9 drifts -x along y = 2; id 42 is unknown.
struct SyntheticRun {
  config::Scenario scenario;
  std::vector<TraceRow> rows;
};

SyntheticRun twoRobotRun() {
  SyntheticRun run;
  run.scenario.name = "two robots";
  run.scenario.robots = {robot(1, {0, 0}, Eigen::Vector2d(4, 0)),
                         robot(2, {0, 3}, Eigen::Vector2d(2, 6)),
                         robot(3, {3, 4}, Eigen::Vector2d(4, 5)), robot(9, {4, 2}, std::nullopt)};
  run.scenario.robots[3].cooperative = false;
  run.scenario.robots[3].velocity_W = Eigen::Vector2d(-0.6, 0);
  addStraightRun(run.rows, 1, {0, 0}, {0.8, 0}, 5.0);
  addStraightRun(run.rows, 2, {0, 3}, {0, 0.5}, 5.0);
  addStraightRun(run.rows, 9, {4, 2}, {-0.6, 0}, 5.0);
  return run;
}

cv::Vec3b pixelAt(const cv::Mat& image, const cv::Point2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)),
                             static_cast<int>(std::lround(p.x)));
}

cv::Vec3b hsvOf(const cv::Vec3b& bgr) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2]));
  cv::cvtColor(pixel, pixel, cv::COLOR_BGR2HSV);
  return pixel.at<cv::Vec3b>(0, 0);
}

cv::Vec3b hsvOf(const cv::Scalar& bgr) {
  return hsvOf(cv::Vec3b(cv::saturate_cast<uchar>(bgr[0]), cv::saturate_cast<uchar>(bgr[1]),
                         cv::saturate_cast<uchar>(bgr[2])));
}

// Tinted (blended with white or grey) and darkened shades of a colour keep its hue.
bool sameHue(const cv::Vec3b& hsv, const cv::Vec3b& reference_hsv) {
  const int difference = std::abs(static_cast<int>(hsv[0]) - static_cast<int>(reference_hsv[0]));
  return hsv[1] >= 40 && std::min(difference, 180 - difference) <= 6;
}

bool hasHueOf(const cv::Vec3b& bgr, const cv::Scalar& base) {
  return sameHue(hsvOf(bgr), hsvOf(base));
}

cv::Mat hsvImage(const cv::Mat& bgr) {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  return hsv;
}

int brightness(const cv::Vec3b& bgr) { return bgr[0] + bgr[1] + bgr[2]; }

double distanceToSegment(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return cv::norm(p - (a + s * ab));
}

TEST(TraceFigure, DrawsRobotOneAtEachDiscTimeAndNowhereElse) {
  const SyntheticRun run = twoRobotRun();
  const cv::Mat image = drawTraceFigure(run.scenario, run.rows);
  const FigureLayout layout = layoutTraceFigure(run.scenario, run.rows);
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, 800);
  ASSERT_EQ(image.rows, layout.height_px);
  const cv::Scalar blue = robotColour(0);
  const cv::Vec3b blue_hsv = hsvOf(blue);

  // Discs at t = 0, 1.25, 2.5, 3.75, 5 s: x = 0.8 t = 0, 1, 2, 3, 4 m.
  for (double x : {0.0, 1.0, 2.0, 3.0, 4.0}) {
    EXPECT_TRUE(hasHueOf(pixelAt(image, layout.toPixel({x, 0.0})), blue)) << "x = " << x;
  }
  // Half-way between two discs (x = 0.5 m, the disc edges at 0.17 and 0.83 m): no disc.
  for (double x : {0.5, 1.5, 2.5, 3.5}) {
    EXPECT_FALSE(hasHueOf(pixelAt(image, layout.toPixel({x, 0.0})), blue)) << "x = " << x;
  }
  // Robot 1's colour lies within one radius (plus anti-aliasing) of its path and nowhere else.
  const cv::Point2d a = layout.toPixel({0.0, 0.0});
  const cv::Point2d b = layout.toPixel({4.0, 0.0});
  const double reach_px = 0.17 * layout.px_per_m + 3.0;
  const cv::Mat hsv = hsvImage(image);
  int coloured = 0;
  for (int row = 0; row < image.rows; ++row) {
    for (int col = 0; col < image.cols; ++col) {
      if (!sameHue(hsv.at<cv::Vec3b>(row, col), blue_hsv)) continue;
      ++coloured;
      ASSERT_LE(distanceToSegment(cv::Point2d(col, row), a, b), reach_px)
          << "robot 1's colour at column " << col << ", row " << row;
    }
  }
  EXPECT_GT(coloured, 5 * 0.17 * 0.17 * layout.px_per_m * layout.px_per_m);  // five discs' worth
}

TEST(TraceFigure, LaterDiscsAreDarker) {
  const SyntheticRun run = twoRobotRun();
  const cv::Mat image = drawTraceFigure(run.scenario, run.rows);
  const FigureLayout layout = layoutTraceFigure(run.scenario, run.rows);
  // Robot 2's discs at t = 0, 1.25, ..., 5 s: y = 3 + 0.5 t.
  int previous = 3 * 256;
  for (double t : {0.0, 1.25, 2.5, 3.75, 5.0}) {
    const cv::Vec3b pixel = pixelAt(image, layout.toPixel({0.0, 3.0 + 0.5 * t}));
    EXPECT_TRUE(hasHueOf(pixel, robotColour(1))) << "t = " << t;
    EXPECT_LT(brightness(pixel), previous - 40) << "t = " << t;
    previous = brightness(pixel);
  }
  // First light, last dark.
  EXPECT_GT(brightness(pixelAt(image, layout.toPixel({0.0, 3.0}))), 550);
  EXPECT_LT(brightness(pixelAt(image, layout.toPixel({0.0, 5.5}))), 350);
}

TEST(TraceFigure, MarksGoalsAndStartsOfRobotsWithoutRows) {
  const SyntheticRun run = twoRobotRun();
  const cv::Mat image = drawTraceFigure(run.scenario, run.rows);
  const FigureLayout layout = layoutTraceFigure(run.scenario, run.rows);
  // Robot 2 never reaches (2, 6): only the cross is there.
  const cv::Vec3b goal2 = pixelAt(image, layout.toPixel({2.0, 6.0}));
  EXPECT_TRUE(hasHueOf(goal2, robotColour(1)));
  EXPECT_LT(brightness(goal2), 450);
  // Robot 3 has no rows: its goal cross and its start outline, and no disc at its start.
  const cv::Vec3b goal3 = pixelAt(image, layout.toPixel({4.0, 5.0}));
  EXPECT_TRUE(hasHueOf(goal3, robotColour(2)));
  EXPECT_LT(brightness(goal3), 450);
  EXPECT_FALSE(hasHueOf(pixelAt(image, layout.toPixel({3.0, 4.0})), robotColour(2)));
  const cv::Point2d rim = layout.toPixel({3.0 + 0.17, 4.0});
  bool outlined = false;
  for (int dx = -1; dx <= 1; ++dx) {
    outlined = outlined || hasHueOf(pixelAt(image, rim + cv::Point2d(dx, 0)), robotColour(2));
  }
  EXPECT_TRUE(outlined);
}

TEST(TraceFigure, ObstaclesAreGrey) {
  const SyntheticRun run = twoRobotRun();
  const cv::Mat image = drawTraceFigure(run.scenario, run.rows);
  const FigureLayout layout = layoutTraceFigure(run.scenario, run.rows);
  const cv::Vec3b first = pixelAt(image, layout.toPixel({4.0, 2.0}));
  const cv::Vec3b last = pixelAt(image, layout.toPixel({1.0, 2.0}));
  EXPECT_LT(hsvOf(first)[1], 20);
  EXPECT_LT(hsvOf(last)[1], 20);
  EXPECT_LT(brightness(first), 700);  // not the white background
  EXPECT_LT(brightness(last), 400);
}

TEST(TraceFigure, DrawsTheStaticMapUnderTheTraces) {
  SyntheticRun run = twoRobotRun();
  // A room wider than the robots' runs (its walls must widen the view) and a table at (2, 1.5).
  run.scenario.map.arena = arena::Polygon{{-1.5, -1.0}, {6.5, -1.0}, {6.5, 7.0}, {-1.5, 7.0}};
  run.scenario.map.obstacles.push_back({{1.6, 1.2}, {2.4, 1.2}, {2.4, 1.8}, {1.6, 1.8}});
  const cv::Mat image = drawTraceFigure(run.scenario, run.rows);
  const FigureLayout layout = layoutTraceFigure(run.scenario, run.rows);
  EXPECT_LE(layout.min_W.x(), -1.5);
  EXPECT_GE(layout.max_W.x(), 6.5);
  EXPECT_LE(layout.min_W.y(), -1.0);
  EXPECT_GE(layout.max_W.y(), 7.0);
  // Inside the table: grey, darker than the floor, no robot's colour.
  const cv::Vec3b table = pixelAt(image, layout.toPixel({2.1, 1.35}));
  EXPECT_EQ(table, cv::Vec3b(170, 170, 170));
  // The floor in the room is white; beyond the walls, light grey; on a wall, dark.
  EXPECT_EQ(pixelAt(image, layout.toPixel({5.7, 0.5})), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(pixelAt(image, layout.toPixel({layout.max_W.x() - 0.05, 3.3})),
            cv::Vec3b(236, 236, 236));
  const cv::Vec3b below = pixelAt(image, layout.toPixel({3.3, -1.25}));
  EXPECT_EQ(below, cv::Vec3b(236, 236, 236));
  EXPECT_LT(brightness(pixelAt(image, layout.toPixel({3.3, -1.0}))), 3 * 150);
  EXPECT_LT(brightness(pixelAt(image, layout.toPixel({-1.5, 3.3}))), 3 * 150);

  // Without a map, the same point of the table is background.
  const SyntheticRun bare = twoRobotRun();
  const cv::Mat plain = drawTraceFigure(bare.scenario, bare.rows);
  const FigureLayout plain_layout = layoutTraceFigure(bare.scenario, bare.rows);
  EXPECT_GT(brightness(pixelAt(plain, plain_layout.toPixel({2.1, 1.35}))), 3 * 220);
}

TEST(TraceFigure, WorldXGoesRightAndYGoesUp) {
  // One robot driving +x +y; read from the pixels alone where its early (light) and late (dark)
  // discs are.
  config::Scenario scenario;
  scenario.robots = {robot(1, {0, 0}, Eigen::Vector2d(3, 2))};
  std::vector<TraceRow> rows;
  addStraightRun(rows, 1, {0, 0}, {0.6, 0.4}, 5.0);
  const cv::Mat image = drawTraceFigure(scenario, rows);
  cv::Point2d light_sum, dark_sum;
  int light = 0;
  int dark = 0;
  const cv::Mat hsv = hsvImage(image);
  const cv::Vec3b blue = hsvOf(robotColour(0));
  for (int row = 0; row < image.rows; ++row) {
    for (int col = 0; col < image.cols; ++col) {
      const auto& pixel = image.at<cv::Vec3b>(row, col);
      if (!sameHue(hsv.at<cv::Vec3b>(row, col), blue)) continue;
      if (brightness(pixel) > 550) light_sum += cv::Point2d(col, row), ++light;
      if (brightness(pixel) < 300) dark_sum += cv::Point2d(col, row), ++dark;
    }
  }
  ASSERT_GT(light, 0);
  ASSERT_GT(dark, 0);
  EXPECT_GT(dark_sum.x / dark, light_sum.x / light + 50);  // later is to the right
  EXPECT_LT(dark_sum.y / dark, light_sum.y / light - 50);  // later is higher: smaller rows
}

TEST(TraceFigure, UnknownIdsAreSkipped) {
  SyntheticRun run = twoRobotRun();
  const FigureLayout without = layoutTraceFigure(run.scenario, run.rows);
  const cv::Mat image_without = drawTraceFigure(run.scenario, run.rows);
  addStraightRun(run.rows, 42, {10, 10}, {1, 1}, 2.0);
  const FigureLayout with = layoutTraceFigure(run.scenario, run.rows);
  EXPECT_EQ(countUnknownRows(run.scenario, run.rows), 41U);
  EXPECT_EQ(with.height_px, without.height_px);
  EXPECT_EQ(with.min_W, without.min_W);
  EXPECT_EQ(cv::norm(drawTraceFigure(run.scenario, run.rows), image_without, cv::NORM_INF), 0.0);
}

TEST(TraceFigure, HeightFollowsTheAspectWithinBounds) {
  config::Scenario scenario;
  scenario.robots = {robot(1, {0, 0}, Eigen::Vector2d(0, 100))};
  EXPECT_EQ(drawTraceFigure(scenario, {}).rows, 1600);  // clamped to 2 * width
  scenario.robots = {robot(1, {0, 0}, Eigen::Vector2d(100, 0))};
  EXPECT_EQ(drawTraceFigure(scenario, {}).rows, 46 + 150 + 40);  // the smallest plot
  scenario.robots = {robot(1, {0, 0}, Eigen::Vector2d(4, 4))};
  const FigureLayout square = layoutTraceFigure(scenario, {});
  EXPECT_EQ(square.height_px - 46 - 40, 800 - 48 - 16);  // one scale on both axes
  FigureOptions narrow;
  narrow.width_px = 400;
  EXPECT_EQ(drawTraceFigure(scenario, {}, narrow).cols, 400);
}

TEST(TraceFigure, DegenerateInputsStillRender) {
  config::Scenario empty;
  const cv::Mat nothing = drawTraceFigure(empty, {});
  EXPECT_EQ(nothing.cols, 800);
  EXPECT_GT(nothing.rows, 0);
  // Finite but absurd positions: drawn or dropped, never a crash or a hang.
  config::Scenario scenario;
  scenario.robots = {robot(1, {0, 0}, std::nullopt)};
  const std::vector<TraceRow> rows = {{0, 1, 1e300, -1e300, 0, 0, 0},
                                      {1, 1, -1.7e308, 1.7e308, 0, 0, 0},
                                      {1, 1, 1.7e308, -1.7e308, 0, 0, 0}};
  EXPECT_EQ(drawTraceFigure(scenario, rows).cols, 800);
}

class WriteTraceFigure : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        std::filesystem::temp_directory_path() / ("lab_figure_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::filesystem::path folder_;
};

TEST_F(WriteTraceFigure, WritesAPngThatReadsBack) {
  const SyntheticRun run = twoRobotRun();
  const std::filesystem::path png = folder_ / "trace.png";
  writeTraceFigure(png, run.scenario, run.rows);
  const cv::Mat back = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, 800);
  EXPECT_EQ(back.rows, layoutTraceFigure(run.scenario, run.rows).height_px);
  EXPECT_EQ(cv::norm(back, drawTraceFigure(run.scenario, run.rows), cv::NORM_INF), 0.0);
  EXPECT_FALSE(std::filesystem::exists(folder_ / "trace.png.partial"));
}

TEST_F(WriteTraceFigure, UnwritablePathThrowsNamingIt) {
  const SyntheticRun run = twoRobotRun();
  const std::filesystem::path png = folder_ / "no_such_folder" / "trace.png";
  try {
    writeTraceFigure(png, run.scenario, run.rows);
    FAIL() << "no error";
  } catch (const TraceFigureError& error) {
    EXPECT_EQ(std::string(error.what()), png.string() + ": cannot write file");
  }
  // A folder in the way of the file: the rename fails, and the temporary file is removed.
  std::filesystem::create_directories(folder_ / "taken.png" / "inside");
  EXPECT_THROW(writeTraceFigure(folder_ / "taken.png", run.scenario, run.rows), TraceFigureError);
  EXPECT_FALSE(std::filesystem::exists(folder_ / "taken.png.partial"));
}

}  // namespace
}  // namespace hrvo::lab
