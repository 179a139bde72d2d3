// SPDX-License-Identifier: Apache-2.0
// The localization YAML: the shipped file, and exact messages for bad values.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "hrvo/config/scenario.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/vision/camera_model.h"
#include "localization_config.h"

namespace hrvo::localization {
namespace {

const std::string kHead = std::string("dds: {profiles_file: ") + HRVO_DDS_QOS_FILE + "}\n";
const std::string kCamera =
    "camera:\n"
    "  width: 1024\n"
    "  height: 768\n"
    "  intrinsics: {fx: 619.35, fy: 619.35, cx: 511.5, cy: 383.5}\n"
    "  position: [0.0, 0.0, 3.5]\n";
const std::string kTags = "tags:\n  - {tag_id: 1}\n";

std::string errorOf(const std::string& text) {
  try {
    (void)parseLocalizationSettings(text, "loc.yaml");
  } catch (const std::exception& error) {
    return error.what();
  }
  return "no error";
}

// The shipped file sees what the simulator's default four-corners camera sees: the camera that
// CameraModel::overhead makes for the scenario's box (starts and goals, grown by the largest
// radius and the simulator's default margin 0.5 m, from its default 3.5 m).
TEST(LocalizationConfig, FourCornersMatchesSimulatorCamera) {
  const auto settings =
      loadLocalizationSettings(std::filesystem::path(HRVO_LOCALIZATION_CONFIG_DIR) / "four_corners.yaml");
  const config::Scenario scenario =
      config::loadScenario(std::filesystem::path(HRVO_SCENARIO_DIR) / "four_corners.yaml");
  Eigen::Vector2d min_W = Eigen::Vector2d::Constant(1e300);
  Eigen::Vector2d max_W = Eigen::Vector2d::Constant(-1e300);
  double radius = 0.0;
  for (const auto& robot : scenario.robots) {
    min_W = min_W.cwiseMin(robot.start_W).cwiseMin(*robot.goal_W);
    max_W = max_W.cwiseMax(robot.start_W).cwiseMax(*robot.goal_W);
    radius = std::max(radius, robot.radius);
  }
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(radius + 0.5);
  const vision::CameraModel expected =
      vision::CameraModel::overhead(1024, 768, min_W - grow, max_W + grow, 3.5);
  const CameraConfig& camera = settings.core.camera;
  EXPECT_EQ(camera.width, expected.width());
  EXPECT_EQ(camera.height, expected.height());
  EXPECT_NEAR(camera.intrinsics.fx, expected.intrinsics().fx, 1e-9);
  EXPECT_NEAR(camera.intrinsics.fy, expected.intrinsics().fy, 1e-9);
  EXPECT_NEAR(camera.intrinsics.cx, expected.intrinsics().cx, 1e-12);
  EXPECT_NEAR(camera.intrinsics.cy, expected.intrinsics().cy, 1e-12);
  EXPECT_TRUE(camera.X_FloorCamera.isApprox(expected.X_FloorCamera(), 1e-12));
  ASSERT_EQ(settings.core.tags.size(), scenario.robots.size());
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    EXPECT_EQ(settings.core.tags[i].robot_id, scenario.robots[i].id);
    EXPECT_EQ(settings.core.tags[i].tag_id, scenario.robots[i].id);  // the simulator's default
    EXPECT_DOUBLE_EQ(settings.core.tags[i].height, 0.08);
    EXPECT_DOUBLE_EQ(settings.core.tags[i].size, 0.15);
  }
  EXPECT_EQ(settings.source.kind, SourceKind::kDds);
}

TEST(LocalizationConfig, DefaultsAndOrientation) {
  const auto settings = parseLocalizationSettings(
      kHead +
          "camera: {width: 640, height: 480, intrinsics: {fx: 500, fy: 500, cx: 319.5, cy: 239.5},"
          " position: [1, 2, 3], orientation: [0, 1, 0, 0]}\n" +
          kTags,
      "loc.yaml");
  EXPECT_EQ(settings.core.detector.min_white_black_diff, 15);
  EXPECT_EQ(settings.core.rules.max_hamming, 1);
  EXPECT_EQ(settings.core.rules.min_decision_margin, 5.0);
  EXPECT_EQ(settings.core.rules.min_relative_margin, 0.3);
  EXPECT_EQ(settings.core.tags[0].robot_id, 1);
  // 180 degrees about x: the camera looks straight down (z_C = -z_W).
  EXPECT_NEAR(settings.core.camera.X_FloorCamera.linear().col(2).z(), -1.0, 1e-12);
}

TEST(LocalizationConfig, ExactMessages) {
  EXPECT_EQ(errorOf(kHead +
                    "camera: {width: 1024, height: 768, intrinsics: {fx: .nan, fy: 1, cx: 0, cy: 0},"
                    " position: [0, 0, 3]}\n" + kTags),
            "loc.yaml: camera.intrinsics.fx: must be finite (got '.nan')");
  EXPECT_EQ(errorOf(kHead +
                    "camera: {width: 1024, height: 768, intrinsics: {fx: 1, fy: 1, cx: 0, cy: 0},"
                    " distortion: {k1: .nan}, position: [0, 0, 3]}\n" + kTags),
            "loc.yaml: camera.distortion.k1: must be finite (got '.nan')");
  EXPECT_EQ(errorOf(kHead +
                    "camera: {width: 1024, height: 768, intrinsics: {fx: 1, fy: 1, cx: 0, cy: 0},"
                    " position: [0, .nan, 3]}\n" + kTags),
            "loc.yaml: camera.position[1]: must be finite (got '.nan')");
  EXPECT_EQ(errorOf(kHead +
                    "camera: {width: 1024, height: 768, intrinsics: {fx: 1, fy: 1, cx: 0, cy: 0},"
                    " position: [0, 0, -3]}\n" + kTags),
            "loc.yaml: camera.position: z must be > 0 (above the floor) (got '[0, 0, -3]')");
  EXPECT_EQ(errorOf(kHead + kCamera + "tags:\n  - {tag_id: 1}\n  - {tag_id: 1, robot_id: 2}\n"),
            "loc.yaml: tags[1].tag_id: duplicate tag id (got '1')");
  EXPECT_EQ(errorOf(kHead + kCamera + "tags:\n  - {tag_id: 1}\n  - {tag_id: 2, robot_id: 1}\n"),
            "loc.yaml: tags[1].robot_id: duplicate robot id (got '1')");
  EXPECT_EQ(errorOf(kHead + kCamera + "tags:\n  - {tag_id: 587}\n"),
            "loc.yaml: tags[0].tag_id: must be an integer in [0, 586] (got '587')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {max_hamming: 3}\n"),
            "loc.yaml: detector.max_hamming: must be an integer in [0, 2] (got '3')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "filter: {lost_after: 0}\n"),
            "loc.yaml: filter.lost_after: must be > 0 (got '0')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "filter: {lost_afterr: 1}\n"),
            "loc.yaml: filter.lost_afterr: unknown key (got '1')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "source: {kind: file}\n"),
            "loc.yaml: source.path: missing required key");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "source: {kind: usb}\n"),
            "loc.yaml: source.kind: must be one of dds, camera, file (got 'usb')");
  EXPECT_EQ(errorOf(kHead + kCamera + "tags:\n  - {tag_id: 1, height: 4}\n"),
            "loc.yaml: tags[0].height: must be below the camera (got '4')");
  EXPECT_EQ(errorOf(kHead + kCamera),
            "loc.yaml: tags: missing required key");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "scan: {bands: 0}\n"),
            "loc.yaml: scan.bands: must be an integer in [1, 64] (got '0')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "scan: {window_margin: -0.1}\n"),
            "loc.yaml: scan.window_margin: must be in (0, 10] (got '-0.1')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "scan: {windows: yes}\n"),
            "loc.yaml: scan.windows: expected true or false (got 'yes')");
}

TEST(LocalizationConfig, MarginRule) {
  const auto settings = parseLocalizationSettings(
      kHead + kCamera + kTags + "detector: {min_decision_margin: 12, min_relative_margin: 0.45}\n",
      "loc.yaml");
  EXPECT_EQ(settings.core.rules.min_decision_margin, 12.0);
  EXPECT_EQ(settings.core.rules.min_relative_margin, 0.45);
  // The shipped file: the floor lowered from the fixed 30 of old, the relative rule on.
  const auto shipped = loadLocalizationSettings(HRVO_LOCALIZATION_CONFIG_DIR "/four_corners.yaml");
  EXPECT_EQ(shipped.core.rules.min_decision_margin, 5.0);
  EXPECT_EQ(shipped.core.rules.min_relative_margin, 0.3);
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {min_relative_margin: 1.5}\n"),
            "loc.yaml: detector.min_relative_margin: must be in [0, 1] (got '1.5')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {min_relative_margin: -0.1}\n"),
            "loc.yaml: detector.min_relative_margin: must be in [0, 1] (got '-0.1')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {min_relative_margin: .nan}\n"),
            "loc.yaml: detector.min_relative_margin: must be finite (got '.nan')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {min_relative_margin: high}\n"),
            "loc.yaml: detector.min_relative_margin: expected a number (got 'high')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {min_decision_margin: 300}\n"),
            "loc.yaml: detector.min_decision_margin: must be in [0, 255] (got '300')");
  EXPECT_EQ(errorOf(kHead + kCamera + kTags + "detector: {min_decision_margin: -1}\n"),
            "loc.yaml: detector.min_decision_margin: must be in [0, 255] (got '-1')");
}

TEST(LocalizationConfig, ScanSettings) {
  const auto settings = parseLocalizationSettings(
      kHead + kCamera + kTags + "scan: {windows: false, bands: 12, window_margin: 0.2}\n",
      "loc.yaml");
  EXPECT_FALSE(settings.core.scan.windows);
  EXPECT_EQ(settings.core.scan.bands, 12);
  EXPECT_DOUBLE_EQ(settings.core.scan.window_margin, 0.2);
  const auto defaults = parseLocalizationSettings(kHead + kCamera + kTags, "loc.yaml");
  EXPECT_TRUE(defaults.core.scan.windows);
  EXPECT_EQ(defaults.core.scan.bands, 8);
}

}  // namespace
}  // namespace hrvo::localization
