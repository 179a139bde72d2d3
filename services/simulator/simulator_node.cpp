// SPDX-License-Identifier: Apache-2.0
#include "simulator_node.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "hrvo/dds/dds.h"
#include "hrvo/log/log.h"
#include "hrvo/sys/output_file.h"
#include "hrvo/run_logs/csv_headers.h"

namespace hrvo::simulator {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// Warnings about one robot's goals in the log at most this often (Goals come from DDS).
constexpr auto kGoalWarningPeriod = std::chrono::seconds(1);

}  // namespace

struct SimulatorNode::Dds {
  explicit Dds(const dds::ParticipantConfig& config)
      : participant(config, "simulator"), camera_writer(participant) {}
  dds::Participant participant;
  dds::Writer<hrvo_msgs::msg::CameraFrame> camera_writer;
  std::unique_ptr<dds::Reader<hrvo_msgs::msg::Goal>> goal_reader;
  hrvo_msgs::msg::CameraFrame frame_msg;
  cv::Mat frame;
  hrvo::WallTime epoch;
};

SimulatorNode::SimulatorNode(SimulatorCore& core, const SimulatorConfig& config,
                             const dds::ParticipantConfig& participant, const NodeOptions& options)
    : core_(core), config_(config), options_(options), dds_(std::make_unique<Dds>([&] {
        dds::ParticipantConfig camera = participant;  // the writer of large samples
        camera.largest_sample_bytes = cameraFrameBytes(config.camera);
        return camera;
      }())) {
  std::filesystem::create_directories(config.run_dir);
  const std::filesystem::path run_dir = std::filesystem::absolute(config.run_dir);
  if (!sys::writeFileAtomically(run_dir / "camera.yaml", core.cameraViewYaml())) {
    throw std::runtime_error((run_dir / "camera.yaml").string() + ": cannot write");
  }
  ports_.reserve(core.linkCount());
  std::ostringstream ports_file;
  ports_file << "# Written by hrvo-simulator: the serial port of each emulated robot.\nrobots:\n";
  for (std::size_t i = 0; i < core.linkCount(); ++i) {
    const std::filesystem::path link =
        run_dir / ("robot_" + std::to_string(core.robotId(i)) + ".tty");
    ports_.emplace_back(link);
    if (core.linkUp(i)) ports_.back().open();
    ports_file << "  - {id: " << core.robotId(i) << ", device: \"" << link.string() << "\"}\n";
    std::printf("hrvo-simulator: robot %d port %s (%s)\n", core.robotId(i), link.c_str(),
                ports_.back().isOpen() ? ports_.back().slavePath().c_str() : "link down");
  }
  if (!sys::writeFileAtomically(run_dir / "ports.yaml", ports_file.str())) {
    throw std::runtime_error((run_dir / "ports.yaml").string() + ": cannot write");
  }
  std::printf("hrvo-simulator: ports file %s\n", (run_dir / "ports.yaml").c_str());
  std::fflush(stdout);

  if (options.start_on_goals) {
    for (const world::RobotTruth& robot : core.world().robots()) {
      if (robot.spec.goal_W) goals_expected_.insert(robot.spec.id);
    }
    // Only its robots' goals: goals of other ids (a flood) cannot take their slots.
    dds::ReaderOptions own;
    if (!goals_expected_.empty()) {
      own.only_ids = std::vector<std::int32_t>(goals_expected_.begin(), goals_expected_.end());
    }
    dds_->goal_reader = std::make_unique<dds::Reader<hrvo_msgs::msg::Goal>>(
        dds_->participant,
        [this](const hrvo_msgs::msg::Goal& goal, const dds::SampleInfo&) {
          onGoal(goal.robot_id(), goal.x(), goal.y());
        },
        dds::ReaderEvents{}, own);
  }
  if (!options.frame_truth.empty()) frame_truth_ << run_logs::kFrameTruthHeader << '\n';

  hrvo_msgs::msg::CameraFrame& msg = dds_->frame_msg;
  msg.camera_id(config.camera.id);
  msg.width(static_cast<std::uint32_t>(config.camera.width));
  msg.height(static_cast<std::uint32_t>(config.camera.height));
  msg.step(static_cast<std::uint32_t>(config.camera.width));
  msg.encoding("mono8");
  msg.data().resize(static_cast<std::size_t>(config.camera.width) * config.camera.height);
}

SimulatorNode::~SimulatorNode() {
  // No goal callback may run into a half-destroyed node.
  if (dds_) dds_->goal_reader.reset();
  if (!options_.frame_truth.empty() &&
      !sys::writeFileAtomically(options_.frame_truth, frame_truth_.str())) {
    log::error(options_.frame_truth.string() + ": cannot write frame truth");
  }
}

void SimulatorNode::onGoal(int robot_id, double x, double y) {
  const std::lock_guard lock(goals_mutex_);
  if (!goals_expected_.contains(robot_id)) return;
  if (options_.endless && all_goals_received_.load()) {
    // The world is run()'s: the change waits there. Invalid goals are dropped by the core.
    goal_changes_[robot_id] = Eigen::Vector2d(x, y);
    return;
  }
  // The world judges arrival at the scenario's goal; a different one would never count.
  const auto& robots = core_.world().robots();
  const auto robot = std::find_if(robots.begin(), robots.end(),
                                  [&](const world::RobotTruth& r) { return r.spec.id == robot_id; });
  if (!std::isfinite(x) || !std::isfinite(y) ||
      (Eigen::Vector2d(x, y) - *robot->spec.goal_W).norm() > 1e-6) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "goal of robot %d is not the scenario's goal (got '%g, %g'); the mission "
                  "starts only with the scenario's goals",
                  robot_id, x, y);
    log::logLimited(log::Level::kWarn, "goal of robot " + std::to_string(robot_id),
                    kGoalWarningPeriod, text);
    return;
  }
  goals_received_.insert(robot_id);
  if (goals_received_.size() == goals_expected_.size()) all_goals_received_.store(true);
}

void SimulatorNode::applyGoalChanges() {
  std::map<int, Eigen::Vector2d> changes;
  {
    const std::lock_guard lock(goals_mutex_);
    changes.swap(goal_changes_);
  }
  for (const auto& [robot_id, goal_W] : changes) {
    if (!core_.setGoal(robot_id, goal_W)) {
      char text[120];
      std::snprintf(text, sizeof text, "goal of robot %d dropped (got '%g, %g')", robot_id,
                    goal_W.x(), goal_W.y());
      log::logLimited(log::Level::kWarn, "goal of robot " + std::to_string(robot_id),
                      kGoalWarningPeriod, text);
    }
  }
}

std::vector<std::filesystem::path> SimulatorNode::portPaths() const {
  std::vector<std::filesystem::path> paths;
  for (const PtyPort& port : ports_) paths.push_back(port.linkPath());
  return paths;
}

void SimulatorNode::serviceLinks() {
  for (std::size_t i = 0; i < ports_.size(); ++i) {
    PtyPort& port = ports_[i];
    const bool up = core_.linkUp(i);
    if (!up && port.isOpen()) {
      port.close();
      core_.dropLink(i);
      if (!options_.quiet) log::info("robot " + std::to_string(core_.robotId(i)) + " link down");
    } else if (up && !port.isOpen()) {
      port.open();
      if (!options_.quiet) {
        log::info("robot " + std::to_string(core_.robotId(i)) + " link up (" + port.slavePath() +
                  ")");
      }
    }
    const std::vector<std::uint8_t> bytes = core_.toHost(i);
    if (port.isOpen()) {
      bytes_dropped_ += bytes.size() - port.write(bytes);
    }
  }
}

void SimulatorNode::publishFrame() {
  const std::uint32_t sequence = core_.renderFrame(dds_->frame);
  hrvo_msgs::msg::CameraFrame& msg = dds_->frame_msg;
  // The wall time of the capture: the world's clock, plus the time it stood still (run()).
  const std::chrono::duration<double> since_start(core_.lastFrameTime() /
                                                  config_.real_time_factor + paused_);
  const hrvo::WallTime captured =
      dds_->epoch + std::chrono::duration_cast<hrvo::WallTime::duration>(since_start);
  msg.capture_stamp(dds::toStamp(captured));
  msg.sequence_number(sequence);
  const cv::Mat& frame = dds_->frame;
  for (int r = 0; r < frame.rows; ++r) {
    std::memcpy(msg.data().data() + static_cast<std::size_t>(r) * frame.cols,
                frame.ptr<std::uint8_t>(r), static_cast<std::size_t>(frame.cols));
  }
  if (!options_.frame_truth.empty() && core_.missionStarted()) {
    const std::int64_t stamp_ns = nanosSinceEpoch(captured);
    char row[160];
    for (const world::RobotTruth& robot : core_.world().robots()) {
      std::snprintf(row, sizeof row, "%u,%lld,%.4f,%d,%.6f,%.6f,%.6f\n", sequence,
                    static_cast<long long>(stamp_ns), core_.missionTime(), robot.spec.id,
                    robot.pose.x, robot.pose.y, robot.pose.theta);
      frame_truth_ << row;
    }
  }
  if (dds_->camera_writer.write(msg)) {
    ++frames_published_;
  } else {
    ++frames_refused_;
  }
}

void SimulatorNode::run() {
  const SteadyClock::time_point start = SteadyClock::now();
  dds_->epoch = std::chrono::system_clock::now();
  const double rtf = config_.real_time_factor;
  const auto wall_at = [&](double sim_time) {
    return start + std::chrono::duration_cast<SteadyClock::duration>(
                       std::chrono::duration<double>(sim_time / rtf + paused_));
  };
  // The world catches up with the wall clock by at most one frame period. When the host starves
  // it for longer, the world stands still for the rest instead (nothing in it moves, as if time
  // stood still) rather than run a burst of physics on commands given before the gap: a robot
  // would drive that far blind. The stamps then still tell the services the true capture time.
  const double catch_up = core_.framePeriod() / rtf;
  std::vector<pollfd> fds;
  std::vector<std::size_t> fd_links;
  if (core_.frameDue()) publishFrame();
  while (!core_.finished() && !stop_requested_.load()) {
    if (options_.endless && core_.missionStarted()) applyGoalChanges();
    if (!core_.missionStarted() && all_goals_received_.load()) {
      core_.startMission();
      if (options_.endless) core_.runEndlessly();
      if (!options_.quiet) {
        char text[80];
        std::snprintf(text, sizeof text, "every goal received: mission starts (clock %.3f s)",
                      core_.time());
        log::info(text);
      }
    }
    // Wait for host bytes until the next physics step is due.
    fds.clear();
    fd_links.clear();
    for (std::size_t i = 0; i < ports_.size(); ++i) {
      if (!ports_[i].isOpen()) continue;
      fds.push_back(pollfd{ports_[i].fd(), POLLIN, 0});
      fd_links.push_back(i);
    }
    const auto wait = wall_at(core_.nextStepTime()) - SteadyClock::now();
    const auto wait_ns = std::max<std::int64_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count());
    const timespec timeout{static_cast<time_t>(wait_ns / 1000000000),
                           static_cast<long>(wait_ns % 1000000000)};
    const int ready = ppoll(fds.data(), fds.size(), &timeout, nullptr);
    if (ready > 0) {
      for (std::size_t k = 0; k < fds.size(); ++k) {
        if ((fds[k].revents & POLLIN) != 0) {
          const std::vector<std::uint8_t> bytes = ports_[fd_links[k]].read();
          core_.fromHost(fd_links[k], bytes);
        }
      }
    }
    const double behind =
        std::chrono::duration<double>(SteadyClock::now() - wall_at(core_.nextStepTime())).count();
    if (behind > catch_up) {
      paused_ += behind - catch_up;
      ++pauses_;
    }
    // Catch up with wall time, one physics step at a time. Frames whose moment passed more than a
    // period ago are dropped, not rendered in a burst (which made the host later still).
    while (!core_.finished() && wall_at(core_.nextStepTime()) <= SteadyClock::now()) {
      core_.step();
      serviceLinks();
      const SteadyClock::time_point now = SteadyClock::now();
      max_lag_ =
          std::max(max_lag_, std::chrono::duration<double>(now - wall_at(core_.time())).count());
      if (!core_.frameDue()) continue;
      if (wall_at(core_.time() + core_.framePeriod()) <= now) {
        core_.dropFrame();
        ++frames_dropped_late_;
      } else {
        publishFrame();
      }
    }
  }
  if (!options_.quiet) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "mission t = %.3f s, %llu frames published, %llu refused, %llu dropped late; "
                  "%llu bytes to hosts dropped; fell behind the wall clock by up to %.3f s; "
                  "stood still %.3f s in %llu pauses (host too busy)",
                  core_.missionTime(), static_cast<unsigned long long>(frames_published_),
                  static_cast<unsigned long long>(frames_refused_),
                  static_cast<unsigned long long>(frames_dropped_late_),
                  static_cast<unsigned long long>(bytes_dropped_), max_lag_, paused_,
                  static_cast<unsigned long long>(pauses_));
    log::info(text);
  }
}

}  // namespace hrvo::simulator
