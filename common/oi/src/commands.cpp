// SPDX-License-Identifier: Apache-2.0
#include "hrvo/oi/commands.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "hrvo/oi/stream.h"

namespace hrvo::oi {
namespace {

constexpr std::size_t kMaxListLength = 255;
constexpr std::int16_t kDriveRadiusStraightAlt = 32767;  // 0x7FFF, also "straight"

void appendInt16(std::int16_t value, std::vector<std::uint8_t>& out) {
  const auto bits = static_cast<std::uint16_t>(value);
  out.push_back(static_cast<std::uint8_t>(bits >> 8U));
  out.push_back(static_cast<std::uint8_t>(bits & 0xFFU));
}

std::array<std::uint8_t, 5> opcodeTwoInt16(std::uint8_t op, std::int16_t first,
                                           std::int16_t second) {
  const auto a = static_cast<std::uint16_t>(first);
  const auto b = static_cast<std::uint16_t>(second);
  return {op, static_cast<std::uint8_t>(a >> 8U), static_cast<std::uint8_t>(a & 0xFFU),
          static_cast<std::uint8_t>(b >> 8U), static_cast<std::uint8_t>(b & 0xFFU)};
}

std::int16_t clampSpeed(std::int16_t mm_s) {
  return std::clamp<std::int16_t>(mm_s, -kMaxWheelSpeedMmS, kMaxWheelSpeedMmS);
}

std::optional<std::vector<std::uint8_t>> encodeIdList(std::uint8_t op,
                                                      std::span<const std::uint8_t> ids) {
  if (ids.empty() || ids.size() > kMaxListLength || !dataSize(ids)) {
    return std::nullopt;
  }
  std::vector<std::uint8_t> out;
  out.reserve(ids.size() + 2);
  out.push_back(op);
  out.push_back(static_cast<std::uint8_t>(ids.size()));
  out.insert(out.end(), ids.begin(), ids.end());
  return out;
}

}  // namespace

std::optional<std::uint32_t> baudRate(std::uint8_t code) {
  static constexpr std::array<std::uint32_t, 12> kRates = {
      300, 600, 1200, 2400, 4800, 9600, 14400, 19200, 28800, 38400, 57600, 115200};
  if (code >= kRates.size()) {
    return std::nullopt;
  }
  return kRates[code];
}

std::size_t streamSlotCapacityBytes(BaudCode code) {
  // 10 bits per byte (8N1), 15 ms per slot: baud * 15 / 10000 bytes.
  return static_cast<std::size_t>(*baudRate(static_cast<std::uint8_t>(code))) * 15U / 10000U;
}

std::array<std::uint8_t, 1> encodeStart() { return {opcode::kStart}; }
std::array<std::uint8_t, 2> encodeBaud(BaudCode code) {
  return {opcode::kBaud, static_cast<std::uint8_t>(code)};
}
std::array<std::uint8_t, 1> encodeSafe() { return {opcode::kSafe}; }
std::array<std::uint8_t, 1> encodeFull() { return {opcode::kFull}; }
std::array<std::uint8_t, 1> encodeStop() { return {opcode::kStop}; }

std::int16_t wheelSpeedToMmS(double speed, double max_speed) {
  if (!std::isfinite(speed) || std::isnan(max_speed)) {
    return 0;
  }
  // The small epsilon keeps e.g. 0.29 m/s (289.99999... mm/s) at 290.
  const double limit_mm_s = std::floor(
      std::min(static_cast<double>(kMaxWheelSpeedMmS), std::fabs(max_speed) * 1000.0) + 1e-9);
  const double mm_s = std::clamp(speed * 1000.0, -limit_mm_s, limit_mm_s);
  return static_cast<std::int16_t>(std::lround(mm_s));
}

std::array<std::uint8_t, 5> encodeDriveDirect(double right_speed, double left_speed,
                                              double max_speed) {
  return opcodeTwoInt16(opcode::kDriveDirect, wheelSpeedToMmS(right_speed, max_speed),
                        wheelSpeedToMmS(left_speed, max_speed));
}

std::array<std::uint8_t, 5> encodeDriveDirectMmS(std::int16_t right_mm_s, std::int16_t left_mm_s) {
  return opcodeTwoInt16(opcode::kDriveDirect, clampSpeed(right_mm_s), clampSpeed(left_mm_s));
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the order of Drive (137) on the wire.
std::array<std::uint8_t, 5> encodeDrive(std::int16_t velocity_mm_s, std::int16_t radius_mm) {
  const bool special = radius_mm == kDriveRadiusStraight || radius_mm == kDriveRadiusStraightAlt;
  const std::int16_t radius =
      special ? radius_mm
              : std::clamp<std::int16_t>(radius_mm, -kMaxDriveRadiusMm, kMaxDriveRadiusMm);
  return opcodeTwoInt16(opcode::kDrive, clampSpeed(velocity_mm_s), radius);
}

std::optional<std::array<std::uint8_t, 2>> encodeSensors(std::uint8_t packet_id) {
  if (!packetDataSize(packet_id)) {
    return std::nullopt;
  }
  return std::array<std::uint8_t, 2>{opcode::kSensors, packet_id};
}

std::optional<std::vector<std::uint8_t>> encodeQueryList(std::span<const std::uint8_t> ids) {
  return encodeIdList(opcode::kQueryList, ids);
}

std::optional<std::vector<std::uint8_t>> encodeStream(std::span<const std::uint8_t> ids,
                                                      BaudCode baud, std::optional<Model> model) {
  const auto frame_size = streamFrameSize(ids);
  if (!frame_size || *frame_size > streamSlotCapacityBytes(baud)) {
    return std::nullopt;
  }
  if (model && !std::all_of(ids.begin(), ids.end(),
                            [&model](std::uint8_t id) { return isAvailable(id, *model); })) {
    return std::nullopt;
  }
  return encodeIdList(opcode::kStream, ids);
}

std::array<std::uint8_t, 2> encodePauseResume(bool resume) {
  return {opcode::kPauseResumeStream, static_cast<std::uint8_t>(resume ? 1 : 0)};
}

std::array<std::uint8_t, kWakeFlushZeroBytes + 5> encodeWakeFlushPreamble() {
  std::array<std::uint8_t, kWakeFlushZeroBytes + 5> out{};
  out[kWakeFlushZeroBytes] = opcode::kDriveDirect;
  return out;
}

std::vector<std::uint8_t> encodeCommand(const Command& command) {
  std::vector<std::uint8_t> out;
  const auto list = [&out](std::uint8_t op, const std::vector<std::uint8_t>& ids) {
    const std::size_t n = std::min(ids.size(), kMaxListLength);
    out.push_back(op);
    out.push_back(static_cast<std::uint8_t>(n));
    out.insert(out.end(), ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(n));
  };
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, cmd::Start>) {
          out.push_back(opcode::kStart);
        } else if constexpr (std::is_same_v<T, cmd::Baud>) {
          out = {opcode::kBaud, c.code};
        } else if constexpr (std::is_same_v<T, cmd::Safe>) {
          out.push_back(opcode::kSafe);
        } else if constexpr (std::is_same_v<T, cmd::Full>) {
          out.push_back(opcode::kFull);
        } else if constexpr (std::is_same_v<T, cmd::Drive>) {
          out.push_back(opcode::kDrive);
          appendInt16(c.velocity_mm_s, out);
          appendInt16(c.radius_mm, out);
        } else if constexpr (std::is_same_v<T, cmd::DriveDirect>) {
          out.push_back(opcode::kDriveDirect);
          appendInt16(c.right_mm_s, out);
          appendInt16(c.left_mm_s, out);
        } else if constexpr (std::is_same_v<T, cmd::Sensors>) {
          out = {opcode::kSensors, c.packet_id};
        } else if constexpr (std::is_same_v<T, cmd::QueryList>) {
          list(opcode::kQueryList, c.packet_ids);
        } else if constexpr (std::is_same_v<T, cmd::Stream>) {
          list(opcode::kStream, c.packet_ids);
        } else if constexpr (std::is_same_v<T, cmd::PauseResume>) {
          out = {opcode::kPauseResumeStream, static_cast<std::uint8_t>(c.resume ? 1 : 0)};
        } else if constexpr (std::is_same_v<T, cmd::Stop>) {
          out.push_back(opcode::kStop);
        } else {
          static_assert(std::is_same_v<T, cmd::Other>);
          out.push_back(c.opcode);
          out.insert(out.end(), c.data.begin(), c.data.end());
        }
      },
      command);
  return out;
}

}  // namespace hrvo::oi
