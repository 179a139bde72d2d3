// SPDX-License-Identifier: Apache-2.0
// LocalizationCore on frames of known ground truth rendered with blur 0.8 px and noise sigma 2:
// accuracy of the floor poses, the filter on a moving robot, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

#include "hrvo/kinematics/differential_drive.h"
#include "localization_core.h"
#include "test_scenes.h"

namespace hrvo::localization {
namespace {

using test::angleError;
using test::at;
using test::configWithTags;
using test::gridScene;
using test::simulatorCamera;
using test::viewOf;

// test::quantile, NaN for no values.
double quantile(std::vector<double> values, double q) {
  return test::quantile(std::move(values), q).value_or(std::numeric_limits<double>::quiet_NaN());
}

vision::FrameStyle labStyle(std::uint64_t seed) {
  vision::FrameStyle style;
  style.noise_sigma = 2.0;
  style.blur_sigma = 0.8;
  style.seed = seed;
  return style;
}

// A detection whose corners are the exact projections of a tag on a robot (no detector).
// A tag's height and size from `tag` (by default 0.08 m and 0.15 m).
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then a floor pose (x, y, heading).
vision::TagDetection projectedDetection(const vision::CameraModel& camera, int id, double x,
                                        double y, double heading, const TagSpec& tag = {}) {
  vision::TagDetection detection;
  detection.id = id;
  detection.decision_margin = 100.0;
  const Eigen::Isometry3d X_FloorTag = vision::TagRenderer::poseOnRobot(x, y, heading, tag.height);
  const auto local = vision::tagCornersLocal(tag.size);
  for (std::size_t i = 0; i < 4; ++i) detection.corners[i] = *camera.project(X_FloorTag * local[i]);
  detection.centre = *camera.project(X_FloorTag.translation());
  return detection;
}

TEST(LocalizationFloorPose, ExactCornersGiveTheExactPose) {
  const vision::CameraModel camera = simulatorCamera();
  for (const double heading : {0.0, 0.7, -2.0, std::numbers::pi}) {
    const auto detection = projectedDetection(camera, 1, 1.2, -0.7, heading);
    const auto pose = floorPoseOfTag(camera, detection.corners, {.height = 0.08, .size = 0.15});
    ASSERT_TRUE(pose);
    EXPECT_NEAR(pose->p_W.x(), 1.2, 1e-9);
    EXPECT_NEAR(pose->p_W.y(), -0.7, 1e-9);
    EXPECT_NEAR(angleError(pose->heading, heading), 0.0, 1e-9);
    EXPECT_LT(pose->residual, 1e-9);
  }
  // The same corners mapped on the floor plane (z = 0) instead of the tag's 0.08 m: the pose
  // shrinks towards the camera axis by 0.08 / 3.5, ~27 mm at 1.4 m from it.
  const auto detection = projectedDetection(camera, 1, 1.2, -0.7, 0.3);
  const auto wrong = floorPoseOfTag(camera, detection.corners, {.height = 0.0, .size = 0.15});
  ASSERT_TRUE(wrong);
  EXPECT_GT((wrong->p_W - Eigen::Vector2d(1.2, -0.7)).norm(), 0.02);
}

// 16 tags on a 1024x768 frame, noise sigma 2 grey levels, blur 0.8 px, 10 frames of different
// poses: every tag found, floor pose median error < 2 mm and heading < 0.5 deg.
TEST(LocalizationAccuracy, SixteenTagsRenderedWithNoiseAndBlur) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle(7));
  std::vector<double> position_errors;
  std::vector<double> heading_errors;
  std::vector<double> margins;
  int expected = 0;
  int found = 0;
  cv::Mat frame;
  for (std::uint32_t k = 0; k < 10; ++k) {
    const auto robots = gridScene(16, 100 + k);
    renderer.render(robots, frame);
    LocalizationCore core(configWithTags(16));  // fresh: the states are the raw measurements
    const FrameResult result = core.processFrame(viewOf(frame), at(1.0));
    ASSERT_EQ(result.status, FrameStatus::kProcessed);
    expected += 16;
    found += result.used;
    for (const RobotStateOut& state : result.states) {
      const auto& truth = robots[static_cast<std::size_t>(state.robot_id)];
      EXPECT_EQ(state.status, TrackStatus::kMeasured);
      EXPECT_EQ(state.last_seen, at(1.0));
      position_errors.push_back((state.p_W - Eigen::Vector2d(truth.x, truth.y)).norm());
      heading_errors.push_back(angleError(state.heading, truth.heading));
    }
    vision::TagDetector detector;
    for (const auto& detection : detector.detect(frame)) margins.push_back(detection.decision_margin);
  }
  const double detection_rate = static_cast<double>(found) / expected;
  const double p50 = quantile(position_errors, 0.5);
  const double p95 = quantile(position_errors, 0.95);
  const double h50 = quantile(heading_errors, 0.5) * 180.0 / std::numbers::pi;
  const double h95 = quantile(heading_errors, 0.95) * 180.0 / std::numbers::pi;
  std::printf("detection %d/%d (%.1f %%); position error median %.3f mm, p95 %.3f mm, max %.3f mm; "
              "heading error median %.4f deg, p95 %.4f deg, max %.4f deg; decision margin min %.1f\n",
              found, expected, 100.0 * detection_rate, 1e3 * p50, 1e3 * p95,
              1e3 * quantile(position_errors, 1.0), h50, h95,
              quantile(heading_errors, 1.0) * 180.0 / std::numbers::pi, quantile(margins, 0.0));
  EXPECT_EQ(found, expected);
  EXPECT_LT(p50, 0.002);
  EXPECT_LT(h50, 0.5);
  EXPECT_LT(quantile(position_errors, 1.0), 0.005);
}

// A robot at 0.25 m/s (straight, then a turn at 0.3 rad/s) through rendered frames at 15 Hz:
// velocity error < 20 mm/s after the track settles, and the covariance consistent with the error
// (mean NEES of the 4-D state near 4).
TEST(LocalizationFilter, VelocityOfARobotAtQuarterMetrePerSecond) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle(11));
  LocalizationCore core(configWithTags(4));  // the default noise model
  const double dt = 1.0 / 15.0;
  const double speed = 0.25;
  std::vector<double> velocity_errors;
  std::vector<double> nees;
  double x = -1.5;
  double y = -0.8;
  double heading = 0.0;
  cv::Mat frame;
  int within_bound = 0;
  for (int k = 0; k < 180; ++k) {
    const double t = 100.0 + k * dt;
    const double omega = k < 60 ? 0.0 : 0.3;
    std::vector<vision::RobotAppearance> robots = gridScene(4, 5);  // three standing robots
    robots[0].x = x;
    robots[0].y = y;
    robots[0].heading = heading;
    renderer.render(robots, frame);
    const FrameResult result = core.processFrame(viewOf(frame), at(t));
    ASSERT_EQ(result.status, FrameStatus::kProcessed);
    ASSERT_EQ(result.used, 4) << "frame " << k;
    const RobotStateOut& state = result.states[0];
    ASSERT_EQ(state.robot_id, 0);
    const Eigen::Vector2d v_true(speed * std::cos(heading), speed * std::sin(heading));
    if (k >= 15) {
      Eigen::Vector4d error;
      error << state.p_W - Eigen::Vector2d(x, y), state.v_W - v_true;
      velocity_errors.push_back(error.tail<2>().norm());
      const double value = error.dot(state.covariance.ldlt().solve(error));
      nees.push_back(value);
      if (value < 9.49) ++within_bound;  // chi^2(4) 95 %
    }
    // Exact motion to the next frame: a circular arc at constant speed (straight for omega 0).
    if (omega == 0.0) {
      x += speed * std::cos(heading) * dt;
      y += speed * std::sin(heading) * dt;
    } else {
      const double r = speed / omega;
      x += r * (std::sin(heading + omega * dt) - std::sin(heading));
      y -= r * (std::cos(heading + omega * dt) - std::cos(heading));
    }
    heading = kinematics::wrapAngle(heading + omega * dt);
  }
  double mean_nees = 0.0;
  for (const double value : nees) mean_nees += value;
  mean_nees /= static_cast<double>(nees.size());
  double rms = 0.0;
  for (const double e : velocity_errors) rms += e * e;
  rms = std::sqrt(rms / static_cast<double>(velocity_errors.size()));
  std::printf("velocity error rms %.1f mm/s, median %.1f, p95 %.1f, max %.1f; mean NEES %.2f "
              "(4 expected), %.0f %% within the chi2(4) 95 %% bound\n",
              1e3 * rms, 1e3 * quantile(velocity_errors, 0.5), 1e3 * quantile(velocity_errors, 0.95),
              1e3 * quantile(velocity_errors, 1.0), mean_nees,
              100.0 * within_bound / static_cast<double>(nees.size()));
  EXPECT_LT(rms, 0.020);
  EXPECT_LT(quantile(velocity_errors, 0.95), 0.030);
  EXPECT_GT(mean_nees, 1.0);
  EXPECT_LT(mean_nees, 8.0);
  EXPECT_GT(within_bound, static_cast<int>(0.85 * static_cast<double>(nees.size())));
}

// Unseen, a robot is published every frame as estimated at its last measurement (consumers
// predict it), with that time; lost after lost_after inside the view it is still published, held;
// a new track when the tag comes back.
TEST(LocalizationFilter, UnseenRobotIsPublishedAsLastMeasuredNeverForgotten) {
  LocalizationConfig config = configWithTags(2);
  config.filter.lost_after = 0.35;
  LocalizationCore core(config);
  const vision::CameraModel& camera = core.camera();
  const double dt = 0.1;
  Eigen::Vector2d last_p_W, last_v_W;
  for (int k = 0; k < 5; ++k) {
    const auto result = core.processDetections(
        {projectedDetection(camera, 0, 0.02 * k, 0.0, 0.0), projectedDetection(camera, 1, 1.0, 1.0, 1.0)},
        at(k * dt));
    ASSERT_EQ(result.states.size(), 2U);
    last_p_W = result.states[0].p_W;
    last_v_W = result.states[0].v_W;
  }
  EXPECT_GT(last_v_W.x(), 0.1);
  // Tag 0 disappears: the same estimate every frame, its heading kept, the heading variance
  // growing, and still there long after it was lost.
  std::vector<double> heading_variances;
  for (int k = 5; k < 40; ++k) {
    const auto result = core.processDetections({projectedDetection(camera, 1, 1.0, 1.0, 1.0)}, at(k * dt));
    ASSERT_EQ(result.states.size(), 2U) << "frame " << k;
    const RobotStateOut& state = result.states[0];
    ASSERT_EQ(state.robot_id, 0);
    EXPECT_EQ(state.status, TrackStatus::kPredicted);
    EXPECT_EQ(state.last_seen, at(4 * dt));
    EXPECT_EQ(state.capture_time, at(k * dt));
    EXPECT_EQ(state.p_W, last_p_W) << "frame " << k;
    EXPECT_EQ(state.v_W, last_v_W) << "frame " << k;
    EXPECT_DOUBLE_EQ(state.heading, 0.0);
    heading_variances.push_back(state.heading_variance);
  }
  EXPECT_EQ(core.counters().tracks_lost, 1U);
  EXPECT_EQ(core.counters().tracks_left_view, 0U);
  EXPECT_EQ(core.trackedCount(), 2);
  EXPECT_GT(heading_variances[1], heading_variances[0]);
  // It comes back somewhere else: a new track starts there, without a jump velocity.
  const auto result = core.processDetections(
      {projectedDetection(camera, 0, -1.0, 0.5, 0.0), projectedDetection(camera, 1, 1.0, 1.0, 1.0)},
      at(4.0));
  ASSERT_EQ(result.states.size(), 2U);
  EXPECT_EQ(result.states[0].status, TrackStatus::kMeasured);
  EXPECT_NEAR(result.states[0].p_W.x(), -1.0, 1e-6);
  EXPECT_EQ(result.states[0].v_W.norm(), 0.0);
  EXPECT_EQ(core.counters().tracks_started, 3U);
}

// A robot lost where its tag is not wholly inside the image has left the view: reported once as
// kLeftView, then no longer published; seen again, it is a new track.
TEST(LocalizationFilter, ARobotLostAtTheEdgeOfTheViewLeftIt) {
  LocalizationConfig config = configWithTags(2);
  config.filter.lost_after = 0.35;
  LocalizationCore core(config);
  const vision::CameraModel& camera = core.camera();
  // The floor point at the image's right edge, on the tag plane: the tag drives out through it.
  const auto edge = camera.floorPoint(Eigen::Vector2d(camera.width() - 1.0, camera.height() / 2.0),
                                      config.tags[0].height);
  ASSERT_TRUE(edge);
  const double step = 0.03;  // [m] per 0.1 s frame
  int k = 0;
  for (; k < 10; ++k) {
    const double x = edge->x() - 0.3 + step * k;
    core.processDetections({projectedDetection(camera, 0, x, edge->y(), 0.0),
                            projectedDetection(camera, 1, 0.0, 0.0, 0.0)},
                           at(k * 0.1));
  }
  int left_reports = 0;
  for (; k < 30; ++k) {
    const auto result = core.processDetections({projectedDetection(camera, 1, 0.0, 0.0, 0.0)}, at(k * 0.1));
    for (const RobotStateOut& state : result.states) {
      if (state.robot_id != 0) continue;
      if (state.status == TrackStatus::kLeftView) {
        ++left_reports;
        EXPECT_GT(seconds(at(k * 0.1) - state.last_seen), 0.35);
      } else {
        EXPECT_EQ(state.status, TrackStatus::kPredicted);
        EXPECT_EQ(left_reports, 0) << "published after it left, frame " << k;
      }
    }
  }
  EXPECT_EQ(left_reports, 1);
  EXPECT_EQ(core.counters().tracks_left_view, 1U);
  EXPECT_EQ(core.trackedCount(), 1);
}

TEST(LocalizationBadInput, EmptyAndWrongSizedFramesAreCountedAndChangeNothing) {
  LocalizationCore core(configWithTags(4));
  EXPECT_EQ(core.processFrame(FrameView{}, at(1.0)).status, FrameStatus::kBadImage);
  const cv::Mat small(384, 512, CV_8UC1, cv::Scalar(150));
  EXPECT_EQ(core.processFrame(viewOf(small), at(2.0)).status, FrameStatus::kBadImage);
  // The right size but a buffer shorter than step * height.
  const cv::Mat right(768, 1024, CV_8UC1, cv::Scalar(150));
  FrameView short_view = viewOf(right);
  short_view.size -= 1;
  EXPECT_EQ(core.processFrame(short_view, at(3.0)).status, FrameStatus::kBadImage);
  FrameView bad_step = viewOf(right);
  bad_step.step = 1000;
  bad_step.size = std::size_t{1000} * 768;
  EXPECT_EQ(core.processFrame(bad_step, at(4.0)).status, FrameStatus::kBadImage);
  EXPECT_EQ(core.counters().frames_bad_image, 4U);
  EXPECT_EQ(core.counters().frames_processed, 0U);
  // A good frame afterwards is processed: the bad ones did not move the clock.
  EXPECT_EQ(core.processFrame(viewOf(right), at(0.5)).status, FrameStatus::kProcessed);
}

TEST(LocalizationBadInput, NoTagsAndTwoHundredTags) {
  const vision::CameraModel camera = simulatorCamera();
  vision::FrameRenderer renderer(camera, labStyle(3));
  LocalizationCore core(configWithTags(16));
  cv::Mat frame;
  renderer.render({}, frame);
  auto result = core.processFrame(viewOf(frame), at(1.0));
  EXPECT_EQ(result.status, FrameStatus::kProcessed);
  EXPECT_EQ(result.detections, 0);
  EXPECT_TRUE(result.states.empty());

  // 200 tags (20 x 10, small discs): the 16 configured ones are used, the others dropped as
  // unknown ids. (One tag near a corner of the view, 18, is sometimes missed among so many.)
  const auto robots = gridScene(200, 9);
  renderer.render(robots, frame);
  result = core.processFrame(viewOf(frame), at(2.0));
  std::printf("200-tag frame: %d detected, %d used\n", result.detections, result.used);
  if (result.detections != 200) {
    vision::TagDetector detector;
    std::vector<bool> seen(200, false);
    for (const auto& d : detector.detect(frame)) seen[static_cast<std::size_t>(d.id)] = true;
    for (std::size_t i = 0; i < 200; ++i) {
      if (!seen[i]) std::printf("missing tag %zu at (%.3f, %.3f)\n", i, robots[i].x, robots[i].y);
    }
  }
  EXPECT_EQ(result.status, FrameStatus::kProcessed);
  EXPECT_GE(result.detections, 195);
  EXPECT_EQ(result.used, 16);
  EXPECT_EQ(result.states.size(), 16U);
  EXPECT_EQ(core.counters().dropped_unknown_id, static_cast<std::uint64_t>(result.detections - 16));
  for (const RobotStateOut& state : result.states) {
    const auto& truth = robots[static_cast<std::size_t>(state.robot_id)];
    EXPECT_LT((state.p_W - Eigen::Vector2d(truth.x, truth.y)).norm(), 0.005);
  }
}

TEST(LocalizationBadInput, StampsGoingBackwardsOrUnsetAreDropped) {
  LocalizationCore core(configWithTags(2));
  const vision::CameraModel& camera = core.camera();
  const auto seen = [&] { return std::vector{projectedDetection(camera, 0, 0.0, 0.0, 0.0)}; };
  EXPECT_EQ(core.processDetections(seen(), at(10.0)).status, FrameStatus::kProcessed);
  EXPECT_EQ(core.processDetections(seen(), at(9.9)).status, FrameStatus::kStale);
  EXPECT_EQ(core.processDetections(seen(), at(10.0)).status, FrameStatus::kStale);
  EXPECT_EQ(core.processDetections(seen(), WallTime()).status,
            FrameStatus::kBadStamp);
  EXPECT_EQ(core.processDetections(seen(), wallTimeAt(-1.0)).status,
            FrameStatus::kBadStamp);
  const auto result = core.processDetections(seen(), at(10.1));
  EXPECT_EQ(result.status, FrameStatus::kProcessed);
  ASSERT_EQ(result.states.size(), 1U);
  EXPECT_EQ(result.states[0].capture_time, at(10.1));
  EXPECT_EQ(core.counters().frames_stale, 2U);
  EXPECT_EQ(core.counters().frames_bad_stamp, 2U);
  EXPECT_EQ(core.counters().frames_processed, 2U);
}

TEST(LocalizationBadInput, BadDetectionsAreDroppedAndCounted) {
  LocalizationCore core(configWithTags(3));
  const vision::CameraModel& camera = core.camera();
  auto hamming = projectedDetection(camera, 0, 0.0, 0.0, 0.0);
  hamming.hamming = 2;
  auto margin = projectedDetection(camera, 1, 1.0, 0.0, 0.0);
  margin.decision_margin = 5.0;
  auto nan_corner = projectedDetection(camera, 2, -1.0, 0.0, 0.0);
  nan_corner.corners[2].x() = std::numeric_limits<double>::quiet_NaN();
  auto unknown = projectedDetection(camera, 42, 0.5, 0.5, 0.0);
  // A quad twice the configured size: the fitted square does not match it.
  auto wrong_size = projectedDetection(camera, 2, -1.0, 0.5, 0.0, {.height = 0.08, .size = 0.3});
  auto duplicate_a = projectedDetection(camera, 1, 1.0, 1.0, 0.0);
  auto duplicate_b = projectedDetection(camera, 1, -1.0, -1.0, 0.0);
  auto result = core.processDetections({hamming, margin, nan_corner, unknown}, at(1.0));
  EXPECT_TRUE(result.states.empty());
  result = core.processDetections({wrong_size, duplicate_a, duplicate_b}, at(2.0));
  EXPECT_TRUE(result.states.empty());
  const LocalizationCounters& c = core.counters();
  EXPECT_EQ(c.dropped_hamming, 1U);
  EXPECT_EQ(c.dropped_margin, 1U);
  EXPECT_EQ(c.dropped_unknown_id, 1U);
  EXPECT_EQ(c.dropped_bad_pose, 2U);
  EXPECT_EQ(c.dropped_duplicate, 2U);
  EXPECT_EQ(c.detections, 7U);
  EXPECT_EQ(c.detections_used, 0U);
}

// Found by the fuzzer: a negative hamming (no detector gives one) passed the max_hamming check.
TEST(LocalizationBadInput, NegativeHammingIsDropped) {
  LocalizationCore core(configWithTags(1));
  auto detection = projectedDetection(core.camera(), 0, 0.0, 0.0, 0.0);
  detection.hamming = -1;
  EXPECT_TRUE(core.processDetections({detection}, at(1.0)).states.empty());
  EXPECT_EQ(core.counters().dropped_hamming, 1U);
}

// Found by the fuzzer: a stamp far ahead of the last frame (then 1e300 s; now the last second a
// message stamp can hold) predicted the track across
// the gap, and dt^3 in the process noise made the published state NaN. A gap longer than
// lost_after now loses the track whether frames came in between or not; seen again, it starts
// afresh and is finite.
TEST(LocalizationBadInput, AStampLeapingAheadStartsANewFiniteTrack) {
  LocalizationCore core(configWithTags(2));
  const vision::CameraModel& camera = core.camera();
  for (int k = 0; k < 3; ++k) {
    core.processDetections({projectedDetection(camera, 0, 0.02 * k, 0.0, 0.0),
                            projectedDetection(camera, 1, 1.0, 1.0, 0.0)},
                           at(1.0 + 0.1 * k));
  }
  const auto result =
      core.processDetections({projectedDetection(camera, 0, 0.5, 0.0, 0.0)},
                             wallTimeAt(2147483647.0));
  ASSERT_EQ(result.status, FrameStatus::kProcessed);
  ASSERT_EQ(result.states.size(), 2U);
  const RobotStateOut& seen = result.states[0];
  EXPECT_EQ(seen.status, TrackStatus::kMeasured);
  EXPECT_TRUE(seen.p_W.allFinite() && seen.v_W.allFinite() && seen.covariance.allFinite());
  EXPECT_NEAR(seen.p_W.x(), 0.5, 1e-3);
  EXPECT_EQ(seen.v_W, Eigen::Vector2d::Zero());  // a new track, no jump velocity
  const RobotStateOut& unseen = result.states[1];
  EXPECT_EQ(unseen.status, TrackStatus::kPredicted);  // lost inside the view: held
  EXPECT_EQ(unseen.last_seen, at(1.0 + 0.1 * 2));
  EXPECT_TRUE(unseen.covariance.allFinite());  // its last estimate, not extrapolated that far
  EXPECT_TRUE(unseen.p_W.allFinite());
  EXPECT_EQ(core.counters().tracks_lost, 1U);
  EXPECT_EQ(core.counters().tracks_started, 3U);
  EXPECT_EQ(core.trackedCount(), 2);
}

}  // namespace
}  // namespace hrvo::localization
