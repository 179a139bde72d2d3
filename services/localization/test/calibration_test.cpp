// SPDX-License-Identifier: Apache-2.0
// The extrinsic calibration on rendered images of floor tags seen by a known, tilted camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "calibration.h"
#include "hrvo/config/yaml_map.h"
#include "localization_config.h"
#include "hrvo/vision/frame_renderer.h"
#include "test_scenes.h"

namespace hrvo::localization {
namespace {

TEST(LocalizationCalibration, RecoversATiltedCameraFromFloorTags) {
  // 3.2 m up, off-centre, yawed 0.1 rad and tilted 4 degrees, with some lens distortion.
  Eigen::Isometry3d X_FloorCamera =
      vision::CameraModel::lookingDown(Eigen::Vector3d(0.3, -0.2, 3.2), 0.1);
  X_FloorCamera.linear() =
      X_FloorCamera.linear() *
      Eigen::AngleAxisd(4.0 * std::numbers::pi / 180.0, Eigen::Vector3d(1.0, 0.3, 0.0).normalized())
          .toRotationMatrix();
  const vision::Intrinsics intrinsics{600.0, 601.0, 515.0, 380.0};
  const vision::Distortion distortion{-0.05, 0.01, 0.0, 0.0, 0.0};
  const vision::CameraModel camera(1024, 768, intrinsics, distortion, X_FloorCamera);

  // A 5 x 4 target of tags on the floor (height 0), 0.8 m apart, invisible discs.
  std::vector<FloorTag> target;
  std::vector<vision::RobotAppearance> tags;
  for (int i = 0; i < 20; ++i) {
    FloorTag tag;
    tag.tag_id = 100 + i;
    const int row = i / 5;
    tag.x = -1.6 + 0.8 * (i % 5);
    tag.y = -1.2 + 0.8 * row;
    tag.heading = 0.2 * i;
    tag.height = 0.0;
    tag.size = 0.15;
    target.push_back(tag);
    tags.push_back({tag.tag_id, tag.x, tag.y, tag.heading, 0.1, 0.0, tag.size});
  }
  vision::FrameStyle style;
  style.disc_grey = style.floor_grey;
  std::vector<std::vector<vision::TagDetection>> images;
  vision::TagDetector detector;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    style.seed = seed;
    vision::FrameRenderer renderer(camera, style);
    cv::Mat frame;
    renderer.render(tags, frame);
    images.push_back(detector.detect(frame));
    EXPECT_EQ(images.back().size(), 20U);
  }
  CameraConfig intrinsics_only = test::cameraConfigOf(camera);
  intrinsics_only.X_FloorCamera = Eigen::Isometry3d::Identity();
  std::string error;
  const auto result = calibrateExtrinsics(intrinsics_only, target, images, error);
  ASSERT_TRUE(result) << error;
  const double position_error =
      (result->X_FloorCamera.translation() - X_FloorCamera.translation()).norm();
  const double angle_error =
      Eigen::AngleAxisd(result->X_FloorCamera.linear().transpose() * X_FloorCamera.linear()).angle();
  std::printf("calibration: %d tags, reprojection rms %.3f px, max %.3f px; camera position error "
              "%.2f mm, rotation error %.4f deg\n",
              result->tags_used, result->rms_error, result->max_error, 1e3 * position_error,
              angle_error * 180.0 / std::numbers::pi);
  EXPECT_EQ(result->tags_used, 60);
  EXPECT_LT(result->rms_error, 0.3);
  EXPECT_LT(position_error, 0.005);
  EXPECT_LT(angle_error * 180.0 / std::numbers::pi, 0.1);

  // The YAML block reads back through the service's own parser into the same camera.
  CameraConfig written = intrinsics_only;
  written.X_FloorCamera = result->X_FloorCamera;
  const auto map = config::YamlMap::parse(cameraYaml(written), "camera.yaml");
  const CameraConfig read = parseCameraConfig(map.map("camera"), true);
  map.finish();
  EXPECT_TRUE(read.X_FloorCamera.isApprox(result->X_FloorCamera, 1e-9));
  EXPECT_DOUBLE_EQ(read.distortion.k1, -0.05);
}

TEST(LocalizationCalibration, TooFewTagsIsAnError) {
  std::string error;
  const auto result = calibrateExtrinsics(CameraConfig{}, {FloorTag{}}, {{}}, error);
  EXPECT_FALSE(result);
  EXPECT_EQ(error, "fewer than 2 target tags detected (0)");
}

}  // namespace
}  // namespace hrvo::localization
