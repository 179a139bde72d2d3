// SPDX-License-Identifier: Apache-2.0
#include "emulated_robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

#include "hrvo/oi/commands.h"
#include "hrvo/oi/stream.h"

namespace hrvo::simulator {
namespace {

constexpr double kMmPerM = 1000.0;
// Create 2 encoders: 508.8 counts per revolution of a 72 mm wheel.
constexpr double kEncoderCountsPerMm = 508.8 / (72.0 * std::numbers::pi);
constexpr double kFullSpeedMs = 0.5;  // [m/s] speed at which drive_current_ma is drawn

std::int16_t clampMmS(std::int16_t value, std::uint64_t& clamped) {
  if (value > oi::kMaxWheelSpeedMmS || value < -oi::kMaxWheelSpeedMmS) {
    ++clamped;
    return value > 0 ? oi::kMaxWheelSpeedMmS : static_cast<std::int16_t>(-oi::kMaxWheelSpeedMmS);
  }
  return value;
}

// True if `id` is in `ids`, directly or as a member of a group.
bool containsPacket(std::span<const std::uint8_t> ids, std::uint8_t id) {
  return std::ranges::any_of(ids, [id](std::uint8_t requested) {
    if (requested == id) return true;
    const auto members = oi::groupMembers(requested);
    return std::find(members.begin(), members.end(), id) != members.end();
  });
}

std::int16_t wrapInt16(double value) {
  const auto whole = static_cast<std::int64_t>(std::floor(value));
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(whole & 0xFFFF));
}

oi::BaudCode defaultBaud(oi::Model model) {
  return model == oi::Model::kCreate1 ? oi::BaudCode::k57600 : oi::BaudCode::k115200;
}

}  // namespace

EmulatedRobot::EmulatedRobot(const EmulatedRobotParams& params)
    : params_(params),
      parser_(params.model),
      baud_code_(static_cast<std::uint8_t>(defaultBaud(params.model))),
      charge_mah_(params.initial_charge_mah) {}

std::vector<oi::Command> EmulatedRobot::receive(std::span<const std::uint8_t> bytes, double t) {
  advance(t);
  if (bytes.empty()) return {};
  stats_.bytes_received += bytes.size();
  const std::size_t unknown_before = parser_.unknownOpcodes();
  std::vector<oi::Command> commands = parser_.feed(bytes);
  for (const oi::Command& command : commands) {
    ++stats_.commands;
    apply(command, t);
  }
  stats_.unknown_bytes += parser_.unknownOpcodes() - unknown_before;
  last_byte_time_ = t;
  return commands;
}

void EmulatedRobot::advance(double t) {
  if (t <= time_) return;
  // Stream frames at their own times, with the odometry up to each.
  while (streaming() && next_frame_time_ <= t) {
    integrate(next_frame_time_ - time_);
    time_ = std::max(time_, next_frame_time_);
    send(stream_ids_, true, next_frame_time_);
    next_frame_time_ += params_.stream_period;
  }
  integrate(t - time_);
  time_ = t;
  if (!parser_.idle() && params_.command_timeout > 0.0 &&
      t - last_byte_time_ > params_.command_timeout) {
    parser_.reset();
    ++stats_.truncated_commands;
  }
}

void EmulatedRobot::integrate(double dt) {
  if (!(dt > 0.0)) return;
  const double left_mm = wheels_.left * kMmPerM * dt;
  const double right_mm = wheels_.right * kMmPerM * dt;
  left_travel_mm_ += left_mm;
  right_travel_mm_ += right_mm;
  distance_mm_ += 0.5 * (left_mm + right_mm);
  angle_deg_ += (right_mm - left_mm) / (params_.wheel_base * kMmPerM) * 180.0 / std::numbers::pi;
  const double speed = 0.5 * (std::abs(wheels_.left) + std::abs(wheels_.right));
  const double current_ma = params_.idle_current_ma + params_.drive_current_ma * speed / kFullSpeedMs;
  charge_mah_ = std::max(0.0, charge_mah_ - current_ma * dt / 3600.0);
}

std::vector<TimedBytes> EmulatedRobot::takeOutput() {
  std::vector<TimedBytes> out;
  out.swap(output_);
  return out;
}

void EmulatedRobot::setWheelDrop(bool dropped, double t) {
  advance(t);
  wheel_drop_ = dropped;
  const std::uint8_t bits = oi::kWheelDropLeftBit | oi::kWheelDropRightBit;
  bumps_wheel_drops_ = dropped ? (bumps_wheel_drops_ | bits)
                               : static_cast<std::uint8_t>(bumps_wheel_drops_ & ~bits);
  if (dropped && mode_ == oi::OiMode::kSafe) {
    ++stats_.safety_stops;
    enterPassive();
  }
}

void EmulatedRobot::setBumps(bool left, bool right) {
  bumps_wheel_drops_ = static_cast<std::uint8_t>(
      (bumps_wheel_drops_ & ~(oi::kBumpLeftBit | oi::kBumpRightBit)) |
      (left ? oi::kBumpLeftBit : 0U) | (right ? oi::kBumpRightBit : 0U));
}

oi::SensorData EmulatedRobot::sensorData() const {
  oi::SensorData data;
  data.bumps_wheel_drops = bumps_wheel_drops_;
  data.distance_mm = wrapInt16(std::trunc(distance_mm_));
  data.angle_deg = wrapInt16(std::trunc(angle_deg_));
  data.charging_state = oi::ChargingState::kNotCharging;
  data.voltage_mv = params_.voltage_mv;
  const double speed = 0.5 * (std::abs(wheels_.left) + std::abs(wheels_.right));
  data.current_ma = static_cast<std::int16_t>(
      -std::lround(params_.idle_current_ma + params_.drive_current_ma * speed / kFullSpeedMs));
  data.temperature_c = 25;
  data.charge_mah = static_cast<std::uint16_t>(std::lround(charge_mah_));
  data.capacity_mah = params_.capacity_mah;
  data.charging_sources = 0;
  data.oi_mode_raw = oi::encodeOiMode(reported_mode_.value_or(mode_), params_.mode_encoding);
  data.stream_packet_count = static_cast<std::uint8_t>(std::min<std::size_t>(stream_ids_.size(), 255));
  data.requested_velocity_mm_s = requested_velocity_mm_s_;
  data.requested_radius_mm = requested_radius_mm_;
  data.requested_right_velocity_mm_s = requested_right_mm_s_;
  data.requested_left_velocity_mm_s = requested_left_mm_s_;
  if (params_.model == oi::Model::kCreate2) {
    data.left_encoder_counts = wrapInt16(left_travel_mm_ * kEncoderCountsPerMm);
    data.right_encoder_counts = wrapInt16(right_travel_mm_ * kEncoderCountsPerMm);
  }
  return data;
}

void EmulatedRobot::send(std::span<const std::uint8_t> ids, bool stream, double t) {
  const oi::SensorData data = sensorData();
  std::optional<std::vector<std::uint8_t>> bytes =
      stream ? oi::encodeStreamFrame(data, ids) : oi::encodeSensorReply(data, ids);
  if (!bytes) return;  // ids were validated when requested
  // Distance and angle are "since the last request": keep only the fractions not yet sent.
  if (containsPacket(ids, oi::packet_id::kDistance)) distance_mm_ -= std::trunc(distance_mm_);
  if (containsPacket(ids, oi::packet_id::kAngle)) angle_deg_ -= std::trunc(angle_deg_);
  if (stream) {
    ++stats_.stream_frames;
  } else {
    ++stats_.sensor_replies;
  }
  output_.push_back(TimedBytes{t, std::move(*bytes)});
}

bool EmulatedRobot::idsValid(std::span<const std::uint8_t> ids) const {
  return std::all_of(ids.begin(), ids.end(),
                     [&](std::uint8_t id) { return oi::isAvailable(id, params_.model); });
}

void EmulatedRobot::enterPassive() {
  mode_ = oi::OiMode::kPassive;
  drive(oi::cmd::DriveDirect{});
  requested_velocity_mm_s_ = 0;
  requested_radius_mm_ = 0;
}

void EmulatedRobot::drive(const oi::cmd::DriveDirect& wheels) {
  requested_right_mm_s_ = wheels.right_mm_s;
  requested_left_mm_s_ = wheels.left_mm_s;
  wheels_.right = wheels.right_mm_s / kMmPerM;
  wheels_.left = wheels.left_mm_s / kMmPerM;
}

void EmulatedRobot::apply(const oi::Command& command, double t) {
  const bool off = mode_ == oi::OiMode::kOff;
  const bool can_drive = mode_ == oi::OiMode::kSafe || mode_ == oi::OiMode::kFull;
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, oi::cmd::Start>) {
          enterPassive();
        } else if (off) {
          ++stats_.ignored_commands;
        } else if constexpr (std::is_same_v<T, oi::cmd::Baud>) {
          if (oi::baudRate(c.code)) {
            baud_code_ = c.code;
          } else {
            ++stats_.invalid_commands;
          }
        } else if constexpr (std::is_same_v<T, oi::cmd::Safe>) {
          mode_ = oi::OiMode::kSafe;
          if (wheel_drop_) {
            ++stats_.safety_stops;
            enterPassive();
          }
        } else if constexpr (std::is_same_v<T, oi::cmd::Full>) {
          mode_ = oi::OiMode::kFull;
        } else if constexpr (std::is_same_v<T, oi::cmd::DriveDirect>) {
          if (!can_drive) {
            ++stats_.ignored_commands;
            return;
          }
          drive({.right_mm_s = clampMmS(c.right_mm_s, stats_.clamped_speeds),
                 .left_mm_s = clampMmS(c.left_mm_s, stats_.clamped_speeds)});
          requested_velocity_mm_s_ =
              static_cast<std::int16_t>((requested_right_mm_s_ + requested_left_mm_s_) / 2);
          requested_radius_mm_ = 0;
        } else if constexpr (std::is_same_v<T, oi::cmd::Drive>) {
          if (!can_drive) {
            ++stats_.ignored_commands;
            return;
          }
          const std::int16_t v = clampMmS(c.velocity_mm_s, stats_.clamped_speeds);
          const double half_base_mm = 0.5 * params_.wheel_base * kMmPerM;
          double right = v;
          double left = v;
          if (c.radius_mm == oi::kDriveRadiusSpinCounterClockwise) {
            right = v;
            left = -v;
          } else if (c.radius_mm == oi::kDriveRadiusSpinClockwise) {
            right = -v;
            left = v;
          } else if (c.radius_mm != oi::kDriveRadiusStraight && c.radius_mm != 0x7FFF) {
            const double radius = std::clamp<double>(c.radius_mm, -oi::kMaxDriveRadiusMm,
                                                     oi::kMaxDriveRadiusMm);
            // v is the speed of the centre on a circle of `radius`, positive turning left.
            right = v * (radius + half_base_mm) / radius;
            left = v * (radius - half_base_mm) / radius;
          }
          const auto clamp_wheel = [](double mm_s) {
            return static_cast<std::int16_t>(
                std::lround(std::clamp<double>(mm_s, -oi::kMaxWheelSpeedMmS, oi::kMaxWheelSpeedMmS)));
          };
          drive({.right_mm_s = clamp_wheel(right), .left_mm_s = clamp_wheel(left)});
          requested_velocity_mm_s_ = v;
          requested_radius_mm_ = c.radius_mm;
        } else if constexpr (std::is_same_v<T, oi::cmd::Sensors>) {
          const std::uint8_t ids[] = {c.packet_id};
          if (!idsValid(ids)) {
            ++stats_.invalid_commands;
            return;
          }
          send(ids, false, t);
        } else if constexpr (std::is_same_v<T, oi::cmd::QueryList>) {
          if (c.packet_ids.empty() || !idsValid(c.packet_ids)) {
            ++stats_.invalid_commands;
            return;
          }
          send(c.packet_ids, false, t);
        } else if constexpr (std::is_same_v<T, oi::cmd::Stream>) {
          if (c.packet_ids.empty()) {
            stream_ids_.clear();
            return;
          }
          const auto frame_size = oi::streamFrameSize(c.packet_ids);
          const auto slot = oi::streamSlotCapacityBytes(static_cast<oi::BaudCode>(baud_code_));
          if (!idsValid(c.packet_ids) || !frame_size || *frame_size > slot) {
            ++stats_.invalid_commands;
            return;
          }
          stream_ids_ = c.packet_ids;
          streaming_ = true;
          send(stream_ids_, true, t);
          next_frame_time_ = t + params_.stream_period;
        } else if constexpr (std::is_same_v<T, oi::cmd::PauseResume>) {
          if (c.resume && !streaming() && !stream_ids_.empty()) {
            send(stream_ids_, true, t);
            next_frame_time_ = t + params_.stream_period;
          }
          streaming_ = c.resume;
        } else if constexpr (std::is_same_v<T, oi::cmd::Stop>) {
          mode_ = oi::OiMode::kOff;
          drive(oi::cmd::DriveDirect{});
          streaming_ = false;
        } else {
          static_assert(std::is_same_v<T, oi::cmd::Other>);
        }
      },
      command);
}

RobotLink::RobotLink(const EmulatedRobotParams& params, double latency)
    : robot_(params), to_robot_(latency), to_host_(latency) {}

void RobotLink::fromHost(std::span<const std::uint8_t> bytes, double t) { to_robot_.push(t, bytes); }

void RobotLink::advance(double t) {
  for (const TimedBytes& chunk : to_robot_.pop(t)) robot_.receive(chunk.bytes, chunk.time);
  robot_.advance(t);
  for (const TimedBytes& chunk : robot_.takeOutput()) to_host_.push(chunk.time, chunk.bytes);
}

std::vector<std::uint8_t> RobotLink::toHost(double t) {
  std::vector<std::uint8_t> bytes;
  for (const TimedBytes& chunk : to_host_.pop(t)) {
    bytes.insert(bytes.end(), chunk.bytes.begin(), chunk.bytes.end());
  }
  return bytes;
}

void RobotLink::setLatency(double latency) {
  to_robot_.setLatency(latency);
  to_host_.setLatency(latency);
}

std::size_t RobotLink::drop() { return to_robot_.clear() + to_host_.clear(); }

}  // namespace hrvo::simulator
