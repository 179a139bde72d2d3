// SPDX-License-Identifier: Apache-2.0
// hrvo-localization-calibrate: the camera-to-floor pose from images of floor tags at known poses.
// Usage: hrvo-localization-calibrate --target target.yaml [--out camera.yaml] IMAGE...
// target.yaml: camera {width, height, intrinsics, distortion} and
//              tags [{tag_id, x, y, heading, height, size}] (schema in README.md).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "calibration.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/config/yaml_map.h"
#include "localization_config.h"

namespace {

constexpr const char* kUsage =
    "usage: hrvo-localization-calibrate --target target.yaml [--out camera.yaml] IMAGE...\n";

int run(int argc, char** argv) {
  using namespace hrvo::localization;
  std::string target_path;
  std::string out_path;
  std::vector<std::string> image_paths;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if ((arg == "--target" || arg == "--out") && i + 1 < argc) {
      (arg == "--target" ? target_path : out_path) = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "hrvo-localization-calibrate: unknown option '" << arg << "'\n" << kUsage;
      return 2;
    } else {
      image_paths.emplace_back(arg);
    }
  }
  if (target_path.empty() || image_paths.empty()) {
    std::cerr << "hrvo-localization-calibrate: --target and at least one image are required\n"
              << kUsage;
    return 2;
  }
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
  }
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
