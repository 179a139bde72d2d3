// SPDX-License-Identifier: Apache-2.0
// Frames of known poses, rendered with blur and noise, then detected with libapriltag: every tag
// is found once, with its corners where the camera model projects them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <opencv2/core.hpp>

#include "hrvo/vision/camera_model.h"
#include "hrvo/vision/frame_renderer.h"
#include "hrvo/vision/tag_detector.h"

namespace hrvo::vision {
namespace {

// A 4 x 4 grid of robots, 1 m apart, headings spread over the circle, tag ids not equal to
// the index.
std::vector<RobotAppearance> gridOfRobots(int tag_id_base) {
  std::vector<RobotAppearance> robots;
  for (int i = 0; i < 16; ++i) {
    RobotAppearance robot;
    robot.tag_id = tag_id_base + 7 * i;
    robot.x = -1.5 + (i % 4) + 0.05 * std::sin(i);
    // NOLINTNEXTLINE(bugprone-integer-division): i / 4 is the row, on purpose.
    robot.y = -1.5 + (i / 4) + 0.05 * std::cos(i);
    robot.heading = -std::numbers::pi + 2.0 * std::numbers::pi * i / 16.0 + 0.1;
    robots.push_back(robot);
  }
  return robots;
}

// Largest distance between a detected corner and the projection of the true corner.
struct CornerErrors {
  double max = 0.0;
  double mean = 0.0;
};

CornerErrors checkDetections(const std::vector<RobotAppearance>& robots,
                             const std::vector<TagDetection>& detections,
                             const CameraModel& camera) {
  CornerErrors errors;
  int count = 0;
  EXPECT_EQ(detections.size(), robots.size());
  for (const RobotAppearance& robot : robots) {
    const auto found = std::find_if(detections.begin(), detections.end(),
                                    [&](const TagDetection& d) { return d.id == robot.tag_id; });
    if (found == detections.end()) {
      ADD_FAILURE() << "tag " << robot.tag_id << " not detected";
      continue;
    }
    EXPECT_EQ(found->hamming, 0);
    const Eigen::Isometry3d X_FloorTag =
        TagRenderer::poseOnRobot(robot.x, robot.y, robot.heading, robot.height);
    const std::array<Eigen::Vector3d, 4> corners_T = tagCornersLocal(robot.tag_size);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto expected = camera.project(X_FloorTag * corners_T[k]);
      EXPECT_TRUE(expected);
      if (!expected) continue;
      const double error = (found->corners[k] - *expected).norm();
      EXPECT_LT(error, 0.5) << "tag " << robot.tag_id << " corner " << k;
      errors.max = std::max(errors.max, error);
      errors.mean += error;
      ++count;
    }
    const auto centre = camera.project(X_FloorTag.translation());
    EXPECT_LT((found->centre - *centre).norm(), 0.5) << "tag " << robot.tag_id;
  }
  if (count > 0) errors.mean /= count;
  return errors;
}

TEST(VisionRenderDetect, EveryTagAtItsProjectedCornersWithBlurAndNoise) {
  const CameraModel camera = CameraModel::overhead(1024, 768, Eigen::Vector2d(-2.2, -2.2),
                                                   Eigen::Vector2d(2.2, 2.2), 3.5);
  FrameStyle style;
  style.noise_sigma = 2.0;
  style.blur_sigma = 0.8;
  FrameRenderer renderer(camera, style);
  TagDetector detector;
  const std::vector<RobotAppearance> robots = gridOfRobots(3);
  cv::Mat frame;
  CornerErrors worst;
  for (int repeat = 0; repeat < 3; ++repeat) {  // three noise draws
    renderer.render(robots, frame);
    ASSERT_EQ(frame.cols, 1024);
    ASSERT_EQ(frame.rows, 768);
    const CornerErrors errors = checkDetections(robots, detector.detect(frame), camera);
    worst.max = std::max(worst.max, errors.max);
    worst.mean = std::max(worst.mean, errors.mean);
  }
  std::printf("corner error vs projection: mean %.3f px, max %.3f px\n", worst.mean, worst.max);
}

TEST(VisionRenderDetect, LensDistortionAndTexturedFloor) {
  const CameraModel camera(1024, 768, Intrinsics{640.0, 640.0, 515.0, 380.0},
                           Distortion{-0.06, 0.008, 0.0005, -0.0003, 0.0},
                           CameraModel::lookingDown(Eigen::Vector3d(0.1, -0.05, 3.4), 0.2));
  FrameStyle style;
  style.floor_texture = 12.0;
  FrameRenderer renderer(camera, style);
  TagDetector detector;
  const std::vector<RobotAppearance> robots = gridOfRobots(100);
  cv::Mat frame;
  renderer.render(robots, frame);
  const CornerErrors errors = checkDetections(robots, detector.detect(frame), camera);
  std::printf("with distortion: mean %.3f px, max %.3f px\n", errors.mean, errors.max);
}

TEST(VisionRenderDetect, TiltedCameraSeesTagsInPerspective) {
  // 14 degrees off vertical: from y = -0.8 m, tilted about the image x axis towards +y.
  Eigen::Isometry3d X_FloorCamera = CameraModel::lookingDown(Eigen::Vector3d(0.0, -0.8, 3.4));
  X_FloorCamera.linear() =
      X_FloorCamera.linear() * Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const CameraModel camera(1024, 768, Intrinsics{600.0, 600.0, 511.5, 383.5}, Distortion{},
                           X_FloorCamera);
  FrameRenderer renderer(camera);
  TagDetector detector;
  const std::vector<RobotAppearance> robots = gridOfRobots(0);
  cv::Mat frame;
  renderer.render(robots, frame);
  checkDetections(robots, detector.detect(frame), camera);
}

TEST(VisionRenderDetect, EmptyFloorHasNoDetections) {
  const CameraModel camera = CameraModel::overhead(1024, 768, Eigen::Vector2d(-2, -2),
                                                   Eigen::Vector2d(2, 2), 3.5);
  FrameRenderer renderer(camera);
  TagDetector detector;
  cv::Mat frame;
  renderer.render({}, frame);
  EXPECT_TRUE(detector.detect(frame).empty());
}

TEST(VisionRenderDetect, RenderingIsDeterministicForASeed) {
  const CameraModel camera = CameraModel::overhead(1024, 768, Eigen::Vector2d(-2, -2),
                                                   Eigen::Vector2d(2, 2), 3.5);
  const std::vector<RobotAppearance> robots = gridOfRobots(5);
  FrameRenderer a(camera);
  FrameRenderer b(camera);
  cv::Mat frame_a;
  cv::Mat frame_b;
  a.render(robots, frame_a);
  b.render(robots, frame_b);
  EXPECT_EQ(cv::norm(frame_a, frame_b, cv::NORM_INF), 0.0);
  a.render(robots, frame_a);
  EXPECT_GT(cv::norm(frame_a, frame_b, cv::NORM_INF), 0.0);  // fresh noise per frame
}

TEST(VisionRenderDetect, DetectorLeavesTheImageUntouchedWhenItWouldBlurInPlace) {
  const CameraModel camera = CameraModel::overhead(1024, 768, Eigen::Vector2d(-2, -2),
                                                   Eigen::Vector2d(2, 2), 3.5);
  FrameRenderer renderer(camera);
  cv::Mat frame;
  const std::vector<RobotAppearance> robots = gridOfRobots(0);
  renderer.render(robots, frame);
  const cv::Mat before = frame.clone();
  TagDetectorParams params;
  params.quad_decimate = 1.0F;
  params.quad_sigma = 0.8F;
  TagDetector detector(params);
  EXPECT_EQ(detector.detect(frame).size(), robots.size());
  EXPECT_EQ(cv::norm(frame, before, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace hrvo::vision
