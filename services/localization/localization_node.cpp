// SPDX-License-Identifier: Apache-2.0
#include "localization_node.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <cstring>
#include <stdexcept>

#include "hrvo/log/log.h"

namespace hrvo::localization {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// Warnings of one kind in the log at most this often.
constexpr auto kWarningPeriod = std::chrono::seconds(1);
/// The lighting report: first this long after the first frame with a known tag in it (enough
/// frames for a minimum and maximum), then every kLightingPeriod, and once at exit.
constexpr auto kFirstLightingReport = std::chrono::seconds(2);
constexpr auto kLightingPeriod = std::chrono::seconds(10);

bool isIndex(const std::string& text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

std::unique_ptr<cv::VideoCapture> openSource(const SourceConfig& source) {
  auto capture = std::make_unique<cv::VideoCapture>();
  if (source.kind == SourceKind::kCamera) {
    const bool opened = isIndex(source.device)
                            ? capture->open(std::stoi(source.device), cv::CAP_V4L2)
                            : capture->open(source.device, cv::CAP_V4L2);
    if (!opened) throw std::runtime_error("cannot open camera '" + source.device + "'");
    capture->set(cv::CAP_PROP_FPS, source.frame_rate);
  } else {
    if (!capture->open(source.path.string())) {
      throw std::runtime_error("cannot open video or image sequence '" + source.path.string() +
                               "'");
    }
  }
  return capture;
}

std::uint8_t trackStatusOnWire(TrackStatus status) {
  using hrvo_msgs::msg::RobotState_Constants::TRACK_LEFT_VIEW;
  using hrvo_msgs::msg::RobotState_Constants::TRACK_MEASURED;
  using hrvo_msgs::msg::RobotState_Constants::TRACK_PREDICTED;
  switch (status) {
    case TrackStatus::kMeasured:
      return TRACK_MEASURED;
    case TrackStatus::kPredicted:
      return TRACK_PREDICTED;
    case TrackStatus::kLeftView:
      return TRACK_LEFT_VIEW;
  }
  return TRACK_PREDICTED;
}

}  // namespace

LocalizationNode::LocalizationNode(const LocalizationSettings& settings, FrameHook hook)
    : settings_(settings), core_(settings.core), hook_(std::move(hook)),
      lighting_(settings.core.rules) {
  for (const TagSpec& tag : settings_.core.tags) tag_ids_.push_back(tag.tag_id);
  if (settings_.source.kind != SourceKind::kDds) capture_ = openSource(settings_.source);

  participant_ = std::make_unique<dds::Participant>(settings_.dds, settings_.instance);
  dds::WriterEvents state_events;
  incompatible_qos_.watch(state_events, dds::TopicTraits<hrvo_msgs::msg::RobotState>::kTopic);
  state_writer_ =
      std::make_unique<dds::Writer<hrvo_msgs::msg::RobotState>>(*participant_, state_events);
  dds::WriterEvents health_events;
  incompatible_qos_.watch(health_events, dds::TopicTraits<hrvo_msgs::msg::Health>::kTopic);
  health_writer_ =
      std::make_unique<dds::Writer<hrvo_msgs::msg::Health>>(*participant_, health_events);
  if (settings_.source.kind == SourceKind::kDds) {
    dds::ReaderEvents events;
    incompatible_qos_.watch(events, dds::TopicTraits<hrvo_msgs::msg::CameraFrame>::kTopic);
    events.on_sample_lost = [this](const dds::SampleLostStatus& status) {
      const std::lock_guard lock(mutex_);
      counters_.samples_lost = static_cast<std::uint64_t>(status.total_count);
    };
    events.on_deadline_missed = [this](const dds::DeadlineMissedStatus& status) {
      const std::lock_guard lock(mutex_);
      counters_.deadline_misses = static_cast<std::uint64_t>(status.total_count);
    };
    events.on_matched = [this](const dds::MatchedStatus& status) {
      const std::lock_guard lock(mutex_);
      counters_.frame_writers = status.current_count;
    };
    frame_reader_ = std::make_unique<dds::Reader<hrvo_msgs::msg::CameraFrame>>(
        *participant_,
        [this](const hrvo_msgs::msg::CameraFrame& sample, const dds::SampleInfo&) {
          onCameraFrame(sample);
        },
        events);
  } else {
    capture_thread_ = std::thread([this] { captureLoop(); });
  }
}

LocalizationNode::~LocalizationNode() {
  frame_reader_.reset();
  capture_stop_.store(true);
  if (capture_thread_.joinable()) capture_thread_.join();
}

void LocalizationNode::onCameraFrame(const hrvo_msgs::msg::CameraFrame& sample) {
  const auto arrival = SteadyClock::now();
  {
    const std::lock_guard lock(mutex_);
    ++counters_.frames_received;
    if (sample.camera_id() != settings_.source.camera_id) {
      ++counters_.frames_other_camera;
      return;
    }
    if (dds::isValidStamp(sample.capture_stamp())) {
      // Bounded by this machine's clock: "newer wins" alone would let one frame stamped an hour
      // ahead make every true frame after it stale for that hour. (Unset stamps: the core's.)
      const WallTime stamp = dds::fromStamp(sample.capture_stamp());
      const WallTime now = wallNow();
      const double offset = seconds(stamp - now);
      if (!settings_.source.accepted_stamps.contains(stamp, now)) {
        ++counters_.frames_untimely;
        char text[160];
        std::snprintf(text, sizeof text,
                      "frame %u dropped: capture stamp %.3f s %s this clock", sample.sequence_number(),
                      std::abs(offset), offset > 0.0 ? "ahead of" : "behind");
        noteError("frame untimely", text);
        return;
      }
    }
    if (last_sequence_ && sample.sequence_number() > *last_sequence_ + 1) {
      counters_.frames_missed += sample.sequence_number() - *last_sequence_ - 1;
    }
    last_sequence_ = sample.sequence_number();
    const std::size_t expected =
        static_cast<std::size_t>(sample.step()) * static_cast<std::size_t>(sample.height());
    if (sample.encoding() != "mono8" || sample.data().size() != expected ||
        sample.step() < sample.width()) {
      ++counters_.frames_bad_encoding;
      noteError("frame encoding",
                "frame " + std::to_string(sample.sequence_number()) + " dropped: encoding '" +
                    sample.encoding() + "', " + std::to_string(sample.width()) + "x" +
                    std::to_string(sample.height()) + " step " + std::to_string(sample.step()) +
                    ", " + std::to_string(sample.data().size()) + " bytes");
      return;
    }
    if (has_pending_) ++counters_.frames_superseded;
    // Reuses the pending buffer's capacity: no allocation per frame after the first.
    pending_.data.assign(sample.data().begin(), sample.data().end());
    pending_.width = static_cast<int>(sample.width());
    pending_.height = static_cast<int>(sample.height());
    pending_.step = sample.step();
    pending_.stamp = sample.capture_stamp();
    pending_.arrival = arrival;
    has_pending_ = true;
  }
  wake_.notify_one();
}

void LocalizationNode::pushFrame(Frame&& frame) {
  {
    const std::lock_guard lock(mutex_);
    ++counters_.frames_received;
    if (has_pending_) ++counters_.frames_superseded;
    std::swap(pending_, frame);
    has_pending_ = true;
  }
  wake_.notify_one();
}

void LocalizationNode::captureLoop() {
  const bool replay = settings_.source.kind == SourceKind::kFile;
  const auto period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(1.0 / settings_.source.frame_rate));
  const hrvo::WallTime start_wall = std::chrono::system_clock::now();
  const auto start = SteadyClock::now();
  cv::Mat image;
  cv::Mat grey;
  std::int64_t index = 0;
  while (!capture_stop_.load()) {
    if (replay) std::this_thread::sleep_until(start + index * period);
    if (!capture_->read(image) || image.empty()) {
      if (replay) break;  // end of the recording
      {
        const std::lock_guard lock(mutex_);
        noteError("camera read", "camera read failed");
      }
      std::this_thread::sleep_for(period);
      continue;
    }
    Frame frame;
    frame.arrival = SteadyClock::now();
    // A live frame is stamped when read returns; a replayed one at its place in the recording.
    frame.stamp = replay ? dds::toStamp(start_wall + std::chrono::duration_cast<hrvo::WallTime::duration>(
                                                         index * period))
                         : dds::nowStamp();
    if (image.channels() == 3) {
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    } else if (image.channels() == 4) {
      cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
    } else {
      grey = image;
    }
    if (grey.depth() != CV_8U) {
      const std::lock_guard lock(mutex_);
      ++counters_.frames_bad_encoding;
      ++index;
      continue;
    }
    frame.width = grey.cols;
    frame.height = grey.rows;
    frame.step = static_cast<std::size_t>(grey.cols);
    frame.data.resize(frame.step * static_cast<std::size_t>(grey.rows));
    for (int row = 0; row < grey.rows; ++row) {
      std::memcpy(frame.data.data() + static_cast<std::size_t>(row) * frame.step, grey.ptr(row),
                  frame.step);
    }
    pushFrame(std::move(frame));
    ++index;
  }
  {
    const std::lock_guard lock(mutex_);
    source_done_ = true;
  }
  wake_.notify_one();
}

void LocalizationNode::noteError(std::string_view key, const std::string& text) {
  // Called with mutex_ held or from the processing thread with it taken here.
  last_error_ = text;
  last_error_time_ = std::chrono::system_clock::now();
  log::logLimited(log::Level::kWarn, key, kWarningPeriod, text);
}

void LocalizationNode::reportIncompatibleQos() {
  // Once per remote endpoint (IncompatibleQosLog), so not rate-limited like noteError: a foreign
  // reader or camera whose QoS does not match gets nothing, or sends nothing, silently.
  for (const std::string& message : incompatible_qos_.take()) {
    const std::lock_guard lock(mutex_);
    last_error_ = message;
    last_error_time_ = std::chrono::system_clock::now();
    log::warn(message);
  }
}

void LocalizationNode::process(const Frame& frame) {
  // Unset or malformed: the epoch, which the core drops as a bad stamp.
  const WallTime capture_time =
      dds::isValidStamp(frame.stamp) ? dds::fromStamp(frame.stamp) : WallTime();
  FrameView view;
  view.data = frame.data.data();
  view.size = frame.data.size();
  view.width = frame.width;
  view.height = frame.height;
  view.step = frame.step;
  const FrameResult result = core_.processFrame(view, capture_time);
  if (!result.sightings.empty()) {
    lighting_.add(result.sightings);
    if (!next_lighting_) next_lighting_ = SteadyClock::now() + kFirstLightingReport;
  }
  switch (result.status) {
    case FrameStatus::kProcessed:
      break;
    case FrameStatus::kBadImage: {
      const std::lock_guard lock(mutex_);
      noteError("frame size", "frame dropped: " + std::to_string(frame.width) + "x" +
                                  std::to_string(frame.height) + " does not match the camera " +
                                  std::to_string(core_.camera().width()) + "x" +
                                  std::to_string(core_.camera().height()));
      break;
    }
    case FrameStatus::kBadStamp: {
      const std::lock_guard lock(mutex_);
      noteError("frame stamp", "frame dropped: capture stamp unset or invalid");
      break;
    }
    case FrameStatus::kStale: {
      const std::lock_guard lock(mutex_);
      noteError("frame stale", "frame dropped: capture stamp did not move forward");
      break;
    }
  }
  std::uint64_t written = 0;
  std::uint64_t failures = 0;
  for (const RobotStateOut& state : result.states) {
    const double unseen = seconds(state.capture_time - state.last_seen);
    if (state.status == TrackStatus::kLeftView) {
      const std::lock_guard lock(mutex_);
      const std::string robot = "robot " + std::to_string(state.robot_id);
      noteError(robot + " view", robot + " left the camera's view");
    } else if (state.status == TrackStatus::kPredicted &&
               unseen > settings_.core.filter.lost_after) {
      const std::lock_guard lock(mutex_);
      const std::string robot = "robot " + std::to_string(state.robot_id);
      noteError(robot + " unseen", robot + " unseen for " + std::to_string(unseen) +
                                       " s inside the view: still published, held");
    }
    hrvo_msgs::msg::RobotState sample;
    sample.robot_id(state.robot_id);
    sample.capture_stamp(frame.stamp);
    sample.sequence_number(++sequence_[state.robot_id]);
    sample.x(state.p_W.x());
    sample.y(state.p_W.y());
    sample.heading(state.heading);
    sample.vx(state.v_W.x());
    sample.vy(state.v_W.y());
    std::array<double, 16> covariance{};
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 4; ++col) covariance[row * 4 + col] = state.covariance(row, col);
    }
    sample.covariance(covariance);
    sample.heading_variance(state.heading_variance);
    sample.radius(state.radius);
    sample.cooperative(state.cooperative);
    sample.last_seen_stamp(dds::toStamp(state.last_seen));
    sample.track_status(trackStatusOnWire(state.status));
    if (state_writer_->write(sample)) {
      ++written;
    } else {
      ++failures;
    }
  }
  const double latency =
      std::chrono::duration<double>(SteadyClock::now() - frame.arrival).count();
  {
    const std::lock_guard lock(mutex_);
    counters_.states_written += written;
    counters_.write_failures += failures;
  }
  if (hook_) hook_(latency, result);
}

void LocalizationNode::publishHealth() {
  const LocalizationCounters& core = core_.counters();
  hrvo_msgs::msg::Health health;
  health.instance(settings_.instance);
  health.service("localization");
  health.stamp(dds::nowStamp());
  const std::lock_guard lock(mutex_);
  const NodeCounters& node = counters_;
  health.samples_received(node.frames_received);
  health.dropped_not_finite(core.frames_bad_stamp);
  health.dropped_out_of_range(node.frames_bad_encoding + core.frames_bad_image +
                              core.dropped_hamming + core.dropped_margin +
                              core.dropped_duplicate + core.dropped_bad_pose);
  health.dropped_unknown_id(node.frames_other_camera + core.dropped_unknown_id);
  health.dropped_stale(core.frames_stale + node.frames_superseded);
  health.dropped_untimely(node.frames_untimely);
  health.samples_lost(node.samples_lost + node.frames_missed);
  health.deadline_misses(node.deadline_misses);
  // One camera source writes CameraFrame: another writer may feed the localization a fake scene.
  const int extra = std::max(0, node.frame_writers - 1);
  if (extra > extra_writers_reported_) {
    noteError("extra writers",
              std::to_string(node.frame_writers) +
                  " CameraFrame writers on the domain: another camera or a tool publishes frames");
  }
  extra_writers_reported_ = extra;
  health.extra_writers(static_cast<std::uint32_t>(extra));
  health.last_error(last_error_);
  if (!last_error_.empty()) health.last_error_stamp(dds::toStamp(last_error_time_));
  health_writer_->write(health);
}

void LocalizationNode::reportLighting(bool final) {
  const auto now = SteadyClock::now();
  if (!next_lighting_ || (!final && now < *next_lighting_) || lighting_.empty()) return;
  next_lighting_ = now + kLightingPeriod;
  std::vector<bool> warning;
  const std::vector<std::string> lines = lighting_.lines(tag_ids_, &warning);
  lighting_.clear();
  std::string first_warning;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    log::log(warning[i] ? log::Level::kWarn : log::Level::kInfo, "lighting: " + lines[i]);
    if (warning[i] && first_warning.empty()) first_warning = lines[i];
  }
  if (!first_warning.empty()) {
    const std::lock_guard lock(mutex_);
    last_error_ = "lighting: " + first_warning;
    last_error_time_ = std::chrono::system_clock::now();
  }
}

void LocalizationNode::run(const std::atomic<bool>& stop) {
  const auto health_period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(settings_.health_period));
  const auto poll = std::min<SteadyClock::duration>(health_period, std::chrono::milliseconds(100));
  auto next_health = SteadyClock::now();
  Frame working;
  while (!stop.load()) {
    bool have = false;
    bool done = false;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_until(lock, std::min(next_health, SteadyClock::now() + poll),
                       [&] { return has_pending_ || source_done_ || stop.load(); });
      if (has_pending_) {
        // Swapping keeps both buffers' capacity: the next frame is copied without allocating.
        std::swap(working, pending_);
        has_pending_ = false;
        have = true;
      }
      done = source_done_ && !has_pending_;
    }
    reportIncompatibleQos();
    if (have) process(working);
    reportLighting(false);
    if (SteadyClock::now() >= next_health) {
      publishHealth();
      next_health = SteadyClock::now() + health_period;
    }
    if (done && !have) break;
  }
  reportLighting(true);
  publishHealth();
}

std::string LocalizationNode::summary() const {
  const LocalizationCounters& core = core_.counters();  // run() has returned: ours alone
  const std::lock_guard lock(mutex_);
  const auto n = [](std::uint64_t value) { return static_cast<unsigned long long>(value); };
  char text[512];
  std::snprintf(text, sizeof text,
                "frames: %llu received, %llu processed (%llu whole, %llu in windows), %llu "
                "superseded, %llu missed; tags: %llu detected, %llu used; tracks: %llu started, "
                "%llu lost; states: %llu written",
                n(counters_.frames_received), n(core.frames_processed),
                n(core.frames_detected_whole), n(core.frames_detected_windowed),
                n(counters_.frames_superseded), n(counters_.frames_missed), n(core.detections),
                n(core.detections_used), n(core.tracks_started), n(core.tracks_lost),
                n(counters_.states_written));
  return text;
}

}  // namespace hrvo::localization
