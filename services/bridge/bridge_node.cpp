// SPDX-License-Identifier: Apache-2.0
#include "bridge_node.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <limits>

#include "hrvo/serial/serial_port.h"
#include "hrvo/sys/output_file.h"
#include "hrvo/run_logs/csv_headers.h"

namespace hrvo::bridge {
namespace {

// [ns] since the epoch, as the command log writes a stamp; 0: unset.
std::int64_t logNanos(std::optional<WallTime> time) {
  return time ? nanosSinceEpoch(*time) : 0;
}

namespace msg = hrvo_msgs::msg;
using std::chrono::steady_clock;

constexpr std::size_t kMaxQueuedEvents = 1024;
constexpr std::size_t kReadChunk = 512;
constexpr int kMaxReadsPerWake = 8;  // 4 KiB per link per wake: one link cannot starve others
constexpr auto kHealthPeriod = std::chrono::seconds(1);

std::uint8_t oiModeConstant(std::optional<oi::OiMode> mode) {
  if (!mode) return msg::RobotTelemetry_Constants::OI_MODE_UNKNOWN;
  return static_cast<std::uint8_t>(*mode);  // OiMode values are the OI_MODE_* constants
}

float coulombs(std::optional<std::uint16_t> mah, bool positive) {
  if (!mah || (positive && *mah == 0)) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(*mah) * 3.6F;
}

int pollTimeoutMs(Time now, Time until) {
  if (until <= now) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
  return static_cast<int>(std::min<long long>(ms, 1000));
}

}  // namespace

BridgeNode::BridgeNode(BridgeConfig config, std::filesystem::path command_log)
    : config_(std::move(config)),
      core_(config_.robots, config_.timing),
      command_log_path_(std::move(command_log)) {
  if (!command_log_path_.empty()) {
    command_log_ << run_logs::kCommandLogHeader << '\n';
  }
  fds_.resize(core_.links().size());
  for (const RobotConfig& robot : config_.robots) {
    known_ids_.insert(robot.id);
  }
  event_fd_.reset(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
  if (!event_fd_) {
    throw std::runtime_error("eventfd: " + serial::errorText(errno));
  }
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  signal_fd_.reset(signalfd(-1, &signals, SFD_NONBLOCK | SFD_CLOEXEC));
  if (!signal_fd_) {
    throw std::runtime_error("signalfd: " + serial::errorText(errno));
  }

  participant_ = std::make_unique<dds::Participant>(config_.dds, config_.instance);
  dds::WriterEvents telemetry_events;
  incompatible_qos_.watch(telemetry_events, dds::TopicTraits<msg::RobotTelemetry>::kTopic);
  telemetry_writer_ =
      std::make_unique<dds::Writer<msg::RobotTelemetry>>(*participant_, telemetry_events);
  dds::WriterEvents health_events;
  incompatible_qos_.watch(health_events, dds::TopicTraits<msg::Health>::kTopic);
  health_writer_ = std::make_unique<dds::Writer<msg::Health>>(*participant_, health_events);
  dds::ReaderEvents command_events;
  incompatible_qos_.watch(command_events, dds::TopicTraits<msg::WheelCommand>::kTopic);
  command_events.on_sample_lost = [this](const dds::SampleLostStatus& s) {
    samples_lost_ += static_cast<std::uint64_t>(std::max(0, s.total_count_change));
  };
  command_events.on_deadline_missed = [this](const dds::DeadlineMissedStatus& s) {
    deadline_misses_ += static_cast<std::uint64_t>(std::max(0, s.total_count_change));
  };
  command_events.on_matched = [this](const dds::MatchedStatus& s) {
    command_writers_ += s.current_count_change;
  };
  if (participant_->secure()) {
    // DDS Security grants each agent the partition of its own robot only; one reader per
    // partition, and a sample whose robot_id is not the partition's robot is dropped, so that an
    // agent cannot drive another robot by writing its id.
    for (const RobotConfig& robot : config_.robots) {
      dds::ReaderOptions options;
      options.partitions = {dds::robotPartition(robot.id)};
      command_readers_.push_back(std::make_unique<dds::Reader<msg::WheelCommand>>(
          *participant_,
          [this, id = robot.id](const msg::WheelCommand& sample, const dds::SampleInfo&) {
            if (sample.robot_id() != id) {
              ++samples_received_;
              ++dropped_unknown_id_;
              return;
            }
            onWheelCommand(sample);
          },
          command_events, options));
    }
  } else {
    // Its robots' commands through a reader of their own, which commands of other ids (a
    // flood) cannot fill; those come through a second reader, to be counted and dropped.
    std::vector<std::int32_t> ids;
    for (const RobotConfig& robot : config_.robots) ids.push_back(robot.id);
    command_lanes_ = std::make_unique<dds::IdLanes<msg::WheelCommand>>(
        *participant_, ids,
        [this](const msg::WheelCommand& sample, const dds::SampleInfo&, bool) {
          onWheelCommand(sample);
        },
        command_events);
  }
  dds::ReaderEvents estop_events;
  estop_events.on_sample_lost = command_events.on_sample_lost;
  incompatible_qos_.watch(estop_events, dds::TopicTraits<msg::EmergencyStop>::kTopic);
  estop_reader_ = std::make_unique<dds::Reader<msg::EmergencyStop>>(
      *participant_,
      [this](const msg::EmergencyStop& sample, const dds::SampleInfo&) { onEmergencyStop(sample); },
      estop_events);
}

BridgeNode::~BridgeNode() {
  // Endpoints first: no callback may run once the members they touch are gone.
  estop_reader_.reset();
  command_readers_.clear();
  command_lanes_.reset();
  health_writer_.reset();
  telemetry_writer_.reset();
  participant_.reset();
}

void BridgeNode::onWheelCommand(const msg::WheelCommand& sample) {
  ++samples_received_;
  if (!known_ids_.contains(sample.robot_id())) {
    ++dropped_unknown_id_;
    return;
  }
  ReceivedCommand received;
  received.received = wallNow();
  CommandSample& command = received.command;
  command.robot_id = sample.robot_id();
  if (dds::isValidStamp(sample.stamp())) {
    command.stamp = dds::fromStamp(sample.stamp());
  }
  if (dds::isValidStamp(sample.state_capture_stamp())) {
    received.state_capture = dds::fromStamp(sample.state_capture_stamp());
  }
  command.sequence_number = sample.sequence_number();
  command.left_speed = sample.left_speed();
  command.right_speed = sample.right_speed();
  {
    const std::lock_guard lock(mutex_);
    if (events_.size() >= kMaxQueuedEvents) {
      ++dropped_overflow_;
      return;
    }
    events_.emplace_back(received);
  }
  wake();
}

void BridgeNode::onEmergencyStop(const msg::EmergencyStop& sample) {
  ++samples_received_;
  {
    // Never dropped, whatever the queue holds: an engage must always get through.
    const std::lock_guard lock(mutex_);
    events_.emplace_back(EstopEvent{sample.engaged()});
  }
  wake();
}

void BridgeNode::wake() {
  const std::uint64_t one = 1;
  // EAGAIN only if the counter is saturated, which still wakes the loop.
  [[maybe_unused]] const ssize_t n = ::write(event_fd_.get(), &one, sizeof one);
}

void BridgeNode::drainEvents(Time now) {
  std::vector<Event> events;
  {
    const std::lock_guard lock(mutex_);
    events.swap(events_);
  }
  const WallTime wall_now = std::chrono::system_clock::now();
  for (const Event& event : events) {
    if (const auto* received = std::get_if<ReceivedCommand>(&event)) {
      const CommandSample* command = &received->command;
      const CommandVerdict verdict = core_.onCommand(now, wall_now, *command);
      if (verdict == CommandVerdict::kAccepted && !command_log_path_.empty()) {
        command_log_ << command->robot_id << ',' << command->sequence_number << ','
                     << logNanos(received->state_capture) << ',' << logNanos(command->stamp)
                     << ',' << logNanos(received->received) << ',' << command->left_speed << ','
                     << command->right_speed << '\n';
      }
      if (verdict != CommandVerdict::kAccepted) {
        static constexpr const char* kWhy[] = {
            "", "unknown robot id", "speed not finite", "stamp unset",
            "stamp further than max_command_age from this clock", "stamp not moving forward"};
        report(log::Level::kWarn, "dropped WheelCommand",
               "dropped a WheelCommand for robot " + std::to_string(command->robot_id) + ": " +
                   kWhy[static_cast<int>(verdict)]);
      }
    } else {
      const bool engaged = std::get<EstopEvent>(event).engaged;
      if (engaged != core_.emergencyStopEngaged()) {
        if (engaged) {
          report(log::Level::kWarn, "emergency stop engaged",
                 "emergency stop engaged: stopping every robot");
        } else {
          report(log::Level::kInfo, "emergency stop released", "emergency stop released");
        }
      }
      core_.setEmergencyStop(now, engaged);
    }
  }
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a link's index and what poll() saw on it.
void BridgeNode::serviceLink(std::size_t index, short revents, Time now) {
  RobotLink& link = core_.links()[index];
  const int fd = fds_[index].get();
  if ((revents & POLLIN) != 0) {
    std::array<std::uint8_t, kReadChunk> buffer{};
    for (int i = 0; i < kMaxReadsPerWake; ++i) {
      const serial::IoResult r = serial::readSome(fd, buffer);
      if (r.status == serial::IoStatus::kOk) {
        link.onBytes(now, std::span<const std::uint8_t>(buffer.data(), r.bytes));
        continue;
      }
      if (r.status == serial::IoStatus::kHangUp) {
        link.onLinkError(now, r.error_number != 0 ? "read: " + serial::errorText(r.error_number)
                                                  : "read: hang-up (end of file)");
        return;
      }
      if (r.status == serial::IoStatus::kError) {
        link.onLinkError(now, "read: " + serial::errorText(r.error_number));
        return;
      }
      break;  // would block
    }
  }
  if ((revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 && link.connected()) {
    link.onLinkError(now, (revents & POLLHUP) != 0 ? "hang-up (POLLHUP)" : "POLLERR");
  }
}

void BridgeNode::carryOutActions(std::size_t index, Time now) {
  RobotLink& link = core_.links()[index];
  for (const LinkAction action : link.takeActions()) {
    if (action == LinkAction::kClose) {
      fds_[index].reset();
      continue;
    }
    fds_[index].reset();
    auto opened = serial::openSerialPort(link.config().device, baudRate(link.config().model));
    if (auto* fd = std::get_if<sys::UniqueFd>(&opened)) {
      fds_[index] = std::move(*fd);
      link.onOpened(now);
    } else {
      link.onOpenFailed(now, std::get<serial::IoError>(opened).message);
    }
  }
}

void BridgeNode::flushOutput(std::size_t index, Time now) {
  RobotLink& link = core_.links()[index];
  const int fd = fds_[index].get();
  if (fd < 0 || link.pendingOutput().empty()) return;
  if (const auto queued = serial::outputQueueBytes(fd); queued && *queued > kMaxDriverQueueBytes) {
    return;  // the tick comes back in 10 ms; newer commands meanwhile replace this one
  }
  const serial::IoResult r = serial::writeSome(fd, link.pendingOutput());
  if (r.status == serial::IoStatus::kOk) {
    link.consumeOutput(r.bytes);
  } else if (r.status != serial::IoStatus::kWouldBlock) {
    link.onLinkError(now, "write: " + serial::errorText(r.error_number));
    carryOutActions(index, now);
  }
}

void BridgeNode::publishOutputs(Time now) {
  const WallTime wall_now = std::chrono::system_clock::now();
  for (RobotLink& link : core_.links()) {
    for (const std::string& message : link.takeMessages()) {
      report(log::Level::kWarn, "robot " + std::to_string(link.config().id), message);
    }
    for (const Telemetry& t : link.takeTelemetry()) {
      msg::RobotTelemetry out;
      out.robot_id(t.robot_id);
      if (t.last_frame_time) {
        out.stamp(dds::toStamp(wall_now - std::chrono::duration_cast<WallTime::duration>(
                                              now - *t.last_frame_time)));
      }
      out.sequence_number(t.sequence_number);
      out.link_state(static_cast<std::uint8_t>(t.link_state));
      out.oi_mode(oiModeConstant(t.oi_mode));
      out.battery_charge(coulombs(t.charge_mah, false));
      out.battery_capacity(coulombs(t.capacity_mah, true));
      out.bumps_wheel_drops(t.bumps_wheel_drops);
      out.packets_total(static_cast<std::uint32_t>(t.packets_total));
      out.packets_corrupt(static_cast<std::uint32_t>(t.packets_corrupt));
      out.commands_received(static_cast<std::uint32_t>(t.setpoints_received));
      telemetry_writer_->write(out);
    }
  }
}

void BridgeNode::publishHealth() {
  const InputCounters& c = core_.counters();
  msg::Health health;
  health.instance(config_.instance);
  health.service("bridge");
  health.stamp(dds::nowStamp());
  health.samples_received(samples_received_.load());
  health.dropped_not_finite(c.dropped_not_finite);
  health.dropped_out_of_range(c.dropped_out_of_range);
  health.dropped_unknown_id(c.dropped_unknown_id + dropped_unknown_id_.load());
  health.dropped_stale(c.dropped_stale + dropped_overflow_.load());
  health.dropped_untimely(c.dropped_untimely);
  health.samples_lost(samples_lost_.load());
  health.deadline_misses(deadline_misses_.load());
  // One agent per robot writes WheelCommand: another writer (a tool, a rogue of higher ownership
  // strength, a second lab) is said once each time their number grows.
  const int robots = static_cast<int>(config_.robots.size());
  const int extra = std::max(0, command_writers_.load() - robots);
  if (extra > extra_writers_reported_) {
    report(log::Level::kWarn, "extra writers",
           std::to_string(command_writers_.load()) + " WheelCommand writers for " +
               std::to_string(robots) + " robot(s): " + std::to_string(extra) +
               " more than one agent per robot is on the domain");
  }
  extra_writers_reported_ = extra;
  health.extra_writers(static_cast<std::uint32_t>(extra));
  health.last_error(last_error_);
  if (last_error_stamp_) health.last_error_stamp(*last_error_stamp_);
  health_writer_->write(health);
}

void BridgeNode::logIncompatibleQos() {
  // Once per remote endpoint (IncompatibleQosLog), so never rate-limited: a foreign tool whose QoS
  // does not match would otherwise drive or stop nothing, silently.
  for (const std::string& message : incompatible_qos_.take()) {
    last_error_ = message;
    last_error_stamp_ = dds::nowStamp();
    log::warn(message);
  }
}

void BridgeNode::report(log::Level level, std::string_view key, const std::string& message) {
  last_error_ = message;
  last_error_stamp_ = dds::nowStamp();
  log::logLimited(level, key, kLogRepeatPeriod, message);
}

int BridgeNode::run() {
  Time next_tick = steady_clock::now();
  std::vector<pollfd> poll_fds;
  std::vector<std::size_t> link_of;  // poll_fds index -> link index
  for (;;) {
    poll_fds.clear();
    link_of.clear();
    poll_fds.push_back({signal_fd_.get(), POLLIN, 0});
    poll_fds.push_back({event_fd_.get(), POLLIN, 0});
    for (std::size_t i = 0; i < fds_.size(); ++i) {
      if (!fds_[i]) continue;
      short events = POLLIN;
      if (!core_.links()[i].pendingOutput().empty()) {
        const auto queued = serial::outputQueueBytes(fds_[i].get());
        if (!queued || *queued <= kMaxDriverQueueBytes) events |= POLLOUT;
      }
      poll_fds.push_back({fds_[i].get(), events, 0});
      link_of.push_back(i);
    }
    const int ready = ::poll(poll_fds.data(), poll_fds.size(),
                             pollTimeoutMs(steady_clock::now(), next_tick));
    if (ready < 0 && errno != EINTR) {
      report(log::Level::kError, "poll", "poll: " + serial::errorText(errno));
    }
    Time now = steady_clock::now();

    if ((poll_fds[0].revents & POLLIN) != 0) {
      signalfd_siginfo info{};
      [[maybe_unused]] const ssize_t n = ::read(signal_fd_.get(), &info, sizeof info);
      report(log::Level::kInfo, "signal",
             std::string("signal ") + (info.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM") +
                 ": stopping every robot");
      shutdown();
      return 0;
    }
    if ((poll_fds[1].revents & POLLIN) != 0) {
      std::uint64_t count = 0;
      [[maybe_unused]] const ssize_t n = ::read(event_fd_.get(), &count, sizeof count);
    }
    drainEvents(now);
    logIncompatibleQos();
    for (std::size_t k = 2; k < poll_fds.size(); ++k) {
      if (poll_fds[k].revents != 0) {
        serviceLink(link_of[k - 2], poll_fds[k].revents, now);
      }
    }
    if (now >= next_tick) {
      core_.tick(now);
      next_tick += kTickPeriod;
      if (next_tick <= now) next_tick = now + kTickPeriod;  // fell behind: do not burst
    }
    for (std::size_t i = 0; i < fds_.size(); ++i) {
      carryOutActions(i, now);
      flushOutput(i, now);
    }
    publishOutputs(now);
    if (now - last_health_ >= kHealthPeriod) {
      last_health_ = now;
      publishHealth();
    }
  }
}

void BridgeNode::shutdown() {
  Time now = steady_clock::now();
  core_.beginShutdown(now);
  const Time deadline = now + kShutdownDrainTimeout;
  for (;;) {
    bool drained = true;
    for (std::size_t i = 0; i < fds_.size(); ++i) {
      flushOutput(i, now);
      if (!fds_[i]) continue;
      const auto queued = serial::outputQueueBytes(fds_[i].get());
      if (!core_.links()[i].pendingOutput().empty() || (queued && *queued > 0)) {
        drained = false;
      }
    }
    if (drained || now >= deadline) break;
    // A bounded wait for the driver to send what it holds; no event tells that.
    ::poll(nullptr, 0, 2);
    now = steady_clock::now();
  }
  if (!core_.outputDrained()) {
    report(log::Level::kWarn, "shutdown",
           "shutdown: some stops could not be written within the drain timeout");
  }
  publishOutputs(now);
  publishHealth();
  for (sys::UniqueFd& fd : fds_) fd.reset();
  if (!command_log_path_.empty() &&
      !sys::writeFileAtomically(command_log_path_, command_log_.str())) {
    report(log::Level::kError, "command log",
           command_log_path_.string() + ": cannot write the command log");
  }
}

}  // namespace hrvo::bridge
