// SPDX-License-Identifier: Apache-2.0
// FrameRenderer draws and blurs only near the robots: its frames must equal blurring the whole
// drawn frame, whatever the robots did in earlier frames.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hrvo/vision/camera_model.h"
#include "hrvo/vision/frame_renderer.h"

namespace hrvo::vision {
namespace {

CameraModel camera() {
  return CameraModel::overhead(640, 480, Eigen::Vector2d(-2.0, -2.0), Eigen::Vector2d(2.0, 2.0),
                               3.5);
}

// Robots in the middle, overlapping each other, and cut by the image's edges.
std::vector<RobotAppearance> robots(double shift) {
  std::vector<RobotAppearance> out;
  const double positions[][2] = {{0.0, 0.0}, {0.25, 0.1}, {-2.75, 0.3}, {1.0, 2.1}, {2.7, -2.0}};
  int id = 3;
  for (const auto& p : positions) {
    RobotAppearance robot;
    robot.tag_id = id;
    id += 5;
    robot.x = p[0] + shift;
    robot.y = p[1] - 0.5 * shift;
    robot.heading = 0.4 * id + shift;
    out.push_back(robot);
  }
  return out;
}

FrameStyle style(double blur_sigma) {
  FrameStyle s;
  s.floor_texture = 25.0;  // a floor that is not uniform, so a wrong blur shows
  s.blur_sigma = blur_sigma;
  s.noise_sigma = 0.0;
  return s;
}

// The frame blurred as a whole, from an unblurred rendering of the same robots.
cv::Mat blurredAsAWhole(const std::vector<RobotAppearance>& scene, const FrameRenderer& blurring) {
  FrameRenderer sharp(camera(), style(0.0));
  cv::Mat drawn;
  sharp.render(scene, drawn);
  cv::Mat expected;
  const int k = blurring.blurKernelSize();
  cv::GaussianBlur(drawn, expected, cv::Size(k, k), blurring.style().blur_sigma,
                   blurring.style().blur_sigma, cv::BORDER_REPLICATE);
  return expected;
}

TEST(FrameRenderer, BlurNearTheRobotsEqualsBlurringTheWholeFrame) {
  FrameRenderer renderer(camera(), style(0.8));
  EXPECT_EQ(renderer.blurKernelSize(), 7);
  cv::Mat frame;
  renderer.render(robots(0.0), frame);
  const cv::Mat expected = blurredAsAWhole(robots(0.0), renderer);
  // OpenCV's own blur of a sub-image differs from the whole image's by 1 grey level at some
  // pixels (another rounding path), so that is the tolerance.
  EXPECT_LE(cv::norm(frame, expected, cv::NORM_INF), 1.0);
  // Not a trivial pass: the robots are there.
  FrameRenderer empty(camera(), style(0.8));
  cv::Mat floor_only;
  empty.render({}, floor_only);
  EXPECT_GT(cv::norm(frame, floor_only, cv::NORM_INF), 100.0);
}

TEST(FrameRenderer, RobotsThatMovedLeaveNoTrace) {
  for (const double blur_sigma : {0.0, 1.5}) {
    FrameRenderer renderer(camera(), style(blur_sigma));
    cv::Mat frame;
    renderer.render(robots(0.0), frame);
    renderer.render(robots(0.6), frame);
    FrameRenderer fresh(camera(), style(blur_sigma));
    cv::Mat expected;
    fresh.render(robots(0.6), expected);
    EXPECT_EQ(cv::norm(frame, expected, cv::NORM_INF), 0.0) << "blur " << blur_sigma;
    renderer.render({}, frame);
    fresh.render({}, expected);
    EXPECT_EQ(cv::norm(frame, expected, cv::NORM_INF), 0.0) << "blur " << blur_sigma;
  }
}

TEST(FrameRenderer, GainScalesTheSceneButNotTheNoise) {
  FrameRenderer full(camera(), style(0.8));
  cv::Mat bright;
  full.render(robots(0.0), bright);
  FrameStyle dim_style = style(0.8);
  dim_style.gain = 0.2;
  FrameRenderer dim(camera(), dim_style);
  cv::Mat dark;
  dim.render(robots(0.0), dark);
  // Every pixel is the full exposure's times the gain, rounded once.
  cv::Mat expected;
  bright.convertTo(expected, CV_8U, 0.2);
  EXPECT_EQ(cv::norm(dark, expected, cv::NORM_INF), 0.0);
  double lowest = 0.0;
  double highest = 0.0;
  cv::minMaxLoc(dark, &lowest, &highest);
  EXPECT_LE(highest, 0.2 * 255.0 + 0.5);
  EXPECT_GT(highest - lowest, 30.0);  // the tags are still there, 0.2 x their contrast

  // The sensor noise is added after the gain: its size does not shrink with the light.
  dim_style.noise_sigma = 4.0;
  FrameRenderer noisy(camera(), dim_style);
  cv::Mat noisy_frame;
  noisy.render({}, noisy_frame);
  FrameRenderer clean(camera(), style(0.8));
  clean.render({}, bright);  // the floor alone
  bright.convertTo(expected, CV_8U, 0.2);
  cv::Mat difference;
  cv::subtract(noisy_frame, expected, difference, cv::noArray(), CV_64F);
  cv::Scalar mean;
  cv::Scalar sigma;
  cv::meanStdDev(difference, mean, sigma);
  EXPECT_NEAR(sigma[0], 4.0, 0.2);
}

// A 3 m x 3 m room with a 1 m x 0.6 m table in the middle.
FloorPlan room() {
  FloorPlan plan;
  plan.arena_W = std::vector<Eigen::Vector2d>{{-1.5, -1.5}, {1.5, -1.5}, {1.5, 1.5}, {-1.5, 1.5}};
  plan.obstacles_W.push_back({{-0.5, -0.3}, {0.5, -0.3}, {0.5, 0.3}, {-0.5, 0.3}});
  return plan;
}

std::uint8_t greyAt(const CameraModel& camera, const cv::Mat& frame, double x, double y) {
  const auto pixel = camera.project(Eigen::Vector3d(x, y, 0.0));
  EXPECT_TRUE(pixel);
  return frame.at<std::uint8_t>(static_cast<int>(std::lround(pixel->y())),
                                static_cast<int>(std::lround(pixel->x())));
}

TEST(FrameRenderer, PaintsTheObstaclesAndTheFloorBeyondTheWalls) {
  FrameStyle s;
  s.blur_sigma = 0.0;
  s.noise_sigma = 0.0;
  FrameRenderer renderer(camera(), s, room());
  cv::Mat frame;
  renderer.render({}, frame);
  EXPECT_EQ(greyAt(camera(), frame, 0.0, 0.0), 60);     // on the table
  EXPECT_EQ(greyAt(camera(), frame, 0.45, -0.25), 60);  // near its corner
  EXPECT_EQ(greyAt(camera(), frame, 1.0, 1.0), 150);    // the room's floor
  EXPECT_EQ(greyAt(camera(), frame, 0.0, 0.4), 150);    // just off the table
  EXPECT_EQ(greyAt(camera(), frame, 1.8, 0.0), 120);    // beyond the walls
  EXPECT_EQ(greyAt(camera(), frame, -1.6, -1.7), 120);
}

TEST(FrameRenderer, RobotsThatMovedOffAnObstacleLeaveItWhole) {
  FrameStyle s = style(0.8);
  FrameRenderer renderer(camera(), s, room());
  RobotAppearance robot;
  robot.tag_id = 5;
  cv::Mat frame;
  renderer.render(std::vector<RobotAppearance>{robot}, frame);
  EXPECT_NE(greyAt(camera(), frame, 0.0, 0.0), 60);  // the robot covers the table's middle
  renderer.render({}, frame);
  FrameRenderer fresh(camera(), s, room());
  cv::Mat expected;
  fresh.render({}, expected);
  EXPECT_EQ(cv::norm(frame, expected, cv::NORM_INF), 0.0);
}

TEST(FrameRenderer, AFloorPlanThroughADistortingLensFollowsTheProjection) {
  Intrinsics k;
  k.fx = k.fy = 500.0;
  k.cx = 319.5;
  k.cy = 239.5;
  Distortion d;
  d.k1 = -0.2;
  d.k2 = 0.05;
  const CameraModel lens(640, 480, k, d, CameraModel::lookingDown({0.0, 0.0, 3.5}));
  FrameStyle s;
  s.blur_sigma = 0.0;
  s.noise_sigma = 0.0;
  FrameRenderer renderer(lens, s, room());
  cv::Mat frame;
  renderer.render({}, frame);
  // Points 2 cm inside and outside the walls, along a whole wall: barrel distortion bends it.
  for (double t = -1.4; t <= 1.4; t += 0.2) {
    EXPECT_EQ(greyAt(lens, frame, t, 1.5 - 0.03), 150) << t;
    EXPECT_EQ(greyAt(lens, frame, t, 1.5 + 0.03), 120) << t;
  }
}

}  // namespace
}  // namespace hrvo::vision
