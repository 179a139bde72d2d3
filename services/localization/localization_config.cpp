// SPDX-License-Identifier: Apache-2.0
#include "localization_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "hrvo/config/yaml_map.h"

namespace hrvo::localization {
namespace {

constexpr int kMaxId = std::numeric_limits<std::int32_t>::max();

LocalizationSettings parseRoot(const config::YamlMap& root) {
  LocalizationSettings settings;
  settings.dds = dds::readParticipantConfig(root.map("dds"));
  settings.instance = root.string("instance", settings.instance);
  settings.health_period = root.positive("health_period", settings.health_period);

  if (const auto source = root.optionalMap("source")) {
    SourceConfig& s = settings.source;
    const std::string kind = source->oneOf("kind", {"dds", "camera", "file"}, "dds");
    s.kind = kind == "camera" ? SourceKind::kCamera
             : kind == "file" ? SourceKind::kFile
                              : SourceKind::kDds;
    s.camera_id = source->integerIn("camera_id", 0, kMaxId, s.camera_id);
    s.device = source->string("device", s.device);
    if (source->has("path")) {
      s.path = source->string("path");
      if (s.path.is_relative()) s.path = root.baseDirectory() / s.path;
    } else if (s.kind == SourceKind::kFile) {
      (void)source->string("path");  // throws: missing required key
    }
    s.frame_rate = source->positive("frame_rate", s.frame_rate);
    if (s.frame_rate > 1000.0) source->fail("frame_rate", "must be in (0, 1000]");
    s.accepted_stamps.max_ahead =
        source->nonNegative("max_clock_skew", s.accepted_stamps.max_ahead);
    s.accepted_stamps.max_behind =
        source->positive("max_frame_age", s.accepted_stamps.max_behind);
    source->finish();
  }

  LocalizationConfig& core = settings.core;
  core.camera = parseCameraConfig(root.map("camera"), true);

  if (const auto detector = root.optionalMap("detector")) {
    vision::TagDetectorParams& d = core.detector;
    d.min_white_black_diff =
        detector->integerIn("min_white_black_diff", 0, 255, d.min_white_black_diff);
    const double decimate = detector->positive("quad_decimate", d.quad_decimate);
    if (decimate < 1.0 || decimate > 8.0) detector->fail("quad_decimate", "must be in [1, 8]");
    d.quad_decimate = static_cast<float>(decimate);
    const double sigma = detector->nonNegative("quad_sigma", d.quad_sigma);
    d.quad_sigma = static_cast<float>(sigma);
    d.refine_edges = detector->boolean("refine_edges", d.refine_edges);
    d.decode_sharpening = detector->nonNegative("decode_sharpening", d.decode_sharpening);
    d.nthreads = detector->integerIn("threads", 1, 16, d.nthreads);
    DetectionRules& r = core.rules;
    r.max_hamming = detector->integerIn("max_hamming", 0, 2, r.max_hamming);
    d.max_bits_corrected = std::max(r.max_hamming, 0);
    r.min_decision_margin =
        detector->numberIn("min_decision_margin", 0.0, 255.0, r.min_decision_margin);
    r.min_relative_margin =
        detector->numberIn("min_relative_margin", 0.0, 1.0, r.min_relative_margin);
    r.max_fit_residual = detector->positive("max_fit_residual", r.max_fit_residual);
    detector->finish();
  } else {
    core.detector.max_bits_corrected = core.rules.max_hamming;
  }

  if (const auto scan = root.optionalMap("scan")) {
    ScanConfig& s = core.scan;
    s.windows = scan->boolean("windows", s.windows);
    s.bands = scan->integerIn("bands", 1, 64, s.bands);
    s.window_margin = scan->positiveUpTo("window_margin", 10.0, s.window_margin);
    scan->finish();
  }

  const double camera_z = core.camera.X_FloorCamera.translation().z();
  std::set<int> tag_ids;
  std::set<int> robot_ids;
  for (const config::YamlMap& tag : root.maps("tags")) {
    TagSpec spec;
    spec.tag_id = tag.integerIn("tag_id", 0, 586);
    spec.robot_id = tag.integerIn("robot_id", 0, kMaxId, spec.tag_id);
    spec.radius = tag.positive("radius", spec.radius);
    spec.cooperative = tag.boolean("cooperative", spec.cooperative);
    spec.height = tag.nonNegative("height", spec.height);
    spec.size = tag.positive("size", spec.size);
    if (!tag_ids.insert(spec.tag_id).second) tag.fail("tag_id", "duplicate tag id");
    if (!robot_ids.insert(spec.robot_id).second) {
      tag.fail(tag.has("robot_id") ? "robot_id" : "tag_id", "duplicate robot id");
    }
    if (spec.height >= camera_z) tag.fail("height", "must be below the camera");
    tag.finish();
    core.tags.push_back(spec);
  }

  if (const auto filter = root.optionalMap("filter")) {
    FilterConfig& f = core.filter;
    f.position_sigma = filter->positive("position_sigma", f.position_sigma);
    f.accel_noise_density = filter->positive("accel_noise_density", f.accel_noise_density);
    f.initial_velocity_sigma = filter->positive("initial_velocity_sigma", f.initial_velocity_sigma);
    f.lost_after = filter->positive("lost_after", f.lost_after);
    f.heading_sigma = filter->positive("heading_sigma", f.heading_sigma);
    f.heading_rate_sigma = filter->nonNegative("heading_rate_sigma", f.heading_rate_sigma);
    filter->finish();
  }
  root.finish();
  return settings;
}

}  // namespace

CameraConfig parseCameraConfig(const config::YamlMap& camera, bool with_pose) {
  CameraConfig c;
  c.width = camera.integerIn("width", 16, 8192);
  c.height = camera.integerIn("height", 16, 8192);
  const config::YamlMap k = camera.map("intrinsics");
  c.intrinsics.fx = k.positive("fx");
  c.intrinsics.fy = k.positive("fy");
  c.intrinsics.cx = k.number("cx");
  c.intrinsics.cy = k.number("cy");
  if (const auto d = camera.optionalMap("distortion")) {
    c.distortion.k1 = d->number("k1", 0.0);
    c.distortion.k2 = d->number("k2", 0.0);
    c.distortion.p1 = d->number("p1", 0.0);
    c.distortion.p2 = d->number("p2", 0.0);
    c.distortion.k3 = d->number("k3", 0.0);
  }
  if (!with_pose) return c;
  const std::vector<double> p = camera.numbers("position", 3);
  const Eigen::Vector3d position(p[0], p[1], p[2]);
  if (!(position.z() > 0.0)) camera.fail("position", "z must be > 0 (above the floor)");
  if (camera.has("orientation")) {
    if (camera.has("yaw")) camera.fail("yaw", "give either yaw or orientation, not both");
    const std::vector<double> q = camera.numbers("orientation", 4);
    const Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
    if (std::abs(quaternion.norm() - 1.0) > 1e-3) {
      camera.fail("orientation", "must be a unit quaternion [w, x, y, z]");
    }
    c.X_FloorCamera = Eigen::Isometry3d::Identity();
    c.X_FloorCamera.linear() = quaternion.normalized().toRotationMatrix();
    c.X_FloorCamera.translation() = position;
    // The optical axis must point down at the floor, else no tag maps to it.
    if (!(c.X_FloorCamera.linear().col(2).z() < -0.1)) {
      camera.fail("orientation", "the camera must look down at the floor");
    }
  } else {
    const double yaw = camera.number("yaw", 0.0);
    c.X_FloorCamera = vision::CameraModel::lookingDown(position, yaw);
  }
  return c;
}

LocalizationSettings loadLocalizationSettings(const std::filesystem::path& file) {
  return parseRoot(config::YamlMap::loadFile(file));
}

LocalizationSettings parseLocalizationSettings(const std::string& text, const std::string& origin) {
  return parseRoot(config::YamlMap::parse(text, origin));
}

}  // namespace hrvo::localization
