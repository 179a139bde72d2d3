// SPDX-License-Identifier: Apache-2.0
#include "bridge_core.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hrvo/oi/commands.h"

namespace hrvo::bridge {
namespace {

namespace pid = oi::packet_id;

constexpr std::uint8_t kStreamIds[] = {
    pid::kBumpsWheelDrops, pid::kOiMode,       pid::kVoltage,
    pid::kCurrent,         pid::kBatteryCharge, pid::kBatteryCapacity,
    pid::kRequestedRightVelocity, pid::kRequestedLeftVelocity,
};

oi::BaudCode baudCode(oi::Model model) {
  return model == oi::Model::kCreate1 ? oi::BaudCode::k57600 : oi::BaudCode::k115200;
}

oi::StreamParser makeParser() {
  // The id list is fixed and valid: create() cannot fail.
  return *oi::StreamParser::create(streamPacketIds());
}

bool drivesAllowed(std::optional<oi::OiMode> mode) {
  return mode == oi::OiMode::kSafe || mode == oi::OiMode::kFull;
}

std::string robotName(const RobotConfig& config) { return "robot " + std::to_string(config.id); }

}  // namespace

std::uint32_t baudRate(oi::Model model) {
  return model == oi::Model::kCreate1 ? 57600U : 115200U;
}

double nominalWheelBase(oi::Model model) {
  return model == oi::Model::kCreate1 ? 0.258 : 0.235;
}

std::span<const std::uint8_t> streamPacketIds() { return kStreamIds; }

const char* toString(Phase phase) {
  switch (phase) {
    case Phase::kClosed: return "closed";
    case Phase::kHandshake: return "handshake";
    case Phase::kAwaitingSafe: return "awaiting-safe";
    case Phase::kActive: return "active";
    case Phase::kPassiveHold: return "passive-hold";
  }
  return "?";
}

RobotLink::RobotLink(RobotConfig config, LinkTiming timing)
    : config_(std::move(config)),
      timing_(timing),
      parser_(makeParser()),
      backoff_(timing.reconnect_backoff_min) {}

void RobotLink::tick(Time now) {
  switch (phase_) {
    case Phase::kClosed:
      if (now >= reopen_at_) {
        actions_.push_back(LinkAction::kOpen);
      }
      return;
    case Phase::kHandshake:
    case Phase::kAwaitingSafe:
      if (now - opened_at_ > timing_.handshake_timeout && last_frame_time_) {
        fail(now, LinkState::kStale, "no Safe mode within the handshake timeout");
        return;
      }
      break;
    case Phase::kActive:
    case Phase::kPassiveHold:
      break;
  }
  // Until its first frame a robot is given the handshake's time to answer: a busy host or a
  // slow radio may take longer than one link timeout to bring the stream up, and closing the
  // port again before then only restarts the wait (under load a link never came up that way).
  const Time since = last_frame_time_.value_or(opened_at_);
  const Duration allowed = last_frame_time_
                               ? timing_.link_timeout
                               : std::max(timing_.link_timeout, timing_.handshake_timeout);
  if (now - since > allowed) {
    fail(now, LinkState::kStale, "no valid sensor frame within the link timeout");
    return;
  }
  if (phase_ == Phase::kActive && driving_ && !commandFresh(now)) {
    enqueueStop(now);
    ++counters_.stale_stops;
    messages_.push_back(robotName(config_) + ": commands stopped coming; sent a stop");
  }
  // A robot that does not do what it was sent, or says it is in Passive, may still be driving:
  // stops until it shows it has stopped (a true Passive robot ignores them).
  const bool keep_stopping =
      (phase_ == Phase::kActive && not_obeying_) || phase_ == Phase::kPassiveHold;
  if (keep_stopping && now - last_stop_retry_ >= timing_.stop_retry) {
    enqueueStop(now);
    last_stop_retry_ = now;
    ++counters_.retried_stops;
  }
}

void RobotLink::onOpened(Time now) {
  ++counters_.opens;
  phase_ = Phase::kHandshake;
  opened_at_ = now;
  handshake_raw_mode_.reset();
  last_frame_time_.reset();
  mode_.reset();
  driving_ = false;
  parser_.reset();
  outbox_.clear();
  sent_ = 0;
  drive_offset_.reset();
  sent_wheels_.clear();
  not_obeying_ = false;
  // A stop before anything else: completes a stale partial command, then stops the robot.
  enqueue(oi::encodeWakeFlushPreamble());
  ++counters_.drive_commands;
  enqueue(oi::encodeStart());
  // The id list fits both models' slots (25 of 86 bytes at 57600): encodeStream cannot fail.
  const auto stream = oi::encodeStream(streamPacketIds(), baudCode(config_.model), config_.model);
  enqueue(*stream);
}

void RobotLink::onOpenFailed(Time now, const std::string& error) {
  ++counters_.open_failures;
  phase_ = Phase::kClosed;
  reopen_at_ = now + backoff_;
  backoff_ = std::min(backoff_ * 2, timing_.reconnect_backoff_max);
  const bool changed = link_state_ != LinkState::kDown;
  link_state_ = LinkState::kDown;
  if (changed) {
    messages_.push_back(robotName(config_) + ": " + error);
    emitTelemetry();
  }
}

void RobotLink::onBytes(Time now, std::span<const std::uint8_t> bytes) {
  if (!connected()) {
    return;
  }
  parser_.feed(bytes, [&](const oi::SensorData& data) { onFrame(now, data); });
}

void RobotLink::onLinkError(Time now, const std::string& reason) {
  if (connected()) {
    fail(now, LinkState::kDown, reason);
  }
}

void RobotLink::fail(Time now, LinkState reported, const std::string& reason) {
  ++counters_.link_losses;
  messages_.push_back(robotName(config_) + ": link lost (" + reason + "); reopening in " +
                      std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(backoff_).count()) +
                      " ms");
  if (reported != LinkState::kDown) {
    link_state_ = reported;
    emitTelemetry();
  }
  actions_.push_back(LinkAction::kClose);
  phase_ = Phase::kClosed;
  outbox_.clear();
  sent_ = 0;
  drive_offset_.reset();
  driving_ = false;
  sent_wheels_.clear();
  not_obeying_ = false;
  mode_.reset();
  last_frame_time_.reset();
  reopen_at_ = now + backoff_;
  backoff_ = std::min(backoff_ * 2, timing_.reconnect_backoff_max);
  link_state_ = LinkState::kDown;
  emitTelemetry();
}

void RobotLink::onFrame(Time now, const oi::SensorData& data) {
  last_frame_time_ = now;
  last_frame_ever_ = now;
  if (link_state_ != LinkState::kUp && !not_obeying_) {
    link_state_ = LinkState::kUp;
    backoff_ = timing_.reconnect_backoff_min;
  }
  bumps_ = data.bumps_wheel_drops.value_or(0);
  charge_mah_ = data.charge_mah;
  capacity_mah_ = data.capacity_mah;
  const std::uint8_t raw_mode = data.oi_mode_raw.value_or(0);

  if (phase_ == Phase::kHandshake && now - opened_at_ >= kStartSettle) {
    if (encoding_) {
      if (oi::decodeOiMode(raw_mode, *encoding_) == oi::OiMode::kPassive) sendSafe(now);
    } else {
      if (handshake_raw_mode_ != raw_mode) {
        handshake_raw_mode_ = raw_mode;
        handshake_raw_since_ = now;
      }
      const auto encoding = oi::inferOiModeEncoding(raw_mode);
      if (encoding && now - handshake_raw_since_ >= kEncodingSettle) {
        encoding_ = encoding;
        sendSafe(now);
      }
    }
  }
  mode_ = encoding_ ? oi::decodeOiMode(raw_mode, *encoding_) : std::nullopt;

  switch (phase_) {
    case Phase::kAwaitingSafe:
      if (drivesAllowed(mode_)) {
        enterActive(now);
      } else if (now - safe_sent_at_ > kSafeSettle) {
        phase_ = Phase::kPassiveHold;
        ++counters_.passive_drops;
        messages_.push_back(robotName(config_) + ": stays in " +
                            (mode_ ? oi::toString(*mode_) : "unknown") +
                            " mode after Safe (wheel drop, cliff or charger?); not driving");
      }
      break;
    case Phase::kActive:
      if (!drivesAllowed(mode_)) {
        phase_ = Phase::kPassiveHold;
        ++counters_.passive_drops;
        messages_.push_back(robotName(config_) + ": fell to " +
                            (mode_ ? oi::toString(*mode_) : "unknown") +
                            " mode (wheel drop, cliff or charger); not forced back to Safe; "
                            "sending stops");
        not_obeying_ = false;
        enqueueStop(now);
        last_stop_retry_ = now;
      } else {
        checkObeying(now, data);
      }
      break;
    case Phase::kPassiveHold:
      // Someone (an operator tool) put it back into Safe/Full.
      if (drivesAllowed(mode_)) {
        enterActive(now);
      }
      break;
    case Phase::kClosed:
    case Phase::kHandshake:
      break;
  }
  emitTelemetry();
}

void RobotLink::sendSafe(Time now) {
  enqueue(oi::encodeSafe());
  safe_sent_at_ = now;
  phase_ = Phase::kAwaitingSafe;
}

void RobotLink::enterActive(Time now) {
  phase_ = Phase::kActive;
  // What the robot requested before Safe is not this session's: obedience is judged from here.
  sent_wheels_.clear();
  not_obeying_ = false;
  if (!estop_ && !shutting_down_ && setpoint_ && commandFresh(now)) {
    enqueueDrive(now, *setpoint_);
  } else {
    enqueueStop(now);
  }
}

void RobotLink::forgetOldWheels(Time now) {
  // The commands the robot may be reporting: those of the last obey_timeout and the one before.
  while (sent_wheels_.size() >= 2 && now - sent_wheels_[1].at > timing_.obey_timeout) {
    sent_wheels_.erase(sent_wheels_.begin());
  }
}

void RobotLink::checkObeying(Time now, const oi::SensorData& data) {
  if (!data.requested_right_velocity_mm_s || !data.requested_left_velocity_mm_s ||
      sent_wheels_.empty()) {
    return;
  }
  forgetOldWheels(now);
  // Until the first command has been out for obey_timeout the robot may still report older ones.
  if (now - sent_wheels_.front().at < timing_.obey_timeout) return;
  const std::int16_t right = *data.requested_right_velocity_mm_s;
  const std::int16_t left = *data.requested_left_velocity_mm_s;
  const bool sent = std::ranges::any_of(sent_wheels_, [&](const SentWheels& wheels) {
    return wheels.right_mm_s == right && wheels.left_mm_s == left;
  });
  if (sent && not_obeying_) {
    not_obeying_ = false;
    link_state_ = LinkState::kUp;
    messages_.push_back(robotName(config_) + ": obeys again (reports the stop)");
  } else if (!sent && !not_obeying_) {
    not_obeying_ = true;
    link_state_ = LinkState::kNotObeying;
    ++counters_.not_obeying;
    const SentWheels& last = sent_wheels_.back();
    messages_.push_back(robotName(config_) + ": not obeying: it requests wheels (" +
                        std::to_string(right) + ", " + std::to_string(left) +
                        ") mm/s (right, left), the bridge sent (" +
                        std::to_string(last.right_mm_s) + ", " + std::to_string(last.left_mm_s) +
                        "); sending stops");
    enqueueStop(now);
    last_stop_retry_ = now;
  }
}

bool RobotLink::commandFresh(Time now) const {
  return setpoint_time_ && now - *setpoint_time_ <= timing_.stale_after;
}

void RobotLink::onSetpoint(Time now, const Setpoint& setpoint) {
  ++setpoints_received_;
  setpoint_ = setpoint;
  setpoint_time_ = now;
  if (phase_ == Phase::kActive && !estop_ && !shutting_down_ && !not_obeying_) {
    enqueueDrive(now, setpoint);
  }
}

void RobotLink::setEmergencyStop(Time now, bool engaged) {
  if (engaged == estop_) {
    return;
  }
  estop_ = engaged;
  if (engaged) {
    if (connected()) {
      enqueueStop(now);
    }
    return;
  }
  // Released: drive again only on a command that arrives after the release.
  setpoint_.reset();
  setpoint_time_.reset();
  if (phase_ == Phase::kPassiveHold && !shutting_down_) {
    // An operator's engage-and-release is the order to re-arm a robot that fell to Passive.
    messages_.push_back(robotName(config_) + ": emergency stop released; sending Safe again");
    sendSafe(now);
  }
}

void RobotLink::beginShutdown(Time now) {
  shutting_down_ = true;
  if (connected()) {
    enqueueStop(now);
  }
}

std::span<const std::uint8_t> RobotLink::pendingOutput() const {
  return std::span<const std::uint8_t>(outbox_).subspan(sent_);
}

void RobotLink::consumeOutput(std::size_t n) {
  sent_ = std::min(outbox_.size(), sent_ + n);
  if (drive_offset_ && sent_ > *drive_offset_) {
    drive_offset_.reset();  // begun: it can no longer be replaced
  }
  if (sent_ == outbox_.size()) {
    outbox_.clear();
    sent_ = 0;
  }
}

void RobotLink::enqueue(std::span<const std::uint8_t> bytes) {
  outbox_.insert(outbox_.end(), bytes.begin(), bytes.end());
}

void RobotLink::enqueueDrive(Time now, const Setpoint& wheels) {
  const auto bytes =
      oi::encodeDriveDirect(wheels.right_speed, wheels.left_speed, config_.max_wheel_speed);
  driving_ = bytes != oi::encodeDriveDirectMmS(0, 0);
  ++counters_.drive_commands;
  const SentWheels sent{now, oi::wheelSpeedToMmS(wheels.right_speed, config_.max_wheel_speed),
                        oi::wheelSpeedToMmS(wheels.left_speed, config_.max_wheel_speed)};
  forgetOldWheels(now);
  if (drive_offset_) {
    // Newest only: a queued command that has not begun to go out is replaced in place (the robot
    // never sees the replaced one).
    std::copy(bytes.begin(), bytes.end(),
              outbox_.begin() + static_cast<std::ptrdiff_t>(*drive_offset_));
    ++counters_.drives_coalesced;
    if (!sent_wheels_.empty()) sent_wheels_.back() = sent;
    return;
  }
  drive_offset_ = outbox_.size();
  enqueue(bytes);
  sent_wheels_.push_back(sent);
}

std::vector<LinkAction> RobotLink::takeActions() { return std::exchange(actions_, {}); }
std::vector<Telemetry> RobotLink::takeTelemetry() { return std::exchange(telemetry_, {}); }
std::vector<std::string> RobotLink::takeMessages() { return std::exchange(messages_, {}); }

void RobotLink::emitTelemetry() {
  Telemetry t;
  t.robot_id = config_.id;
  t.last_frame_time = last_frame_ever_;
  t.sequence_number = telemetry_sequence_++;
  t.link_state = link_state_;
  t.oi_mode = mode_;
  t.charge_mah = charge_mah_;
  t.capacity_mah = capacity_mah_;
  t.bumps_wheel_drops = bumps_;
  const oi::StreamParserStats& stats = parser_.stats();
  t.packets_corrupt = stats.framesCorrupt();
  t.packets_total = stats.frames_ok + t.packets_corrupt;
  t.setpoints_received = setpoints_received_;
  telemetry_.push_back(t);
}

BridgeCore::BridgeCore(const std::vector<RobotConfig>& robots, const LinkTiming& timing)
    : timing_(timing) {
  links_.reserve(robots.size());
  for (const RobotConfig& robot : robots) {
    links_.emplace_back(robot, timing);
  }
  last_stamp_.resize(links_.size());
}

RobotLink* BridgeCore::link(int id) {
  const auto it = std::find_if(links_.begin(), links_.end(),
                               [id](const RobotLink& l) { return l.config().id == id; });
  return it == links_.end() ? nullptr : &*it;
}

CommandVerdict BridgeCore::onCommand(Time now, WallTime wall_now, const CommandSample& sample) {
  ++counters_.samples_received;
  RobotLink* target = link(sample.robot_id);
  if (target == nullptr) {
    ++counters_.dropped_unknown_id;
    return CommandVerdict::kUnknownId;
  }
  if (!std::isfinite(sample.left_speed) || !std::isfinite(sample.right_speed)) {
    ++counters_.dropped_not_finite;
    return CommandVerdict::kNotFinite;
  }
  if (!sample.stamp) {
    ++counters_.dropped_out_of_range;
    return CommandVerdict::kOutOfRange;
  }
  const bool check_age = timing_.max_command_age > Duration::zero();
  if (check_age && (*sample.stamp - wall_now > timing_.max_command_age ||
                    wall_now - *sample.stamp > timing_.max_command_age)) {
    ++counters_.dropped_untimely;
    return CommandVerdict::kUntimely;
  }
  std::optional<WallTime>& last = last_stamp_[static_cast<std::size_t>(target - links_.data())];
  if (last && *sample.stamp <= *last) {
    ++counters_.dropped_stale;
    return CommandVerdict::kStale;
  }
  last = sample.stamp;
  target->onSetpoint(now, Setpoint{sample.left_speed, sample.right_speed});
  return CommandVerdict::kAccepted;
}

void BridgeCore::setEmergencyStop(Time now, bool engaged) {
  estop_ = engaged;
  for (RobotLink& l : links_) {
    l.setEmergencyStop(now, engaged);
  }
}

void BridgeCore::tick(Time now) {
  for (RobotLink& l : links_) {
    l.tick(now);
  }
}

void BridgeCore::beginShutdown(Time now) {
  for (RobotLink& l : links_) {
    l.beginShutdown(now);
  }
}

bool BridgeCore::outputDrained() const {
  return std::all_of(links_.begin(), links_.end(),
                     [](const RobotLink& l) { return l.pendingOutput().empty(); });
}

}  // namespace hrvo::bridge
