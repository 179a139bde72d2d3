// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "hrvo/oi/packets.h"

namespace hrvo::oi {

/// Command opcodes this codec encodes or parses by name.
namespace opcode {
inline constexpr std::uint8_t kReset = 7;  ///< Create 2
inline constexpr std::uint8_t kStart = 128;
inline constexpr std::uint8_t kBaud = 129;
inline constexpr std::uint8_t kControl = 130;  ///< same as Safe
inline constexpr std::uint8_t kSafe = 131;
inline constexpr std::uint8_t kFull = 132;
inline constexpr std::uint8_t kDrive = 137;
inline constexpr std::uint8_t kLeds = 139;
inline constexpr std::uint8_t kSong = 140;
inline constexpr std::uint8_t kSensors = 142;
inline constexpr std::uint8_t kDriveDirect = 145;
inline constexpr std::uint8_t kStream = 148;
inline constexpr std::uint8_t kQueryList = 149;
inline constexpr std::uint8_t kPauseResumeStream = 150;
inline constexpr std::uint8_t kScript = 152;  ///< Create 1
inline constexpr std::uint8_t kStop = 173;    ///< Create 2
}  // namespace opcode

/// Baud codes of the Baud command (129).
enum class BaudCode : std::uint8_t {
  k300 = 0, k600 = 1, k1200 = 2, k2400 = 3, k4800 = 4, k9600 = 5, k14400 = 6,
  k19200 = 7, k28800 = 8, k38400 = 9, k57600 = 10, k115200 = 11,
};

/// [bit/s] of `code`, or nullopt for a byte that is no baud code (> 11).
std::optional<std::uint32_t> baudRate(std::uint8_t code);

/// [bytes] a stream frame may take in one 15 ms slot at `code` (8N1: baud / 10 * 0.015,
/// rounded down): 86 at 57600, 172 at 115200.
std::size_t streamSlotCapacityBytes(BaudCode code);

/// Hardware limit of a wheel speed and of the Drive velocity.
inline constexpr std::int16_t kMaxWheelSpeedMmS = 500;
/// [m/s] The same limit in the units of the settings.
inline constexpr double kMaxWheelSpeed = kMaxWheelSpeedMmS / 1000.0;
/// Limits of the Drive (137) radius; beyond them use the special radii.
inline constexpr std::int16_t kMaxDriveRadiusMm = 2000;
inline constexpr std::int16_t kDriveRadiusStraight = -32768;           ///< 0x8000
inline constexpr std::int16_t kDriveRadiusSpinClockwise = -1;          ///< 0xFFFF
inline constexpr std::int16_t kDriveRadiusSpinCounterClockwise = 1;    ///< 0x0001

/// [128] Start: OI to Passive. Must come first.
std::array<std::uint8_t, 1> encodeStart();
/// [129][code] Baud. The host must wait 100 ms before sending at the new rate.
std::array<std::uint8_t, 2> encodeBaud(BaudCode code);
/// [131] Safe mode.
std::array<std::uint8_t, 1> encodeSafe();
/// [132] Full mode.
std::array<std::uint8_t, 1> encodeFull();
/// [173] Stop: OI off (Create 2 only).
std::array<std::uint8_t, 1> encodeStop();

/// Wheel speed [m/s] to the wire [mm/s]: rounded to the nearest mm/s (halves away from zero)
/// and clamped to +-min(500 mm/s, |max_speed| [m/s]). NaN (speed or limit) gives 0.
std::int16_t wheelSpeedToMmS(double speed, double max_speed = 0.5);

/// [145][right hi][right lo][left hi][left lo] Drive Direct: right wheel first, each [m/s]
/// converted by wheelSpeedToMmS with the caller's limit `max_speed` [m/s]. Safe/Full only.
std::array<std::uint8_t, 5> encodeDriveDirect(double right_speed, double left_speed,
                                              double max_speed = 0.5);
/// Drive Direct from wire values [mm/s], clamped to +-500.
std::array<std::uint8_t, 5> encodeDriveDirectMmS(std::int16_t right_mm_s, std::int16_t left_mm_s);

/// [137][vel hi][vel lo][radius hi][radius lo] Drive: velocity [mm/s] clamped to +-500; radius
/// [mm] clamped to +-2000 unless it is one of the special radii kDriveRadius*.
std::array<std::uint8_t, 5> encodeDrive(std::int16_t velocity_mm_s, std::int16_t radius_mm);

/// [142][id] Sensors: one packet or group. nullopt for an unknown id.
std::optional<std::array<std::uint8_t, 2>> encodeSensors(std::uint8_t packet_id);

/// [149][n][ids...] Query List. nullopt if `ids` is empty, longer than 255 or has an unknown id.
std::optional<std::vector<std::uint8_t>> encodeQueryList(std::span<const std::uint8_t> ids);

/// [148][n][ids...] Stream. nullopt if `ids` is empty, longer than 255, has an unknown id, has
/// an id `model` lacks (when given), or if the frame [19][N][ids+data][checksum] would exceed
/// streamSlotCapacityBytes(baud): more than that corrupts the stream.
std::optional<std::vector<std::uint8_t>> encodeStream(std::span<const std::uint8_t> ids,
                                                      BaudCode baud,
                                                      std::optional<Model> model = std::nullopt);

/// [150][0 or 1] Pause (false) or resume (true) the stream.
std::array<std::uint8_t, 2> encodePauseResume(bool resume);

/// Zero bytes that complete any command the robot may still wait on (the OI waits for all
/// data bytes: up to 4 for Drive / Drive Direct) — a Drive Direct of which only the opcode
/// arrived completes as a stop. Extra zeros are ignored by the robot (0 is no opcode).
inline constexpr std::size_t kWakeFlushZeroBytes = 4;

/// Preamble to send after (re)opening a link, before Start: kWakeFlushZeroBytes zeros, then a
/// Drive Direct stop. The zeros complete a stale partial Drive / Drive Direct (possibly with
/// one stale high byte, so not surely a stop); the explicit stop then stops the robot
/// whatever had been pending (ignored in Passive, where it does not drive anyway).
std::array<std::uint8_t, kWakeFlushZeroBytes + 5> encodeWakeFlushPreamble();

/// Commands as the robot receives them (CommandParser), wire units.
namespace cmd {
struct Start { friend bool operator==(const Start&, const Start&) = default; };
struct Baud {
  std::uint8_t code = 0;  ///< BaudCode value; may be out of range as received
  friend bool operator==(const Baud&, const Baud&) = default;
};
/// Safe (131) or Control (130).
struct Safe { friend bool operator==(const Safe&, const Safe&) = default; };
struct Full { friend bool operator==(const Full&, const Full&) = default; };
struct Drive {
  std::int16_t velocity_mm_s = 0;  ///< [mm/s] as received (not clamped)
  std::int16_t radius_mm = 0;      ///< [mm] or a special radius
  friend bool operator==(const Drive&, const Drive&) = default;
};
struct DriveDirect {
  std::int16_t right_mm_s = 0;  ///< [mm/s] as received (not clamped)
  std::int16_t left_mm_s = 0;   ///< [mm/s] as received (not clamped)
  friend bool operator==(const DriveDirect&, const DriveDirect&) = default;
};
struct Sensors {
  std::uint8_t packet_id = 0;
  friend bool operator==(const Sensors&, const Sensors&) = default;
};
struct QueryList {
  std::vector<std::uint8_t> packet_ids;
  friend bool operator==(const QueryList&, const QueryList&) = default;
};
struct Stream {
  std::vector<std::uint8_t> packet_ids;
  friend bool operator==(const Stream&, const Stream&) = default;
};
struct PauseResume {
  bool resume = false;  ///< data byte 1 (0 pauses; other values are taken as resume)
  friend bool operator==(const PauseResume&, const PauseResume&) = default;
};
struct Stop { friend bool operator==(const Stop&, const Stop&) = default; };
/// Any other known opcode (LEDs, Song, Play, ...) with its data bytes, so the parser stays in
/// step with the real robot.
struct Other {
  std::uint8_t opcode = 0;
  std::vector<std::uint8_t> data;
  friend bool operator==(const Other&, const Other&) = default;
};
}  // namespace cmd

using Command = std::variant<cmd::Start, cmd::Baud, cmd::Safe, cmd::Full, cmd::Drive,
                             cmd::DriveDirect, cmd::Sensors, cmd::QueryList, cmd::Stream,
                             cmd::PauseResume, cmd::Stop, cmd::Other>;

/// The wire bytes of `command`, verbatim (no clamping): what CommandParser would read back.
/// QueryList / Stream id lists longer than 255 are truncated to 255.
std::vector<std::uint8_t> encodeCommand(const Command& command);

}  // namespace hrvo::oi
