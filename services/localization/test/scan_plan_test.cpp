// SPDX-License-Identifier: Apache-2.0
// Detection in windows around the tracks and one band per frame (ScanConfig): the areas cover
// what they must, a tag is found once however the areas overlap, and a tracker using them gives
// the same states as one detecting whole frames, re-finds a robot that jumped and finds one that
// appears.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "localization_core.h"
#include "scan_plan.h"
#include "test_scenes.h"

namespace hrvo::localization {
namespace {

using test::at;
using test::configWithTags;
using test::gridScene;
using test::simulatorCamera;
using test::viewOf;

constexpr double kOuter = 0.1875;  // printed square of a 0.15 m tag36h11 tag
constexpr double kTagHeight = 0.08;

vision::FrameStyle labStyle() {
  vision::FrameStyle style;
  style.noise_sigma = 2.0;
  style.blur_sigma = 0.8;
  return style;
}

TEST(ScanPlanner, BandsCoverTheImageAndOverlapByATagsHeight) {
  const vision::CameraModel camera = simulatorCamera();
  ScanConfig config;
  config.bands = 5;
  ScanPlanner planner(camera, config, {.outer_size = kOuter, .height = kTagHeight});
  // A 0.1875 m square's diagonal seen from 3.42 m with f = 177 px/m... at least its pixels.
  const double pixels_per_metre = camera.intrinsics().fx / (3.5 - kTagHeight);
  EXPECT_GE(planner.bandOverlap(), std::ceil(std::sqrt(2.0) * kOuter * pixels_per_metre));
  int covered_to = 0;
  for (int k = 0; k < config.bands; ++k) {
    const cv::Rect band = planner.band(k);
    EXPECT_EQ(band.x, 0);
    EXPECT_EQ(band.width, camera.width());
    EXPECT_LE(band.y, covered_to) << "gap before band " << k;
    EXPECT_TRUE((band & planner.wholeImage()) == band);
    // Any tag whose top row is in this band's own rows lies whole in it.
    const int own_end = (k + 1) * camera.height() / config.bands;
    EXPECT_GE(band.y + band.height, std::min(own_end + planner.bandOverlap(), camera.height()));
    covered_to = band.y + band.height;
  }
  EXPECT_EQ(covered_to, camera.height());
}

bool inSome(const std::vector<cv::Rect>& areas, const cv::Rect& rect) {
  return std::any_of(areas.begin(), areas.end(),
                     [&](const cv::Rect& area) { return (area & rect) == rect; });
}

TEST(ScanPlanner, AreasHoldThePredictedTagsWithTheirMarginAndTheBandsTakeTurns) {
  const vision::CameraModel camera = simulatorCamera();
  ScanConfig config;
  config.bands = 3;
  config.window_margin = 0.1;
  ScanPlanner planner(camera, config, {.outer_size = kOuter, .height = kTagHeight});
  const std::vector<PredictedTag> tags = {
      {Eigen::Vector2d(0.3, -0.4), kTagHeight, kOuter},
      {Eigen::Vector2d(-1.2, 1.0), kTagHeight, kOuter},
      {Eigen::Vector2d(2.1, 2.1), kTagHeight, kOuter},    // at the image's corner: clipped
      {Eigen::Vector2d(30.0, 0.0), kTagHeight, kOuter}};  // far outside: no window
  const double reach = 0.5 * std::sqrt(2.0) * kOuter + config.window_margin;
  for (int frame = 0; frame < 4; ++frame) {
    const std::vector<cv::Rect> areas = planner.plan(tags);
    ASSERT_FALSE(areas.empty());
    EXPECT_TRUE(inSome(areas, planner.band(frame % 3))) << "frame " << frame;
    double covered = 0.0;
    for (const cv::Rect& area : areas) {
      EXPECT_TRUE((area & planner.wholeImage()) == area);
      covered += area.area();
    }
    // Not the whole image: the point of windows.
    EXPECT_LT(covered, 0.5 * camera.width() * camera.height());
    // Every point within a tag's half-diagonal plus the margin is in an area.
    for (std::size_t i = 0; i < 3; ++i) {
      for (double angle = 0.0; angle < 6.3; angle += 0.1) {
        const Eigen::Vector3d p(tags[i].p_W.x() + reach * std::cos(angle),
                                tags[i].p_W.y() + reach * std::sin(angle), kTagHeight);
        const Eigen::Vector2d pixel = *camera.project(p);
        const cv::Rect point(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()), 1, 1);
        if ((point & planner.wholeImage()).empty()) continue;  // clipped away
        EXPECT_TRUE(inSome(areas, point)) << "tag " << i << " angle " << angle;
      }
    }
  }
}

TEST(ScanPlanner, AreasThatWouldCoverMostOfTheImageBecomeTheWholeImage) {
  const vision::CameraModel camera = simulatorCamera();
  ScanPlanner planner(camera, ScanConfig{}, {.outer_size = kOuter, .height = kTagHeight});
  std::vector<PredictedTag> crowd;
  for (double x = -2.0; x <= 2.0; x += 0.5) {
    for (double y = -2.0; y <= 2.0; y += 0.5) crowd.push_back({Eigen::Vector2d(x, y), kTagHeight, kOuter});
  }
  EXPECT_EQ(planner.plan(crowd), std::vector<cv::Rect>{planner.wholeImage()});
}

TEST(DetectInAreas, ATagInOverlappingAreasIsFoundOnceWithTheWholeImagesCorners) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle());
  const std::vector<vision::RobotAppearance> robots = gridScene(16, 3);
  cv::Mat frame;
  renderer.render(robots, frame);
  vision::TagDetector detector;
  const std::vector<vision::TagDetection> whole = detector.detect(frame);
  ASSERT_EQ(whole.size(), 16U);

  // Around tag 5: two windows that overlap, and the whole image on top. Their origins are
  // aligned as the planner aligns them (off the alignment, corners move by 0.1-0.2 px).
  const Eigen::Vector2d c = whole[5].centre;
  const int align = ScanPlanner::alignmentFor(vision::TagDetectorParams{});
  const auto aligned = [&](double value) { return static_cast<int>(value) / align * align; };
  const cv::Rect a(aligned(c.x() - 60), aligned(c.y() - 50), 110, 100);
  const cv::Rect b(aligned(c.x() - 40), aligned(c.y() - 45), 100, 95);
  ASSERT_NE(a, b);
  const std::vector<cv::Rect> areas = {a, b, cv::Rect(0, 0, frame.cols, frame.rows)};
  const std::vector<vision::TagDetection> found = detectInAreas(detector, frame, areas);
  ASSERT_EQ(found.size(), 16U);
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_EQ(found[i].id, whole[i].id);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_LT((found[i].corners[k] - whole[i].corners[k]).norm(), 0.05) << "tag " << found[i].id;
    }
  }
  // In the windows alone: tag 5 once, in whole-image pixels.
  const std::vector<cv::Rect> windows = {a, b};
  const std::vector<vision::TagDetection> near = detectInAreas(detector, frame, windows);
  ASSERT_EQ(near.size(), 1U);
  EXPECT_EQ(near[0].id, whole[5].id);
  EXPECT_LT((near[0].centre - whole[5].centre).norm(), 0.05);
}

// Robots moving at 0.25 m/s in different directions, rendered at 15 Hz.
std::vector<vision::RobotAppearance> movingScene(int k) {
  std::vector<vision::RobotAppearance> robots = gridScene(8, 9);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const double direction = 0.8 * static_cast<double>(i);
    robots[i].x += 0.25 * std::cos(direction) * k / 15.0;
    robots[i].y += 0.25 * std::sin(direction) * k / 15.0;
  }
  return robots;
}

TEST(LocalizationScan, WindowedTrackingGivesTheStatesOfWholeFrameTracking) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle());
  LocalizationConfig windowed_config = configWithTags(8);
  LocalizationConfig whole_config = windowed_config;
  whole_config.scan.windows = false;
  LocalizationCore windowed(windowed_config);
  LocalizationCore whole(whole_config);
  cv::Mat frame;
  double largest = 0.0;
  for (int k = 0; k < 30; ++k) {
    renderer.render(movingScene(k), frame);
    const double t = 10.0 + k / 15.0;
    const FrameResult a = windowed.processFrame(viewOf(frame), at(t));
    const FrameResult b = whole.processFrame(viewOf(frame), at(t));
    ASSERT_EQ(a.used, 8) << "frame " << k;
    ASSERT_EQ(b.used, 8) << "frame " << k;
    for (std::size_t i = 0; i < a.states.size(); ++i) {
      largest = std::max(largest, (a.states[i].p_W - b.states[i].p_W).norm());
    }
  }
  std::printf("largest state difference %.3g m\n", largest);
  EXPECT_LT(largest, 4e-4);  // [m] within position_sigma: the detector's sub-pixel rounding
  EXPECT_EQ(windowed.counters().frames_detected_whole, 1U);  // the first frame only
  EXPECT_EQ(windowed.counters().frames_detected_windowed, 29U);
  EXPECT_EQ(whole.counters().frames_detected_windowed, 0U);
}

TEST(LocalizationScan, ARobotThatJumpedIsFoundByTheNextWholeFrame) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle());
  LocalizationCore core(configWithTags(8));
  cv::Mat frame;
  for (int k = 0; k < 5; ++k) {
    renderer.render(movingScene(k), frame);
    ASSERT_EQ(core.processFrame(viewOf(frame), at(k / 15.0)).used, 8);
  }
  // Robot 3 is carried more than a metre away between two frames: not in its window, and not in
  // this frame's band (the fifth: frames 1-4 had the first four).
  std::vector<vision::RobotAppearance> robots = movingScene(5);
  robots[3].x = 1.0;
  robots[3].y = 0.3;
  ScanPlanner replica(camera, ScanConfig{}, {.outer_size = kOuter, .height = kTagHeight});
  const cv::Rect band = replica.band(4);
  const double row = camera.project(Eigen::Vector3d(1.0, 0.3, kTagHeight))->y();
  ASSERT_TRUE(row + 30 < band.y || row - 30 > band.y + band.height) << "row " << row;
  renderer.render(robots, frame);
  const FrameResult missed = core.processFrame(viewOf(frame), at(5 / 15.0));
  EXPECT_EQ(missed.used, 7);
  const std::uint64_t whole_before = core.counters().frames_detected_whole;
  const FrameResult next = core.processFrame(viewOf(frame), at(6 / 15.0));
  EXPECT_EQ(next.used, 8);
  EXPECT_EQ(core.counters().frames_detected_whole, whole_before + 1);
}

TEST(LocalizationScan, ARobotThatAppearsIsFoundWithinOneSweepOfTheBands) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle());
  LocalizationConfig config = configWithTags(8);
  config.scan.bands = 6;
  LocalizationCore core(config);
  cv::Mat frame;
  std::vector<vision::RobotAppearance> seven = movingScene(0);
  seven.pop_back();  // robot 7 is not there yet
  for (int k = 0; k < 3; ++k) {
    renderer.render(seven, frame);
    ASSERT_EQ(core.processFrame(viewOf(frame), at(k / 15.0)).used, 7);
  }
  const std::vector<vision::RobotAppearance> eight = movingScene(0);
  int frames = 0;
  for (int k = 3; k < 3 + config.scan.bands; ++k) {
    renderer.render(eight, frame);
    ++frames;
    if (core.processFrame(viewOf(frame), at(k / 15.0)).used == 8) break;
  }
  EXPECT_LE(frames, config.scan.bands);
  EXPECT_EQ(core.trackedCount(), 8);
  EXPECT_EQ(core.counters().frames_detected_whole, 1U);  // found by a band, not a whole frame
}

}  // namespace
}  // namespace hrvo::localization
