// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "hrvo/dds/dds.h"
#include "hrvo/dds/incompatible_qos.h"
#include "lighting_report.h"
#include "localization_config.h"
#include "localization_core.h"

namespace cv {
class VideoCapture;
}  // namespace cv

namespace hrvo::localization {

/// Counters of the node (beyond the core's), as published on Health.
struct NodeCounters {
  std::uint64_t frames_received = 0;    ///< frames taken from the source
  std::uint64_t frames_superseded = 0;  ///< replaced in the depth-1 queue by a newer frame
  std::uint64_t frames_other_camera = 0;  ///< CameraFrame of another camera_id
  std::uint64_t frames_bad_encoding = 0;  ///< not mono8, or data size != step * height
  std::uint64_t frames_untimely = 0;    ///< CameraFrame stamped outside source.accepted_stamps
  std::uint64_t frames_missed = 0;      ///< gaps in CameraFrame.sequence_number
  std::uint64_t samples_lost = 0;       ///< DDS sample-lost status of the frame reader
  std::uint64_t deadline_misses = 0;    ///< DDS requested-deadline-missed of the frame reader
  int frame_writers = 0;                ///< CameraFrame writers matched now
  std::uint64_t states_written = 0;     ///< RobotState samples written
  std::uint64_t write_failures = 0;     ///< RobotState writes DDS refused
};

/// The DDS side of the localization: frames from the CameraFrame topic (Reader callback) or from a
/// capture thread (OpenCV camera or file) go into a queue of depth 1 (the newest frame wins; a
/// replaced frame is counted); one processing thread (run()) feeds them to LocalizationCore and
/// writes one RobotState per tracked robot with the frame's capture stamp, and Health every
/// health_period.
class LocalizationNode {
 public:
  /// Called after the RobotStates of a frame were written, with the time from the frame's arrival
  /// (Reader callback or capture) to the last write [s] (benchmarks, tests).
  using FrameHook = std::function<void(double latency, const FrameResult& result)>;

  /// @throws dds::DdsError when the participant or an endpoint cannot be created;
  /// std::runtime_error when the camera or file cannot be opened.
  explicit LocalizationNode(const LocalizationSettings& settings, FrameHook hook = {});
  ~LocalizationNode();
  LocalizationNode(const LocalizationNode&) = delete;
  LocalizationNode& operator=(const LocalizationNode&) = delete;
  LocalizationNode(LocalizationNode&&) = delete;
  LocalizationNode& operator=(LocalizationNode&&) = delete;

  /// Processes frames until `stop` becomes true (checked at least every health period), or a file
  /// source reached its end and its last frame was processed.
  void run(const std::atomic<bool>& stop);

  /// One line of what happened since start (frames, detections, tracks, states), for the log at
  /// exit; call it when run() has returned.
  [[nodiscard]] std::string summary() const;

  /// The RobotState writer's matched readers (tests).
  [[nodiscard]] int matchedStateReaders() const { return state_writer_->matchedCount(); }

 private:
  struct Frame {
    std::vector<std::uint8_t> data;
    int width = 0;
    int height = 0;
    std::size_t step = 0;
    builtin_interfaces::msg::Time stamp;
    std::chrono::steady_clock::time_point arrival;
  };

  void onCameraFrame(const hrvo_msgs::msg::CameraFrame& sample);
  void pushFrame(Frame&& frame);
  void captureLoop();
  void process(const Frame& frame);
  void publishHealth();
  /// Health's last_error, and a warning in the log (at most one a second per `key`).
  void noteError(std::string_view key, const std::string& text);
  // The lighting report (LightingReport) when due: one line per tag in the log, at info or, when
  // the light is poor, warn (the first warning also in Health's last_error). Processing thread
  // only.
  void reportLighting(bool final);
  void reportIncompatibleQos();

  LocalizationSettings settings_;
  LocalizationCore core_;
  FrameHook hook_;
  std::map<int, std::uint32_t> sequence_;  // per robot id
  LightingReport lighting_;                // processing thread only
  std::optional<std::chrono::steady_clock::time_point> next_lighting_;
  std::vector<int> tag_ids_;               // configured, in config order

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  Frame pending_;
  bool has_pending_ = false;
  bool source_done_ = false;
  NodeCounters counters_;
  std::optional<std::uint32_t> last_sequence_;
  std::string last_error_;
  int extra_writers_reported_ = 0;  // guarded by mutex_
  hrvo::WallTime last_error_time_{};

  std::unique_ptr<cv::VideoCapture> capture_;
  std::atomic<bool> capture_stop_{false};
  std::thread capture_thread_;

  /// Remote endpoints that do not match ours because of QoS; run() takes them at least every
  /// 100 ms. Before the endpoints: outlives their callbacks.
  dds::IncompatibleQosLog incompatible_qos_;

  // Declared last: destroyed first, so no callback runs into a destroyed queue.
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Writer<hrvo_msgs::msg::RobotState>> state_writer_;
  std::unique_ptr<dds::Writer<hrvo_msgs::msg::Health>> health_writer_;
  std::unique_ptr<dds::Reader<hrvo_msgs::msg::CameraFrame>> frame_reader_;
};

}  // namespace hrvo::localization
