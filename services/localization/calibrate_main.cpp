// SPDX-License-Identifier: Apache-2.0
// hrvo-localization-calibrate: the camera-to-floor pose from images of floor tags at known poses.
// Usage: hrvo-localization-calibrate --help.
// target.yaml: camera {width, height, intrinsics, distortion} and
//              tags [{tag_id, x, y, heading, height, size}] (schema in README.md).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "calibration.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/log/log.h"
#include "lighting_report.h"
#include "localization_config.h"
#include "tag_contrast.h"

namespace {

int run(int argc, char** argv) {
  using namespace hrvo::localization;
  CLI::App app{
      "The camera-to-floor pose from images of floor tags at known poses, and how "
      "hrvo-localization's margin rule would judge the lighting in them. Exit status: 0 "
      "calibrated, 1 no pose fits (or the output cannot be written), 2 bad arguments, "
      "target file or image.",
      "hrvo-localization-calibrate"};
  hrvo::cli::applyHouseConventions(app);
  std::string target_path;
  std::string out_path;
  std::vector<std::string> image_paths;
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
  app.add_option("--target", target_path,
                 "the camera {width, height, intrinsics, distortion} and the floor tags [{tag_id, "
                 "x, y, heading, height, size}] (README.md)")
      ->required();
  app.add_option("--out", out_path, "write the calibrated camera here (default: on stdout)");
  app.add_option("IMAGE", image_paths, "images of the floor tags, the camera's size")->required();
  hrvo::cli::addLogLevelOption(app, log_level);
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return *exit_status;
  hrvo::log::configure("hrvo-localization-calibrate", log_level);
  CameraConfig camera;
  std::vector<FloorTag> target;
  try {
    const auto root = hrvo::config::YamlMap::loadFile(target_path);
    camera = parseCameraConfig(root.map("camera"), false);
    for (const auto& tag : root.maps("tags")) {
      FloorTag t;
      t.tag_id = tag.integerIn("tag_id", 0, 586);
      t.x = tag.number("x");
      t.y = tag.number("y");
      t.heading = tag.number("heading", 0.0);
      t.height = tag.nonNegative("height", 0.0);
      t.size = tag.positive("size");
      target.push_back(t);
    }
    root.finish();
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
  hrvo::vision::TagDetector detector;
  const BorderSampler sampler(detector.family());
  // How hrvo-localization's default margin rule would judge each target tag in these images.
  const DetectionRules rules;
  LightingReport lighting(rules);
  std::vector<int> target_ids;
  for (const FloorTag& tag : target) {
    if (std::find(target_ids.begin(), target_ids.end(), tag.tag_id) == target_ids.end()) {
      target_ids.push_back(tag.tag_id);
    }
  }
  std::vector<std::vector<hrvo::vision::TagDetection>> detections;
  for (const std::string& path : image_paths) {
    const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (image.empty()) {
      std::cerr << "hrvo-localization-calibrate: " << path << ": cannot read image\n";
      return 2;
    }
    if (image.cols != camera.width || image.rows != camera.height) {
      std::cerr << "hrvo-localization-calibrate: " << path << ": " << image.cols << "x"
                << image.rows << " does not match the camera " << camera.width << "x"
                << camera.height << "\n";
      return 2;
    }
    detections.push_back(detector.detect(image));
    std::cout << path << ": " << detections.back().size() << " tags\n";
    std::vector<TagSighting> sightings;
    for (const hrvo::vision::TagDetection& d : detections.back()) {
      if (std::find(target_ids.begin(), target_ids.end(), d.id) == target_ids.end()) continue;
      TagSighting& s = sightings.emplace_back();
      s.tag_id = d.id;
      s.decision_margin = d.decision_margin;
      s.contrast = sampler.measure(image, d);
      std::optional<double> contrast;
      if (s.contrast) contrast = s.contrast->contrast();
      s.verdict = judgeMargin(rules, d.decision_margin, contrast);
    }
    lighting.add(sightings);
  }
  std::cout << "lighting over " << image_paths.size()
            << " image(s), as hrvo-localization's default rule judges it (margin >= max("
            << rules.min_decision_margin << ", " << rules.min_relative_margin
            << " x contrast)):\n";
  std::vector<bool> warning;
  const std::vector<std::string> lines = lighting.lines(target_ids, &warning);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (warning[i]) {
      hrvo::log::warn("lighting: " +
                      lines[i]);  // poor light: a warning (stderr); the rest is the report
    } else {
      std::cout << "  " << lines[i] << "\n";
    }
  }
  std::cout.flush();
  std::string error;
  const auto result = calibrateExtrinsics(camera, target, detections, error);
  if (!result) {
    std::cerr << "hrvo-localization-calibrate: " << error << "\n";
    return 1;
  }
  camera.X_FloorCamera = result->X_FloorCamera;
  std::cout << "tags used " << result->tags_used << ", corners " << result->corners_used
            << ", reprojection error rms " << result->rms_error << " px, max "
            << result->max_error << " px\n";
  const std::string yaml = cameraYaml(camera);
  if (out_path.empty()) {
    std::cout << yaml;
  } else {
    std::ofstream out(out_path);
    out << "# hrvo-localization-calibrate: reprojection error rms " << result->rms_error
        << " px, max " << result->max_error << " px over " << result->corners_used
        << " corners\n"
        << yaml;
    if (!out) {
      std::cerr << "hrvo-localization-calibrate: " << out_path << ": cannot write\n";
      return 1;
    }
    std::cout << "wrote " << out_path << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-localization-calibrate", [&] { return run(argc, argv); });
}
