// SPDX-License-Identifier: Apache-2.0
// localization_light_bench [FRAMES [FADE]]: what the margin rule keeps of rendered frames whose
// exposure (gain) and sensor noise vary. Prints, per gain and noise: true tags found by the
// detector, accepted by the rule (relative to each tag's contrast, the default DetectionRules) and
// by the fixed margin of 30 grey it replaced, false accepts, and the margin / contrast of true and
// fake tags (fakes: tagless textured floors, tags whose bits are washed out to FADE (0.2) of their
// contrast, tags whose bits are random texture). Two scenes: the lab's camera (tags ~27 px, blur
// 0.8 px) and a camera seeing a floor 1.43x wider (tags ~19 px) with blur 1.2 px.
// Numbers only; it never fails.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../test/dim_light.h"

namespace {

using namespace hrvo::localization;

// test::quantile, 0 for no values.
double quantile(std::vector<double> values, double q) {
  return test::quantile(std::move(values), q).value_or(0.0);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a scale, then a blur [px], as printed.
void table(const char* name, const hrvo::vision::CameraModel& camera, double spread, double blur,
           float decimate, int frames, double fade) {
  LocalizationConfig relative_config = test::everyIdConfig(DetectionRules{}, camera);
  relative_config.detector.quad_decimate = decimate;
  LocalizationConfig fixed_config = test::everyIdConfig(test::fixedMarginRules(), camera);
  fixed_config.detector.quad_decimate = decimate;
  LocalizationCore relative(relative_config);
  LocalizationCore fixed(fixed_config);
  std::printf(
      "\n%s: %d frames x 16 tags per row, blur %.1f px, quad_decimate %.0f; fakes: %d "
      "frames x (textured floor, bits faded to %.2f, random bits)\n",
      name, frames, blur, decimate, frames, fade);
  std::printf(
      "| gain | noise | detected | accepted (relative) | accepted (fixed 30) | refused by "
      "the margin rule rel / fixed | false accepts rel / fixed | true margin min-max | "
      "true margin/contrast min / p5 | fakes detected | fakes refused rel / fixed | fake "
      "margin/contrast max |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double time_relative = 0.0;
  double time_fixed = 0.0;
  for (const double gain : {1.0, 0.5, 0.3, 0.2, 0.15, 0.12, 0.1}) {
    for (const double noise : {0.0, 2.0, 4.0, 6.0}) {
      const test::LightCase light{gain, noise, blur};
      const auto seed = static_cast<std::uint32_t>(1 + gain * 100 + noise);
      const test::LightTally a =
          test::tallyTrueTags(relative, light, frames, seed, time_relative, spread);
      const test::LightTally b =
          test::tallyTrueTags(fixed, light, frames, seed, time_fixed, spread);
      const test::LightTally fa =
          test::tallyFakes(relative, light, fade, frames, seed, time_relative, spread);
      const test::LightTally fb =
          test::tallyFakes(fixed, light, fade, frames, seed, time_fixed, spread);
      std::printf(
          "| %.2f | %.0f | %d/%d | %d (%.0f %%) | %d (%.0f %%) | %d / %d | %d / %d | "
          "%.0f-%.0f | %.2f / %.2f | %d | %d / %d | %.2f |\n",
          gain, noise, a.detected, a.tags, a.accepted, 100.0 * a.recall(), b.accepted,
          100.0 * b.recall(), a.refused_margin, b.refused_margin,
          a.false_accepts + fa.false_accepts, b.false_accepts + fb.false_accepts,
          quantile(a.margins, 0.0), quantile(a.margins, 1.0), quantile(a.ratios, 0.0),
          quantile(a.ratios, 0.05), fa.detected_fakes, fa.refused_fakes, fb.refused_fakes,
          quantile(fa.fake_ratios, 1.0));
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 4;
  const double fade = argc > 2 ? std::atof(argv[2]) : 0.2;
  const DetectionRules rules;
  std::printf("rule: margin >= max(%.1f grey, %.2f x contrast); old: margin >= 30 grey\n",
              rules.min_decision_margin, rules.min_relative_margin);
  table("lab camera (tags ~27 px)", test::simulatorCamera(), 1.0, 0.8, 2.0F, frames, fade);
  const auto wider = [](double factor) {
    return hrvo::vision::CameraModel::overhead(1024, 768, Eigen::Vector2d(-2.17, -2.17) * factor,
                                               Eigen::Vector2d(2.17, 2.17) * factor, 3.5);
  };
  table("wider view (tags ~19 px)", wider(1.43), 1.43, 1.2, 2.0F, frames, fade);
  table("widest view (tags ~13 px)", wider(2.0), 2.0, 1.0, 1.0F, frames, fade);
  return 0;
}
