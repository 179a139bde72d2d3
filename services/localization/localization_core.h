// SPDX-License-Identifier: Apache-2.0
#pragma once

// The localization logic, free of DDS, threads and the wall clock: a camera frame and its capture
// time in, one plain state per robot out. Pipeline: AprilTag detection (hrvo::vision) -> floor
// pose of each tag (corners undistorted, intersected with the plane at the tag's height, 2-D
// rigid fit) -> one constant-velocity Kalman filter per robot (hrvo::estimation).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "hrvo/estimation/kalman_filter.h"
#include "hrvo/vision/camera_model.h"
#include "hrvo/vision/tag_detector.h"
#include "scan_plan.h"
#include "tag_contrast.h"

namespace hrvo::localization {

/// The calibrated camera: image size, intrinsics, distortion, pose of the camera in the floor
/// frame W (OpenCV camera frame C: x right, y down, z along the optical axis).
struct CameraConfig {
  int width = 1024;   ///< [px] > 0
  int height = 768;   ///< [px] > 0
  vision::Intrinsics intrinsics;
  vision::Distortion distortion;
  Eigen::Isometry3d X_FloorCamera = vision::CameraModel::lookingDown({0.0, 0.0, 3.5});

  [[nodiscard]] vision::CameraModel model() const {
    return {width, height, intrinsics, distortion, X_FloorCamera};
  }
};

/// One tag of the lab and the robot that carries it (face up, centred, x along the heading).
struct TagSpec {
  int tag_id = 0;            ///< tag36h11 id, 0..586
  int robot_id = 0;          ///< RobotState.robot_id, >= 0; unique
  double radius = 0.17;      ///< [m] bounding disc of the robot, > 0
  bool cooperative = true;   ///< an HRVO agent (true) or a moving obstacle (false)
  double height = 0.08;      ///< [m] height of the tag plane above the floor, >= 0
  double size = 0.15;        ///< [m] edge of the detected (black-bordered) square, > 0
};

/// Which detections are used. A detection's decision margin (libapriltag: the mean distance of
/// its data bits' grey levels from the threshold between black and white) is judged against the
/// tag's own contrast (TagContrast: its white ring minus its black border, measured in the
/// image): a true tag's bits are about half that contrast from the threshold in any light, while
/// a quad whose "bits" are texture, noise or a washed-out print sit close to the threshold
/// although its border may be sharp. See the README's "Lighting".
struct DetectionRules {
  int max_hamming = 1;               ///< bits corrected at most, in [0, 2]
  /// [grey] Absolute floor: a smaller margin is meaningless in any light (8-bit grey levels;
  /// sensor noise of sigma alone puts bits a mean 0.8 sigma from the threshold, more after the
  /// decoder's sharpening).
  double min_decision_margin = 5.0;
  /// [-] Minimum of margin / contrast, in [0, 1]. Measured on rendered frames at gains 0.1-1 and
  /// noise 0-6 grey (localization_light_bench): true tags 0.69-0.85 (27 px, blur 0.8 px), down
  /// to 0.43 (13-19 px, blur 1-1.2 px); tags whose bits are washed out to 20 % of the border's
  /// contrast <= 0.24.
  double min_relative_margin = 0.3;
  /// [m] RMS distance of the four floor corners from the fitted square; above: dropped (a
  /// mis-sized, occluded or mis-decoded quad).
  double max_fit_residual = 0.01;
};

/// [grey] The contrast assumed for a detection whose contrast was not measured (no image, or too
/// little of its border in it): the largest an 8-bit image has, so the relative rule is never
/// weaker for the lack of a measurement.
inline constexpr double kUnmeasuredContrast = 255.0;

/// How a detection's decision margin was judged (DetectionRules).
enum class MarginVerdict {
  kAccepted,
  kBelowFloor,     ///< below min_decision_margin (or not a number)
  kBelowRelative,  ///< below min_relative_margin x contrast
  kNoContrast,     ///< the measured contrast is not positive (or not a number): not a tag's border
};

/// The margin rule: accepted when margin >= max(min_decision_margin, min_relative_margin x
/// contrast) and the contrast is positive. `contrast` [grey] nullopt: not measured, taken as
/// kUnmeasuredContrast. Pure; never throws.
MarginVerdict judgeMargin(const DetectionRules& rules, double decision_margin,
                          std::optional<double> contrast);

/// [grey] The smallest accepted margin for a tag of this contrast (nullopt: not measured).
double requiredMargin(const DetectionRules& rules, std::optional<double> contrast);

/// Noise model of the per-robot filter and track management.
struct FilterConfig {
  /// [m] std-dev of a tag's floor position, per axis. Measured on rendered lab frames: error
  /// median 0.12 mm, p95 0.42 mm (partly a per-pose bias, not white); 0.4 mm gives a mean NEES
  /// of ~2.4 (4 expected), 0.2 mm ~7.8 (over-confident).
  double position_sigma = 0.0004;
  double accel_noise_density = 2e-3;  ///< [m^2/s^3] white-noise acceleration
  double initial_velocity_sigma = 0.5;  ///< [m/s] std-dev of the unknown first velocity
  /// [s] Unseen this long: lost. A track lost at the edge of the view has left it and is
  /// reported once as TrackStatus::kLeftView, then forgotten; one lost inside the view is still
  /// there (hidden, glare, a missed frame): it stays published as kPredicted, until the tag is
  /// seen again. An unseen robot (lost or not) is published as estimated at its last measurement,
  /// with that time in last_seen: consumers predict and grow it (hrvo::predictUnseen).
  double lost_after = 0.5;
  double heading_sigma = 0.003;       ///< [rad] std-dev of one heading measurement
  double heading_rate_sigma = 1.0;    ///< [rad/s] heading uncertainty growth while unseen
};

struct LocalizationConfig {
  CameraConfig camera;
  vision::TagDetectorParams detector;
  ScanConfig scan;
  DetectionRules rules;
  std::vector<TagSpec> tags;
  FilterConfig filter;
};

/// A borrowed mono8 image: `height` rows of `step` bytes (>= width), `size` bytes in all.
struct FrameView {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  int width = 0;
  int height = 0;
  std::size_t step = 0;
};

/// The floor pose of one tag from its four corners.
struct FloorPose {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m] tag centre in W
  double heading = 0.0;   ///< [rad] tag x axis in W, counter-clockwise from +x_W, (-pi, pi]
  double residual = 0.0;  ///< [m] RMS distance of the floor corners from the fitted square
};

/// What a published state says of the tag (RobotState.track_status).
enum class TrackStatus {
  kMeasured,   ///< the tag was measured in this frame
  kPredicted,  ///< unseen since last_seen: the estimate as of then, not predicted (consumers do)
  kLeftView,   ///< lost at the edge of the view: gone; reported once, then the track is dropped
};

/// The state of one robot at a frame's capture time.
struct RobotStateOut {
  int robot_id = 0;
  WallTime capture_time;  ///< the frame's capture time
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m]
  double heading = 0.0;                           ///< [rad] in (-pi, pi]
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();  ///< [m/s]
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();  ///< of (x, y, vx, vy)
  double heading_variance = 0.0;                  ///< [rad^2]
  double radius = 0.0;
  bool cooperative = true;
  TrackStatus status = TrackStatus::kMeasured;
  /// Capture time of the last frame in which the tag was measured (= capture_time when measured
  /// in this one)
  WallTime last_seen;
};

/// What happened to frames and detections since start.
struct LocalizationCounters {
  std::uint64_t frames_received = 0;
  std::uint64_t frames_processed = 0;
  std::uint64_t frames_bad_image = 0;      ///< empty, wrong size or inconsistent buffer
  std::uint64_t frames_bad_stamp = 0;      ///< capture time unset (not after the epoch)
  std::uint64_t frames_stale = 0;          ///< capture time not after the previous frame's
  std::uint64_t frames_detected_whole = 0;     ///< detected over the whole image
  std::uint64_t frames_detected_windowed = 0;  ///< detected in windows and one band (ScanConfig)
  std::uint64_t detections = 0;            ///< tags the detector found
  std::uint64_t detections_used = 0;       ///< fused into a filter
  std::uint64_t dropped_unknown_id = 0;    ///< tag id not in the config
  std::uint64_t dropped_hamming = 0;       ///< hamming < 0 or > max_hamming
  std::uint64_t dropped_margin = 0;        ///< decision margin too small (judgeMargin)
  std::uint64_t dropped_duplicate = 0;     ///< the same id more than once in one frame
  std::uint64_t dropped_bad_pose = 0;      ///< no floor intersection, not finite, bad fit
  std::uint64_t tracks_started = 0;
  std::uint64_t tracks_lost = 0;       ///< unseen for lost_after (inside the view or at its edge)
  std::uint64_t tracks_left_view = 0;  ///< of those, lost at the edge of the view and dropped
};

/// Why a frame was not processed.
enum class FrameStatus { kProcessed, kBadImage, kBadStamp, kStale };

/// One detection of a known tag id in a frame, as its margin was judged (for the lighting report).
struct TagSighting {
  int tag_id = 0;
  double decision_margin = 0.0;   ///< [grey]
  std::optional<TagContrast> contrast;  ///< nullopt: not measured
  MarginVerdict verdict = MarginVerdict::kAccepted;
  bool used = false;              ///< fused into its filter (margin, hamming, uniqueness, pose ok)
  std::optional<FloorPose> pose;  ///< when used: the floor pose it gave
};

struct FrameResult {
  FrameStatus status = FrameStatus::kProcessed;
  /// One per tracked robot, in robot id order: measured, predicted or held, and the robots that
  /// left the view in this frame.
  std::vector<RobotStateOut> states;
  int detections = 0;  ///< tags found in this frame
  int used = 0;        ///< of those, fused
  std::vector<TagSighting> sightings;  ///< the detections of known ids, in detection order
};

/// Floor pose of `tag` (of edge tag.size) from its corners (OpenCV pixels, TagDetection order), on
/// the plane z = tag.height: each corner undistorted and intersected with the plane, then the 2-D
/// rigid transform that best maps the tag's local square onto them (least squares: Kabsch /
/// Umeyama in 2-D without scale). nullopt if a ray misses the plane or the result is not finite.
std::optional<FloorPose> floorPoseOfTag(const vision::CameraModel& camera,
                                        const std::array<Eigen::Vector2d, 4>& corners,
                                        const TagSpec& tag);

class LocalizationCore {
 public:
  /// The config must be valid (loadLocalizationSettings checks it); aborts on a tag id out of
  /// range or a duplicate tag or robot id (programmer errors).
  explicit LocalizationCore(const LocalizationConfig& config);
  ~LocalizationCore();
  LocalizationCore(const LocalizationCore&) = delete;
  LocalizationCore& operator=(const LocalizationCore&) = delete;

  /// Detects the tags in `frame` and advances every track to `capture_time`. Never throws on bad
  /// data: a frame that is empty, of the wrong size, or whose time is unset (not after the epoch)
  /// or not after the previous frame's is dropped, counted and reported in the status, and
  /// changes no track.
  FrameResult processFrame(const FrameView& frame, WallTime capture_time);

  /// The same for an already-detected frame (tests and tools that detect elsewhere), with the
  /// contrast of each detection (BorderSampler; nullopt: not measured, judged as
  /// kUnmeasuredContrast). `contrasts` is empty (none measured) or one per detection; aborts
  /// otherwise (programmer error).
  FrameResult processDetections(const std::vector<vision::TagDetection>& detections,
                                const std::vector<std::optional<TagContrast>>& contrasts,
                                WallTime capture_time);
  /// Without contrasts: every margin is judged as of a tag of kUnmeasuredContrast.
  FrameResult processDetections(const std::vector<vision::TagDetection>& detections,
                                WallTime capture_time);

  [[nodiscard]] const LocalizationCounters& counters() const { return counters_; }
  [[nodiscard]] const vision::CameraModel& camera() const { return camera_; }
  [[nodiscard]] const LocalizationConfig& config() const { return config_; }
  [[nodiscard]] const BorderSampler& borderSampler() const { return *border_; }
  /// Robots tracked now: seen, and not known to have left the view.
  [[nodiscard]] int trackedCount() const;

 private:
  struct Track {
    TagSpec spec;
    estimation::ConstantVelocityKalmanFilter filter;
    WallTime last_seen;
    double heading = 0.0;
    bool held = false;  // lost inside the view: no longer predicted
    // The estimate just after the last measurement: what an unseen robot is published as.
    Eigen::Vector2d seen_p_W = Eigen::Vector2d::Zero();
    Eigen::Vector2d seen_v_W = Eigen::Vector2d::Zero();
    Eigen::Matrix4d seen_covariance = Eigen::Matrix4d::Zero();
  };

  FrameResult advance(const std::vector<vision::TagDetection>& detections,
                      const std::vector<std::optional<TagContrast>>& contrasts,
                      WallTime capture_time);
  // The whole image when nothing is tracked, a tracked tag was missed in the last frame, or
  // windows are off; else windows around the tracks' predictions and one band (ScanPlanner).
  std::vector<vision::TagDetection> detectTags(const cv::Mat& image, WallTime capture_time);
  // The status of a frame whose stamp is unset or does not move forward (counted), if so.
  std::optional<FrameStatus> rejectStamp(WallTime capture_time);
  // [m] edge of a tag's whole printed square (white ring included) from its detected edge.
  [[nodiscard]] double outerSize(double size) const;
  // True when the tag's printed square at the track's estimate is not wholly inside the image:
  // a track lost there has left the view.
  [[nodiscard]] bool atEdgeOfView(const Track& track) const;

  LocalizationConfig config_;
  vision::CameraModel camera_;
  std::unique_ptr<vision::TagDetector> detector_;
  std::unique_ptr<BorderSampler> border_;
  std::unique_ptr<ScanPlanner> planner_;
  bool detect_whole_next_ = true;
  std::map<int, std::size_t> index_of_tag_;  // tag id -> tracks_ index
  std::vector<Track> tracks_;                // in robot id order
  std::optional<WallTime> last_time_;
  LocalizationCounters counters_;
};

}  // namespace hrvo::localization
