// SPDX-License-Identifier: Apache-2.0
#include "localization_core.h"

#include <opencv2/core/mat.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "hrvo/base/check.h"
#include "hrvo/kinematics/differential_drive.h"

namespace hrvo::localization {
namespace {

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

estimation::KalmanParams kalmanParams(const FilterConfig& filter) {
  estimation::KalmanParams params;
  params.accel_noise_density = filter.accel_noise_density;
  params.position_sigma = filter.position_sigma;
  params.initial_position_sigma = filter.position_sigma;
  params.initial_velocity_sigma = filter.initial_velocity_sigma;
  return params;
}

}  // namespace

double requiredMargin(const DetectionRules& rules, std::optional<double> contrast) {
  const double c = contrast.value_or(kUnmeasuredContrast);
  return std::max(rules.min_decision_margin, rules.min_relative_margin * c);
}

MarginVerdict judgeMargin(const DetectionRules& rules, double decision_margin,
                          std::optional<double> contrast) {
  if (!(decision_margin >= rules.min_decision_margin)) return MarginVerdict::kBelowFloor;
  // A border whose white ring is not lighter than its black square is no printed tag.
  if (contrast && !(*contrast > 0.0 && std::isfinite(*contrast))) return MarginVerdict::kNoContrast;
  if (!(decision_margin >= requiredMargin(rules, contrast))) return MarginVerdict::kBelowRelative;
  return MarginVerdict::kAccepted;
}

std::optional<FloorPose> floorPoseOfTag(const vision::CameraModel& camera,
                                        const std::array<Eigen::Vector2d, 4>& corners,
                                        const TagSpec& tag) {
  const std::array<Eigen::Vector3d, 4> local = vision::tagCornersLocal(tag.size);
  std::array<Eigen::Vector2d, 4> q_W;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!finite(corners[i])) return std::nullopt;
    // floorPoint undistorts the pixel, then intersects its ray with the plane z = height: for a
    // plane this is the plane's homography, exact for every corner.
    const std::optional<Eigen::Vector3d> p = camera.floorPoint(corners[i], tag.height);
    if (!p) return std::nullopt;
    q_W[i] = p->head<2>();
  }
  // 2-D Kabsch: the local square is centred at the origin, so the translation is the centroid of
  // the floor corners and the rotation maximises sum q_i' . R c_i, i.e.
  // theta = atan2(sum (c x q'), sum (c . q')).
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : q_W) centroid += q;
  centroid /= 4.0;
  double sum_dot = 0.0;
  double sum_cross = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d c = local[i].head<2>();
    const Eigen::Vector2d q = q_W[i] - centroid;
    sum_dot += c.dot(q);
    sum_cross += c.x() * q.y() - c.y() * q.x();
  }
  // A mirrored or collapsed quad has no proper rotation.
  if (!(sum_dot * sum_dot + sum_cross * sum_cross > 0.0)) return std::nullopt;
  const double theta = std::atan2(sum_cross, sum_dot);
  const Eigen::Rotation2Dd R(theta);
  double squared = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    squared += (R * local[i].head<2>() + centroid - q_W[i]).squaredNorm();
  }
  FloorPose pose;
  pose.p_W = centroid;
  pose.heading = kinematics::wrapAngle(theta);
  pose.residual = std::sqrt(squared / 4.0);
  if (!finite(pose.p_W) || !std::isfinite(pose.heading) || !std::isfinite(pose.residual)) {
    return std::nullopt;
  }
  return pose;
}

LocalizationCore::LocalizationCore(const LocalizationConfig& config)
    : config_(config),
      camera_(config.camera.model()),
      detector_(std::make_unique<vision::TagDetector>(config.detector)),
      border_(std::make_unique<BorderSampler>(detector_->family())) {
  std::vector<TagSpec> tags = config_.tags;
  std::sort(tags.begin(), tags.end(),
            [](const TagSpec& a, const TagSpec& b) { return a.robot_id < b.robot_id; });
  std::set<int> robots;
  const estimation::KalmanParams params = kalmanParams(config_.filter);
  for (const TagSpec& tag : tags) {
    HRVO_CHECK(tag.tag_id >= 0 && tag.tag_id < detector_->family().codeCount(),
               "tag id out of range");
    const bool new_robot = robots.insert(tag.robot_id).second;
    HRVO_CHECK(new_robot, "duplicate robot id");
    const bool new_tag = index_of_tag_.emplace(tag.tag_id, tracks_.size()).second;
    HRVO_CHECK(new_tag, "duplicate tag id");
    tracks_.push_back(Track{tag, estimation::ConstantVelocityKalmanFilter(params), {}, 0.0});
  }
  double largest = 0.0;
  double highest = 0.0;
  for (const TagSpec& tag : tags) {
    largest = std::max(largest, outerSize(tag.size));
    highest = std::max(highest, tag.height);
  }
  planner_ = std::make_unique<ScanPlanner>(camera_, config_.scan,
                                           TagExtent{.outer_size = largest, .height = highest},
                                           ScanPlanner::alignmentFor(config_.detector));
}

LocalizationCore::~LocalizationCore() = default;

int LocalizationCore::trackedCount() const {
  return static_cast<int>(std::count_if(tracks_.begin(), tracks_.end(), [](const Track& track) {
    return track.filter.initialized();
  }));
}

FrameResult LocalizationCore::processFrame(const FrameView& frame, WallTime capture_time) {
  ++counters_.frames_received;
  FrameResult result;
  const bool size_ok = frame.data != nullptr && frame.width == camera_.width() &&
                       frame.height == camera_.height() &&
                       frame.step >= static_cast<std::size_t>(frame.width) &&
                       frame.size == frame.step * static_cast<std::size_t>(frame.height);
  if (!size_ok) {
    ++counters_.frames_bad_image;
    result.status = FrameStatus::kBadImage;
    return result;
  }
  if (const auto rejected = rejectStamp(capture_time)) {
    result.status = *rejected;
    return result;
  }
  // The detector never writes into the image (TagDetector's contract), so the const_cast only
  // satisfies cv::Mat's constructor.
  const cv::Mat image(frame.height, frame.width, CV_8UC1,
                      const_cast<std::uint8_t*>(frame.data),  // NOLINT(cppcoreguidelines-pro-type-const-cast)
                      frame.step);
  const std::vector<vision::TagDetection> detections = detectTags(image, capture_time);
  std::vector<std::optional<TagContrast>> contrasts;
  contrasts.reserve(detections.size());
  for (const vision::TagDetection& detection : detections) {
    contrasts.push_back(border_->measure(image, detection));
  }
  FrameResult processed = advance(detections, contrasts, capture_time);
  // A tracked tag not found where it was predicted may be anywhere: look everywhere next time.
  // A held track (lost inside the view) is looked for in its window and by the bands.
  detect_whole_next_ = std::any_of(tracks_.begin(), tracks_.end(), [&](const Track& track) {
    return track.filter.initialized() && !track.held && track.last_seen < capture_time;
  });
  return processed;
}

std::vector<vision::TagDetection> LocalizationCore::detectTags(const cv::Mat& image,
                                                               WallTime capture_time) {
  if (!config_.scan.windows || detect_whole_next_ || trackedCount() == 0) {
    ++counters_.frames_detected_whole;
    return detector_->detect(image);
  }
  std::vector<PredictedTag> predicted;
  for (const Track& track : tracks_) {
    if (!track.filter.initialized()) continue;
    const double ahead = seconds(capture_time - track.filter.time());
    predicted.push_back({track.filter.position() + ahead * track.filter.velocity(),
                         track.spec.height, outerSize(track.spec.size)});
  }
  ++counters_.frames_detected_windowed;
  const std::vector<cv::Rect> areas = planner_->plan(predicted);
  return detectInAreas(*detector_, image, areas);
}

bool LocalizationCore::atEdgeOfView(const Track& track) const {
  // [px] a tag closer than this to the border is not wholly visible to the detector
  constexpr double kBorder = 2.0;
  const double half = 0.5 * outerSize(track.spec.size);
  const Eigen::Vector2d p_W = track.filter.position();
  for (const double dx : {-half, half}) {
    for (const double dy : {-half, half}) {
      const auto pixel =
          camera_.project(Eigen::Vector3d(p_W.x() + dx, p_W.y() + dy, track.spec.height));
      if (!pixel || !pixel->allFinite() || pixel->x() < kBorder || pixel->y() < kBorder ||
          pixel->x() > camera_.width() - 1 - kBorder || pixel->y() > camera_.height() - 1 - kBorder) {
        return true;
      }
    }
  }
  return false;
}

double LocalizationCore::outerSize(double size) const {
  const vision::TagFamily& family = detector_->family();
  return size * family.totalWidth() / family.widthAtBorder();
}

FrameResult LocalizationCore::processDetections(
    const std::vector<vision::TagDetection>& detections, WallTime capture_time) {
  return processDetections(detections, {}, capture_time);
}

FrameResult LocalizationCore::processDetections(
    const std::vector<vision::TagDetection>& detections,
    const std::vector<std::optional<TagContrast>>& contrasts, WallTime capture_time) {
  HRVO_CHECK(contrasts.empty() || contrasts.size() == detections.size(),
             "processDetections: one contrast per detection, or none");
  ++counters_.frames_received;
  FrameResult result;
  if (const auto rejected = rejectStamp(capture_time)) {
    result.status = *rejected;
    return result;
  }
  return advance(detections, contrasts, capture_time);
}

std::optional<FrameStatus> LocalizationCore::rejectStamp(WallTime capture_time) {
  if (capture_time <= WallTime()) {
    ++counters_.frames_bad_stamp;
    return FrameStatus::kBadStamp;
  }
  // Frames must move the filters' clock forward; checked before the (costly) detection.
  if (last_time_ && capture_time <= *last_time_) {
    ++counters_.frames_stale;
    return FrameStatus::kStale;
  }
  return std::nullopt;
}

FrameResult LocalizationCore::advance(const std::vector<vision::TagDetection>& detections,
                                      const std::vector<std::optional<TagContrast>>& contrasts,
                                      WallTime capture_time) {
  last_time_ = capture_time;
  ++counters_.frames_processed;
  FrameResult result;
  result.detections = static_cast<int>(detections.size());
  counters_.detections += detections.size();

  // Ids seen more than once in this frame are ambiguous: all of their detections are dropped.
  std::map<int, int> seen_count;
  for (const vision::TagDetection& detection : detections) ++seen_count[detection.id];

  std::vector<std::optional<FloorPose>> measured(tracks_.size());
  for (std::size_t k = 0; k < detections.size(); ++k) {
    const vision::TagDetection& detection = detections[k];
    const auto found = index_of_tag_.find(detection.id);
    if (found == index_of_tag_.end()) {
      ++counters_.dropped_unknown_id;
      continue;
    }
    TagSighting& sighting = result.sightings.emplace_back();
    sighting.tag_id = detection.id;
    sighting.decision_margin = detection.decision_margin;
    if (!contrasts.empty()) sighting.contrast = contrasts[k];
    std::optional<double> contrast;
    if (sighting.contrast) contrast = sighting.contrast->contrast();
    sighting.verdict = judgeMargin(config_.rules, detection.decision_margin, contrast);
    if (detection.hamming < 0 || detection.hamming > config_.rules.max_hamming) {
      ++counters_.dropped_hamming;
      continue;
    }
    if (sighting.verdict != MarginVerdict::kAccepted) {
      ++counters_.dropped_margin;
      continue;
    }
    if (seen_count[detection.id] > 1) {
      ++counters_.dropped_duplicate;
      continue;
    }
    const TagSpec& spec = tracks_[found->second].spec;
    const std::optional<FloorPose> pose = floorPoseOfTag(camera_, detection.corners, spec);
    if (!pose || pose->residual > config_.rules.max_fit_residual) {
      ++counters_.dropped_bad_pose;
      continue;
    }
    measured[found->second] = pose;
    sighting.used = true;
    sighting.pose = pose;
  }

  const FilterConfig& filter = config_.filter;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& track = tracks_[i];
    const std::optional<FloorPose>& pose = measured[i];
    // Unseen for longer than lost_after, frames in between or not (the camera may pause, a stamp
    // may leap ahead): lost. Seen again, it starts a new track: its old velocity means nothing.
    const bool gap =
        track.filter.initialized() && seconds(capture_time - track.last_seen) > filter.lost_after;
    if (gap && pose) track.filter = estimation::ConstantVelocityKalmanFilter(kalmanParams(filter));
    TrackStatus status = TrackStatus::kMeasured;
    if (pose) {
      if (!track.filter.initialized()) {
        track.filter.initialize(pose->p_W, capture_time);
        ++counters_.tracks_started;
      } else if (!track.filter.update(pose->p_W, capture_time)) {
        // Cannot happen with a finite pose and a forward time; count it rather than trust it.
        ++counters_.dropped_bad_pose;
        for (TagSighting& sighting : result.sightings) {
          if (sighting.tag_id == track.spec.tag_id) {
            sighting.used = false;
            sighting.pose.reset();
          }
        }
        continue;
      }
      track.last_seen = capture_time;
      track.heading = pose->heading;
      track.held = false;
      track.seen_p_W = track.filter.position();
      track.seen_v_W = track.filter.velocity();
      track.seen_covariance = track.filter.covariance();
      ++counters_.detections_used;
      ++result.used;
    } else if (!track.filter.initialized()) {
      continue;
    } else if (track.held) {
      status = TrackStatus::kPredicted;
    } else if (!gap) {
      // Every track is predicted to every frame, seen or not, for lost_after (where to look).
      track.filter.predict(capture_time);
      status = TrackStatus::kPredicted;
    } else {
      // Lost now. Never predicted across a longer gap (a leap of the stamps would overflow the
      // covariance): held. A robot is never forgotten because it was not seen, only because it
      // left the view.
      ++counters_.tracks_lost;
      if (atEdgeOfView(track)) {
        status = TrackStatus::kLeftView;
        ++counters_.tracks_left_view;
      } else {
        track.held = true;
        status = TrackStatus::kPredicted;
      }
    }
    RobotStateOut out;
    out.robot_id = track.spec.robot_id;
    out.capture_time = capture_time;
    out.p_W = track.seen_p_W;
    out.v_W = track.seen_v_W;
    out.covariance = track.seen_covariance;
    out.heading = track.heading;
    const double unseen = seconds(capture_time - track.last_seen);
    // Capped at a heading uniform over the circle (pi^2 / 3): a held track stays finite whatever
    // the stamps do.
    const double drift = std::min(filter.heading_rate_sigma * unseen, std::numbers::pi);
    out.heading_variance = std::min(filter.heading_sigma * filter.heading_sigma + drift * drift,
                                    std::numbers::pi * std::numbers::pi / 3.0);
    out.radius = track.spec.radius;
    out.cooperative = track.spec.cooperative;
    out.status = status;
    out.last_seen = track.last_seen;
    if (status == TrackStatus::kLeftView) {
      track.filter = estimation::ConstantVelocityKalmanFilter(kalmanParams(filter));
      track.held = false;
    }
    result.states.push_back(out);
  }
  return result;
}

}  // namespace hrvo::localization
