// SPDX-License-Identifier: Apache-2.0
#include "localization_fuzz_checks.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>

#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/error.h"
#include "hrvo/fuzz/fuzz_input.h"
#include "localization_config.h"
#include "localization_core.h"

namespace hrvo::localization::fuzz {
namespace {

using hrvo::fuzz::FuzzInput;
using hrvo::fuzz::Problem;

const WallTime kT0 = wallTimeAt(1.7e9);  // a capture time as the camera stamps it

Problem problem(std::string_view what, const std::string& detail = {}) {
  std::string text(what);
  if (!detail.empty()) {
    text += ": ";
    text += detail;
  }
  return text;
}

std::string robot(int id) {
  std::string text = "robot ";
  text += std::to_string(id);
  return text;
}

/// The shipped four-corners settings, loaded once.
const LocalizationConfig& shippedConfig() {
  static const LocalizationConfig config =
      loadLocalizationSettings(HRVO_CONFIG_DIR "/localization/four_corners.yaml").core;
  return config;
}

/// A capture time relative to the last one: mostly a frame later, otherwise the same, earlier,
/// far in the future, unset, or any stamp a message can carry (int32 seconds, nanoseconds).
WallTime captureTime(FuzzInput& in, WallTime last) {
  switch (in.index(8)) {
    case 0:
      return last;
    case 1:
      return last - fromSeconds(in.uniform(0.0, 10.0));
    case 2:
      return last + fromSeconds(in.uniform(1.0, 1e6));
    case 3:
      if (in.flag()) return WallTime();
      return WallTime(std::chrono::seconds(static_cast<std::int32_t>(in.u32())) +
                      std::chrono::nanoseconds(in.u32() % 1'000'000'000U));
    case 4:
      return last + Duration(in.u32() % 1'000'000'000U);
    default:
      return last + fromSeconds(in.uniform(0.01, 0.2));
  }
}

/// Corners of a tag lying at a plausible floor pose, projected into the image (a detection the
/// core should use), or hostile numbers in any coordinate.
std::array<Eigen::Vector2d, 4> corners(FuzzInput& in, const vision::CameraModel& camera,
                                       const TagSpec* spec) {
  std::array<Eigen::Vector2d, 4> pixels{};
  const bool plausible = spec != nullptr && in.index(4) != 0;
  if (plausible) {
    const Eigen::Vector2d p_W(in.uniform(-1.8, 1.8), in.uniform(-1.8, 1.8));
    const Eigen::Rotation2Dd R(in.uniform(-4.0, 4.0));
    const std::array<Eigen::Vector3d, 4> local = vision::tagCornersLocal(spec->size);
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d q_W = R * local[i].head<2>() + p_W;
      const auto pixel = camera.project({q_W.x(), q_W.y(), spec->height});
      if (pixel) pixels[i] = *pixel + Eigen::Vector2d(in.uniform(-0.3, 0.3), in.uniform(-0.3, 0.3));
    }
  }
  const int hostile = plausible ? static_cast<int>(in.index(3)) : 8;  // coordinates replaced
  for (int k = 0; k < hostile; ++k) {
    pixels[in.index(4)][static_cast<Eigen::Index>(in.index(2))] = in.number(-100.0, 1100.0);
  }
  return pixels;
}

/// The margin rule, restated from the README ("Lighting"): a margin is enough when it is at least
/// the absolute floor and at least min_relative_margin times the tag's contrast; a measured
/// contrast must be a positive number; an unmeasured one counts as the largest an 8-bit image has.
bool marginEnough(double margin, const std::optional<TagContrast>& contrast,
                  const DetectionRules& rules) {
  if (!(margin >= rules.min_decision_margin)) return false;
  double c = 255.0;
  if (contrast) {
    c = contrast->light - contrast->dark;
    if (!std::isfinite(c) || !(c > 0.0)) return false;
  }
  return margin >= rules.min_relative_margin * c;
}

/// A detection the core must drop whatever its id: hamming outside [0, max_hamming], a margin that
/// is not enough, or a corner that is not finite.
bool invalid(const vision::TagDetection& d, const std::optional<TagContrast>& contrast,
             const DetectionRules& rules) {
  bool finite_corners = true;
  for (const Eigen::Vector2d& c : d.corners) finite_corners = finite_corners && c.allFinite();
  return d.hamming < 0 || d.hamming > rules.max_hamming ||
         !marginEnough(d.decision_margin, contrast, rules) || !finite_corners;
}

/// The contrast measured for a detection of `margin`: mostly one a true tag shows (the margin
/// 0.45-1 of it, in any light), else one that makes the margin too small, none, or hostile
/// numbers in either ring.
std::optional<TagContrast> contrastFor(FuzzInput& in, double margin) {
  TagContrast c;
  c.samples = 64;
  switch (in.index(6)) {
    case 0:
      return std::nullopt;
    case 1:  // a sharp border around bits near the threshold: the relative rule must refuse it
      c.dark = in.uniform(0.0, 60.0);
      c.light = c.dark + (std::isfinite(margin) ? std::abs(margin) : 1.0) * in.uniform(3.4, 20.0);
      return c;
    case 2:
      c.dark = in.number(0.0, 255.0);
      c.light = in.number(0.0, 255.0);
      return c;
    default:
      c.dark = in.uniform(0.0, 60.0);
      c.light = c.dark + (std::isfinite(margin) ? std::abs(margin) : 1.0) / in.uniform(0.45, 1.0);
      return c;
  }
}

std::uint64_t accounted(const LocalizationCounters& c) {
  return c.detections_used + c.dropped_unknown_id + c.dropped_hamming + c.dropped_margin +
         c.dropped_duplicate + c.dropped_bad_pose;
}

Problem checkState(const RobotStateOut& s, WallTime capture_time) {
  if (s.capture_time != capture_time) {
    return problem("a state not at the frame's time", robot(s.robot_id));
  }
  if (!(s.last_seen <= s.capture_time)) {
    return problem("a state last seen after its frame", robot(s.robot_id));
  }
  if ((s.status == TrackStatus::kMeasured) != (s.last_seen == s.capture_time)) {
    return problem("a state whose status and last-seen time disagree", robot(s.robot_id));
  }
  const Eigen::Matrix4d& P = s.covariance;
  if (!s.p_W.allFinite() || !s.v_W.allFinite() || !std::isfinite(s.heading) || !P.allFinite() ||
      !std::isfinite(s.heading_variance)) {
    return problem("a published state that is not finite", robot(s.robot_id));
  }
  if (!(s.heading > -std::numbers::pi && s.heading <= std::numbers::pi)) {
    return problem("a heading outside (-pi, pi]", robot(s.robot_id));
  }
  if (!(s.heading_variance >= 0.0)) {
    return problem("a negative heading variance", robot(s.robot_id));
  }
  const double scale = std::max(P.cwiseAbs().maxCoeff(), 1e-300);
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    return problem("a covariance that is not symmetric", robot(s.robot_id));
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(P);
  if (eigen.info() != Eigen::Success || eigen.eigenvalues().minCoeff() < -1e-9 * scale) {
    return problem("a covariance that is not positive semi-definite", robot(s.robot_id));
  }
  return std::nullopt;
}

/// One processDetections call and what must hold after it.
Problem detectionsEvent(FuzzInput& in, LocalizationCore& core, std::optional<WallTime>& last_time) {
  const LocalizationConfig& config = core.config();
  std::vector<vision::TagDetection> detections(in.index(7));
  // Contrasts measured (one per detection) or not (none: each judged as of kUnmeasuredContrast).
  const bool measured = in.index(4) != 0;
  std::vector<std::optional<TagContrast>> contrasts;
  for (vision::TagDetection& d : detections) {
    // Known tags 1..4 (robot id = tag id), unknown ones next to them and far away.
    d.id = in.id(0, 6);
    const TagSpec* spec = nullptr;
    for (const TagSpec& tag : config.tags) {
      if (tag.tag_id == d.id) spec = &tag;
    }
    d.hamming = in.flag() ? static_cast<int>(in.index(2)) : in.id(0, 3);
    d.decision_margin = in.flag() ? in.uniform(40.0, 120.0) : in.number(0.0, 120.0);
    d.corners = corners(in, core.camera(), spec);
    if (measured) contrasts.push_back(contrastFor(in, d.decision_margin));
  }
  const auto contrast_of = [&](std::size_t k) {
    return measured ? contrasts[k] : std::optional<TagContrast>();
  };
  const WallTime stamp = captureTime(in, last_time.value_or(kT0));
  const LocalizationCounters before = core.counters();
  const int tracked = core.trackedCount();
  const FrameResult result = measured ? core.processDetections(detections, contrasts, stamp)
                                      : core.processDetections(detections, stamp);
  const LocalizationCounters& after = core.counters();
  if (after.frames_received != before.frames_received + 1) return problem("a frame not counted");

  FrameStatus expected = FrameStatus::kProcessed;
  if (stamp <= WallTime()) {
    expected = FrameStatus::kBadStamp;
  } else if (last_time && stamp <= *last_time) {
    expected = FrameStatus::kStale;
  }
  if (result.status != expected) return problem("a frame with the wrong status");
  if (expected != FrameStatus::kProcessed) {
    const bool counted = expected == FrameStatus::kBadStamp
                             ? after.frames_bad_stamp == before.frames_bad_stamp + 1
                             : after.frames_stale == before.frames_stale + 1;
    if (!counted) return problem("a frame with a bad stamp not counted");
    if (!result.states.empty() || core.trackedCount() != tracked) {
      return problem("a frame with a bad stamp changed the tracks");
    }
    return std::nullopt;
  }
  last_time = stamp;

  if (accounted(after) - accounted(before) != detections.size()) {
    return problem("a detection neither used nor counted as dropped");
  }
  if (static_cast<std::uint64_t>(result.used) != after.detections_used - before.detections_used) {
    return problem("FrameResult.used differs from the counter");
  }
  // One sighting per detection of a known id, in order, with the rule's verdict.
  std::size_t next = 0;
  int sightings_used = 0;
  for (std::size_t k = 0; k < detections.size(); ++k) {
    const vision::TagDetection& d = detections[k];
    const bool known = std::any_of(config.tags.begin(), config.tags.end(),
                                   [&](const TagSpec& tag) { return tag.tag_id == d.id; });
    if (!known) continue;
    if (next >= result.sightings.size() || result.sightings[next].tag_id != d.id) {
      return problem("a detection of a known tag without its sighting", robot(d.id));
    }
    const TagSighting& sighting = result.sightings[next++];
    const bool enough = marginEnough(d.decision_margin, contrast_of(k), config.rules);
    if ((sighting.verdict == MarginVerdict::kAccepted) != enough) {
      return problem("a sighting whose margin verdict breaks the rule", robot(d.id));
    }
    if (sighting.used && (!enough || !sighting.pose)) {
      return problem("a sighting used against the rule or without a pose", robot(d.id));
    }
    sightings_used += sighting.used ? 1 : 0;
  }
  if (next != result.sightings.size()) return problem("a sighting of no detection");
  if (sightings_used != result.used) return problem("sightings used differ from FrameResult.used");
  int previous_id = std::numeric_limits<int>::min();
  for (const RobotStateOut& s : result.states) {
    if (Problem p = checkState(s, stamp)) return p;
    const auto spec = std::find_if(config.tags.begin(), config.tags.end(),
                                   [&](const TagSpec& tag) { return tag.robot_id == s.robot_id; });
    if (spec == config.tags.end()) return problem("a state of an unknown robot", robot(s.robot_id));
    if (!(s.robot_id > previous_id)) return problem("states not in robot id order");
    previous_id = s.robot_id;
    if (s.status != TrackStatus::kMeasured) continue;
    // Measured: its tag was seen exactly once in this frame, by a valid detection.
    int seen = 0;
    std::size_t fused = 0;
    for (std::size_t k = 0; k < detections.size(); ++k) {
      if (detections[k].id != spec->tag_id) continue;
      ++seen;
      fused = k;
    }
    if (seen != 1) return problem("a duplicate or absent detection was fused", robot(s.robot_id));
    if (invalid(detections[fused], contrast_of(fused), config.rules)) {
      std::string detail = robot(s.robot_id);
      detail += ", hamming ";
      detail += std::to_string(detections[fused].hamming);
      detail += ", margin ";
      detail += std::to_string(detections[fused].decision_margin);
      return problem("an invalid detection was fused", detail);
    }
  }
  return std::nullopt;
}

/// A frame buffer that does not match the camera (nullptr, wrong size, short buffer): dropped as
/// a bad image whatever its stamp.
Problem badFrameEvent(FuzzInput& in, LocalizationCore& core, std::optional<WallTime>& last_time) {
  static const std::vector<std::uint8_t> buffer(4096, 128);
  FrameView frame;
  frame.data = in.flag() ? buffer.data() : nullptr;
  const int w = core.camera().width();
  const int h = core.camera().height();
  switch (in.index(4)) {
    case 0:  // the camera's size, but a buffer far too short for it
      frame.width = w;
      frame.height = h;
      frame.step = static_cast<std::size_t>(w);
      frame.size = buffer.size();
      break;
    case 1:  // the right size claimed, a step shorter than a row
      frame.width = w;
      frame.height = h;
      frame.step = static_cast<std::size_t>(w) - 1 - in.index(16);
      frame.size = frame.step * static_cast<std::size_t>(h);
      break;
    default:  // another size
      frame.width = in.id(0, 64);
      frame.height = in.id(0, 64);
      frame.step = in.index(128);
      frame.size = in.index(buffer.size() + 1);
      if (frame.width == w && frame.height == h) frame.width = w + 1;
      break;
  }
  const LocalizationCounters before = core.counters();
  const int tracked = core.trackedCount();
  const FrameResult result = core.processFrame(frame, captureTime(in, last_time.value_or(kT0)));
  if (result.status != FrameStatus::kBadImage ||
      core.counters().frames_bad_image != before.frames_bad_image + 1) {
    return problem("a frame buffer that does not match the camera was not dropped as a bad image");
  }
  if (!result.states.empty() || core.trackedCount() != tracked) {
    return problem("a bad image changed the tracks");
  }
  return std::nullopt;
}

}  // namespace

hrvo::fuzz::Problem checkLocalizationSamples(std::span<const std::uint8_t> input) {
  FuzzInput in(input);
  LocalizationCore core(shippedConfig());
  std::optional<WallTime> last_time;
  for (int event = 0; event < 300 && !in.empty(); ++event) {
    Problem p = in.index(8) == 0 ? badFrameEvent(in, core, last_time)
                                 : detectionsEvent(in, core, last_time);
    if (p) return p;
  }
  return std::nullopt;
}

hrvo::fuzz::Problem checkLocalizationConfigText(std::span<const std::uint8_t> input) {
  constexpr std::string_view kOrigin = "fuzz/localization.yaml";
  return hrvo::fuzz::checkLoad<config::ConfigError, dds::DdsConfigError>(kOrigin, [&] {
    (void)parseLocalizationSettings({reinterpret_cast<const char*>(input.data()), input.size()},
                                    std::string(kOrigin));
  });
}

std::vector<std::string> localizationConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/localization/four_corners.yaml")};
}

}  // namespace hrvo::localization::fuzz
