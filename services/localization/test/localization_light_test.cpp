// SPDX-License-Identifier: Apache-2.0
// Dim light: the margin rule relative to each tag's own border contrast (DetectionRules,
// judgeMargin), the contrast measurement (BorderSampler), and the real detector and core on
// rendered frames whose exposure (gain 1 down to 0.1) and sensor noise (0-6 grey) vary: recall
// bounds per gain and no false accept on textured floors, washed-out tags or random-bit tags.
// The lighting report's lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dim_light.h"
#include "lighting_report.h"
#include "localization_core.h"
#include "test_scenes.h"

namespace hrvo::localization {
namespace {

using test::LightCase;
using test::LightTally;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(LocalizationLight, MarginRuleIsRelativeToContrastWithAnAbsoluteFloor) {
  DetectionRules rules;
  rules.min_decision_margin = 5.0;
  rules.min_relative_margin = 0.3;
  // A dim tag: contrast 25 grey, margin 14 >= max(5, 0.3 x 25 = 7.5).
  EXPECT_EQ(judgeMargin(rules, 14.0, 25.0), MarginVerdict::kAccepted);
  EXPECT_DOUBLE_EQ(requiredMargin(rules, 25.0), 7.5);
  // A sharp border around bits near the threshold: margin 40 < 0.3 x 215 = 64.5, although the
  // fixed rule of old (30) took it.
  EXPECT_EQ(judgeMargin(rules, 40.0, 215.0), MarginVerdict::kBelowRelative);
  EXPECT_EQ(judgeMargin(rules, 64.5, 215.0), MarginVerdict::kAccepted);
  // The floor: contrast 10 would need only 3, the floor asks 5.
  EXPECT_EQ(judgeMargin(rules, 4.9, 10.0), MarginVerdict::kBelowFloor);
  EXPECT_DOUBLE_EQ(requiredMargin(rules, 10.0), 5.0);
  // Not measured: judged as of the largest contrast, 0.3 x 255 = 76.5.
  EXPECT_EQ(judgeMargin(rules, 76.0, std::nullopt), MarginVerdict::kBelowRelative);
  EXPECT_EQ(judgeMargin(rules, 77.0, std::nullopt), MarginVerdict::kAccepted);
  // No tag border (white ring not lighter), or numbers that are not.
  EXPECT_EQ(judgeMargin(rules, 50.0, 0.0), MarginVerdict::kNoContrast);
  EXPECT_EQ(judgeMargin(rules, 50.0, -20.0), MarginVerdict::kNoContrast);
  EXPECT_EQ(judgeMargin(rules, 50.0, kNaN), MarginVerdict::kNoContrast);
  EXPECT_EQ(judgeMargin(rules, 50.0, std::numeric_limits<double>::infinity()),
            MarginVerdict::kNoContrast);
  EXPECT_EQ(judgeMargin(rules, kNaN, 100.0), MarginVerdict::kBelowFloor);
  // The old rule is this one with the floor at 30 and nothing relative.
  const DetectionRules old = test::fixedMarginRules();
  EXPECT_EQ(judgeMargin(old, 29.0, 40.0), MarginVerdict::kBelowFloor);
  EXPECT_EQ(judgeMargin(old, 30.0, 215.0), MarginVerdict::kAccepted);
}

// One tag face up under the camera, rendered without noise: its border contrast is the style's
// (white 235 - black 20 = 215) less what the blur (0.8 px, cells ~3.4 px) mixes into the cell
// centres, and scales with the gain.
TEST(LocalizationLight, BorderContrastOfARenderedTag) {
  const vision::CameraModel camera = test::simulatorCamera();
  vision::TagDetector detector;
  const BorderSampler sampler(detector.family());
  double full = 0.0;
  for (const double gain : {1.0, 0.3, 0.12}) {
    vision::FrameRenderer renderer(camera, test::lightStyle({gain, 0.0, 0.8}, 5));
    vision::RobotAppearance robot;
    robot.tag_id = 7;
    robot.x = 0.4;
    robot.y = -0.3;
    robot.heading = 0.6;
    cv::Mat frame;
    renderer.render(std::vector{robot}, frame);
    const auto detections = detector.detect(frame);
    ASSERT_EQ(detections.size(), 1U) << "gain " << gain;
    const auto contrast = sampler.measure(frame, detections[0]);
    ASSERT_TRUE(contrast) << "gain " << gain;
    std::printf("gain %.2f: dark %.1f, light %.1f, contrast %.1f grey, margin %.1f\n", gain,
                contrast->dark, contrast->light, contrast->contrast(),
                detections[0].decision_margin);
    EXPECT_EQ(contrast->samples, 36 + 28);
    if (gain == 1.0) {
      full = contrast->contrast();
      EXPECT_GT(contrast->dark, 20.0);
      EXPECT_LT(contrast->dark, 35.0);
      EXPECT_GT(contrast->light, 215.0);
      EXPECT_LT(contrast->light, 235.0);
    }
    // 8-bit rounding of the dimmed frame: within a grey level of the gain's share.
    EXPECT_NEAR(contrast->contrast(), gain * full, 1.0) << "gain " << gain;
    // A true tag's margin is well above the rule's 0.3 of its contrast.
    EXPECT_GT(detections[0].decision_margin / contrast->contrast(), 0.6) << "gain " << gain;

    // Half of the tag off the image: still measured from what is left.
    vision::TagDetection shifted = detections[0];
    for (auto& corner : shifted.corners) corner.x() -= detections[0].centre.x();
    const auto half = sampler.measure(frame, shifted);
    ASSERT_TRUE(half);
    EXPECT_LT(half->samples, 64);
    // Off the image, not finite or collapsed: nothing to measure.
    vision::TagDetection away = detections[0];
    for (auto& corner : away.corners) corner.x() += 5000.0;
    EXPECT_FALSE(sampler.measure(frame, away));
    vision::TagDetection nan = detections[0];
    nan.corners[1].y() = kNaN;
    EXPECT_FALSE(sampler.measure(frame, nan));
    vision::TagDetection collapsed = detections[0];
    for (auto& corner : collapsed.corners) corner = detections[0].centre;
    EXPECT_FALSE(sampler.measure(frame, collapsed));
  }
}

// The main test. 16 robots per frame, 3 frames per gain and noise level, the whole detector and
// core (every tag36h11 id known, so a misdecoded tag would be a false accept, not an unknown id).
// Bounds are what was measured here, rounded down (README "Lighting"): the detector itself is
// what runs out of contrast first once the noise is 4 grey or more.
TEST(LocalizationLight, RecallAtEveryGainAndNoFalseAccepts) {
  LocalizationCore core(test::everyIdConfig(DetectionRules{}));
  // Minimum recall (accepted / true tags) per noise level [grey] and gain; not listed: no bound.
  const std::map<double, std::map<double, double>> kMinRecall = {
      {0.0, {{1.0, 1.0}, {0.5, 1.0}, {0.3, 1.0}, {0.2, 1.0}, {0.15, 1.0}, {0.12, 1.0}, {0.1, 1.0}}},
      {2.0,
       {{1.0, 1.0}, {0.5, 1.0}, {0.3, 1.0}, {0.2, 1.0}, {0.15, 1.0}, {0.12, 1.0}, {0.1, 0.95}}},
      {4.0,
       {{1.0, 1.0}, {0.5, 1.0}, {0.3, 1.0}, {0.2, 1.0}, {0.15, 1.0}, {0.12, 0.6}, {0.1, 0.25}}},
      {6.0, {{1.0, 1.0}, {0.5, 1.0}, {0.3, 1.0}, {0.2, 1.0}, {0.15, 0.5}}},
  };
  constexpr int kFrames = 3;
  constexpr double kFade = 0.2;  // washed-out bits: a fifth of the border's contrast
  double time = 0.0;
  LightTally all;
  std::printf(
      "| gain | noise | detected | accepted | recall | false accepts | fakes detected "
      "(refused) | true margin/contrast min | fake max |\n");
  for (const auto& [noise, by_gain] : kMinRecall) {
    for (const double gain : {1.0, 0.5, 0.3, 0.2, 0.15, 0.12, 0.1}) {
      const LightCase light{gain, noise, 0.8};
      const auto seed = static_cast<std::uint32_t>(11 + gain * 100 + noise);
      const LightTally truth = test::tallyTrueTags(core, light, kFrames, seed, time);
      const LightTally fakes = test::tallyFakes(core, light, kFade, kFrames, seed, time);
      const auto lowest = [](const std::vector<double>& v, bool max) {
        if (v.empty()) return 0.0;
        return max ? *std::max_element(v.begin(), v.end()) : *std::min_element(v.begin(), v.end());
      };
      std::printf("| %.2f | %.0f | %d/%d | %d | %.0f %% | %d | %d (%d) | %.2f | %.2f |\n", gain,
                  noise, truth.detected, truth.tags, truth.accepted, 100.0 * truth.recall(),
                  truth.false_accepts + fakes.false_accepts, fakes.detected_fakes,
                  fakes.refused_fakes, lowest(truth.ratios, false),
                  lowest(fakes.fake_ratios, true));
      ASSERT_EQ(truth.tags, 16 * kFrames);
      EXPECT_EQ(truth.false_accepts, 0) << "gain " << gain << ", noise " << noise;
      EXPECT_EQ(fakes.false_accepts, 0) << "gain " << gain << ", noise " << noise;
      EXPECT_EQ(fakes.refused_fakes, fakes.detected_fakes);
      const auto bound = by_gain.find(gain);
      if (bound != by_gain.end()) {
        EXPECT_GE(truth.recall(), bound->second) << "gain " << gain << ", noise " << noise;
      }
      // Whatever the detector finds of a true tag, the margin rule keeps: only hamming (> 1) may
      // drop one.
      EXPECT_GE(truth.accepted, truth.detected - truth.detected / 10 - 1)
          << "gain " << gain << ", noise " << noise;
      all.add(truth);
      all.add(fakes);
    }
  }
  // The fakes were there to be refused: the washed-out tags are found by the detector.
  EXPECT_GT(all.detected_fakes, 500);
  EXPECT_EQ(all.false_accepts, 0);
}

// Lab frames (gain 1, noise 2, blur 0.8: margins >= 156) keep every tag under the shipped rule.
TEST(LocalizationLight, LabFramesAreAllAccepted) {
  LocalizationConfig config = test::configWithTags(16);
  config.scan.windows = false;  // every frame a new scene: the whole image each time
  LocalizationCore core(config);
  double time = 0.0;
  const LightTally tally = test::tallyTrueTags(core, {1.0, 2.0, 0.8}, 4, 3, time);
  EXPECT_EQ(tally.accepted, tally.tags);
  EXPECT_EQ(tally.false_accepts, 0);
  ASSERT_FALSE(tally.margins.empty());
  EXPECT_GE(*std::min_element(tally.margins.begin(), tally.margins.end()), 150.0);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then its margin, as TagSighting.
TagSighting sighting(int id, double margin, const TagContrast& contrast, MarginVerdict verdict) {
  TagSighting s;
  s.tag_id = id;
  s.decision_margin = margin;
  s.contrast = contrast;
  s.verdict = verdict;
  s.used = verdict == MarginVerdict::kAccepted;
  return s;
}

TEST(LocalizationLight, ReportLines) {
  LightingReport report{DetectionRules{}};
  EXPECT_TRUE(report.empty());
  for (const double margin : {65.0, 72.0, 80.0}) {
    report.add({sighting(3, margin, {.dark = 30.0, .light = 210.0, .samples = 64},
                         MarginVerdict::kAccepted),
                sighting(4, margin * 0.2, {.dark = 4.0, .light = 29.0, .samples = 64},
                         MarginVerdict::kAccepted),
                sighting(6, margin * 0.4, {.dark = 30.0, .light = 210.0, .samples = 64},
                         margin < 70 ? MarginVerdict::kBelowRelative : MarginVerdict::kAccepted)});
  }
  std::vector<bool> warning;
  const std::vector<std::string> lines = report.lines({3, 4, 5, 6}, &warning);
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0],
            "tag 3: decision margin 72 (min 65, max 80), contrast 180 grey, 3 of 3 accepted: "
            "ok");
  EXPECT_EQ(lines[1],
            "tag 4: decision margin 14 (min 13, max 16), contrast 25 grey, 3 of 3 accepted: too "
            "dim, add light or exposure (contrast below 50 grey); accepted only because the "
            "margin is judged against the contrast (needs 8; a fixed margin of 30 would drop "
            "it)");
  EXPECT_EQ(lines[2], "tag 5: not seen");
  EXPECT_EQ(lines[3],
            "tag 6: decision margin 29 (min 26, max 32), contrast 180 grey, 2 of 3 accepted: 1 "
            "refused, margin below 54 (max(5, 0.30 x contrast)): glare, a faded or dirty print, "
            "blur or a partly covered tag");
  EXPECT_EQ(warning, (std::vector<bool>{false, true, false, true}));
  report.clear();
  EXPECT_TRUE(report.empty());
}

// The report from real frames: the lab's light is ok, a tenth of it is too dim but kept.
TEST(LocalizationLight, ReportOnRenderedFrames) {
  for (const double gain : {1.0, 0.12}) {
    LocalizationCore core(test::configWithTags(16));
    vision::FrameRenderer renderer(core.camera(), test::lightStyle({gain, 2.0, 0.8}, 9));
    LightingReport report(core.config().rules);
    cv::Mat frame;
    const auto robots = test::gridScene(16, 40);
    for (int k = 0; k < 5; ++k) {
      renderer.render(robots, frame);
      report.add(core.processFrame(test::viewOf(frame), test::at(1.0 + k)).sightings);
    }
    std::vector<bool> warning;
    const auto lines = report.lines({0, 5, 15}, &warning);
    for (const auto& line : lines) std::printf("gain %.2f: %s\n", gain, line.c_str());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      EXPECT_EQ(warning[i], gain < 1.0) << lines[i];
      EXPECT_NE(lines[i].find(gain < 1.0 ? "too dim" : ": ok"), std::string::npos) << lines[i];
      EXPECT_NE(lines[i].find("5 of 5 accepted"), std::string::npos) << lines[i];
    }
  }
}

}  // namespace
}  // namespace hrvo::localization
