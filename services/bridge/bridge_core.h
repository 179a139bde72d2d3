// SPDX-License-Identifier: Apache-2.0
#pragma once

// The bridge's logic, free of DDS, threads, file descriptors and the wall clock: one RobotLink
// state machine per robot and the BridgeCore that validates commands and owns the links. Time
// comes in as an argument; bytes come in and go out as spans; actions (open, close) and
// telemetry come out as plain structs for the node to carry out and publish.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hrvo/base/time.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/oi/packets.h"
#include "hrvo/oi/stream_parser.h"

namespace hrvo::bridge {

/// Monotonic time of the bridge's own deadlines (steady clock: command timeouts must not jump with
/// the wall clock); tests pass a fake one. Message stamps are hrvo::WallTime.
using Time = SteadyTime;

/// One robot of the bridge's YAML.
struct RobotConfig {
  int id = 0;                      ///< robot id of WheelCommand / RobotTelemetry, >= 0
  std::string device;              ///< serial device, e.g. /dev/rfcomm0
  oi::Model model = oi::Model::kCreate2;
  double wheel_base = 0.235;       ///< [m], (0, 1]
  double max_wheel_speed = 0.5;    ///< [m/s], (0, 0.5]: Drive Direct is clamped to it
};

/// [bit/s] the model's Open Interface runs at: 57600 (Create 1), 115200 (Create 2).
std::uint32_t baudRate(oi::Model model);
/// [m] the model's nominal wheel base: 0.258 (Create 1), 0.235 (Create 2).
double nominalWheelBase(oi::Model model);

/// Timing of every link. Defaults are the README's.
struct LinkTiming {
  Duration command_period = std::chrono::nanoseconds(66'666'667);  ///< [s] agents' period, 1/15 s
  /// [s] no command for this long while driving: the robot is sent a stop.
  Duration stale_after = std::chrono::nanoseconds(200'000'000);
  Duration link_timeout = std::chrono::milliseconds(200);  ///< no valid frame: link lost
  /// From opening to Safe mode confirmed; beyond it the link is reopened.
  Duration handshake_timeout = std::chrono::milliseconds(1000);
  Duration reconnect_backoff_min = std::chrono::milliseconds(100);  ///< first reopen delay
  Duration reconnect_backoff_max = std::chrono::milliseconds(2000);  ///< backoff cap
  /// A command whose stamp is further than this from the bridge's wall clock (either way) is
  /// dropped as stale (past) or out of range (future); zero disables the check.
  Duration max_command_age = std::chrono::milliseconds(1000);
  /// In Safe/Full the robot's requested wheel speeds (packets 41/42) must be one of the Drive
  /// Directs sent within this long, or the last one before: otherwise it is not obeying (it
  /// stopped hearing commands, or another writer drives it).
  Duration obey_timeout = std::chrono::milliseconds(300);
  /// A robot not obeying, or one that reports Passive, is sent a stop this often, until it
  /// reports the stop (or Safe/Full again).
  Duration stop_retry = std::chrono::milliseconds(100);
};

/// Sensor packets the bridge streams: bumps and wheel drops, OI mode, battery voltage, current,
/// charge and capacity, requested right and left wheel speeds (25 bytes per 15 ms frame).
std::span<const std::uint8_t> streamPacketIds();

/// Stream frames come every 15 ms; after Start the bridge ignores frames younger than this for
/// inferring the OI-mode encoding (frames sent before the robot saw Start).
inline constexpr Duration kStartSettle = std::chrono::milliseconds(15);
/// The first handshake learns the OI-mode encoding from the mode byte after Start, once it has
/// stayed the same this long: a robot still streaming from an earlier session (a bridge restart)
/// sends its old mode until Start reaches it, one radio round trip (~100 ms) later. Later
/// handshakes know the encoding and send Safe at the first Passive frame.
inline constexpr Duration kEncodingSettle = std::chrono::milliseconds(250);
/// After Safe was sent, Passive that lasts longer than this means the robot refused Safe.
inline constexpr Duration kSafeSettle = std::chrono::milliseconds(150);

/// RobotTelemetry.link_state values.
enum class LinkState : std::uint8_t {
  kUnknown = 0,
  kUp = 1,
  kStale = 2,
  kDown = 3,
  kNotObeying = 4,  ///< frames arrive, but the robot's requested wheel speeds are not what was sent
};

/// Where a link's state machine is.
enum class Phase : std::uint8_t {
  kClosed,        ///< no device open; reopened at the scheduled time
  kHandshake,     ///< opened: stop + Start + Stream sent, waiting for a frame in Passive
  kAwaitingSafe,  ///< Safe sent, waiting for a frame that shows Safe
  kActive,        ///< Safe or Full: wheel commands are sent
  kPassiveHold,   ///< the robot fell to (or stayed in) Passive: reported, not forced back
};
const char* toString(Phase phase);

/// What the node must do with the link's device.
enum class LinkAction : std::uint8_t {
  kOpen,   ///< open the device, then call onOpened() or onOpenFailed()
  kClose,  ///< close the device (unsent output is already discarded)
};

/// One RobotTelemetry sample, in plain values.
struct Telemetry {
  int robot_id = 0;
  std::optional<Time> last_frame_time;  ///< when the last valid frame arrived
  std::uint32_t sequence_number = 0;    ///< +1 per sample of this robot
  LinkState link_state = LinkState::kUnknown;
  std::optional<oi::OiMode> oi_mode;    ///< nullopt until reported (and decodable)
  std::optional<std::uint16_t> charge_mah;    ///< packet 25 [mAh]
  std::optional<std::uint16_t> capacity_mah;  ///< packet 26 [mAh]
  std::uint8_t bumps_wheel_drops = 0;         ///< packet 7 bits
  std::uint64_t packets_total = 0;    ///< frames seen: valid + corrupt
  std::uint64_t packets_corrupt = 0;  ///< frames rejected by checksum, layout or range
  std::uint64_t setpoints_received = 0;  ///< validated wheel commands taken (onSetpoint)
};

/// Counters of one link since start.
struct LinkCounters {
  std::uint64_t opens = 0;              ///< devices opened
  std::uint64_t open_failures = 0;      ///< open attempts that failed
  std::uint64_t link_losses = 0;        ///< hang-ups, I/O errors, link and handshake timeouts
  std::uint64_t drive_commands = 0;     ///< Drive Direct commands queued (stops included)
  std::uint64_t drives_coalesced = 0;   ///< queued commands replaced by a newer one before sending
  std::uint64_t stale_stops = 0;        ///< stops sent because commands stopped coming
  std::uint64_t passive_drops = 0;      ///< times the robot was found in Passive after Safe
  std::uint64_t not_obeying = 0;        ///< times the robot was found not doing what was sent
  std::uint64_t retried_stops = 0;      ///< stops resent to a robot not obeying or in Passive
};

/// A validated wheel command for one robot [m/s] (finite).
struct Setpoint {
  double left_speed = 0.0;
  double right_speed = 0.0;
};

/// The state machine of one robot's serial link.
///
/// Inputs: tick(now) about every 10 ms; the results of the actions (onOpened, onOpenFailed);
/// bytes read (onBytes); link failures (onLinkError: hang-up, EIO, a write error); validated
/// setpoints; the emergency-stop state; shutdown. Outputs: the bytes to write
/// (pendingOutput/consumeOutput), actions, telemetry and log messages.
///
/// On (re)open it sends the wake/flush preamble (zeros, then a Drive Direct stop) before
/// anything else, then Start and the Stream request; the first frame in Passive tells the
/// OI-mode encoding (mode or mode + 1), after which Safe is sent. Wheel commands are sent only
/// in Safe/Full, not under emergency stop, and only the newest: a Drive Direct that has not
/// begun to go out is replaced by a newer one. A link with no valid frame for link_timeout, or
/// that fails, is closed and reopened after a backoff that doubles up to its cap.
///
/// The bridge does not trust that what it sent was done: in Safe/Full every frame's requested
/// wheel speeds must be a Drive Direct sent within obey_timeout (or the last before). A robot
/// that reports anything else is not obeying (LinkState::kNotObeying): it gets stops every
/// stop_retry, and no wheel command, until it reports the stop. A robot reporting Passive gets
/// stops too (ignored by a true Passive robot; they stop one that only says so).
class RobotLink {
 public:
  RobotLink(RobotConfig config, LinkTiming timing);

  void tick(Time now);
  void onOpened(Time now);
  void onOpenFailed(Time now, const std::string& error);
  void onBytes(Time now, std::span<const std::uint8_t> bytes);
  /// The device hung up or failed (read 0 / EIO, POLLHUP / POLLERR, a write error).
  void onLinkError(Time now, const std::string& reason);
  /// The newest validated command for this robot.
  void onSetpoint(Time now, const Setpoint& setpoint);
  void setEmergencyStop(Time now, bool engaged);
  /// Queues a stop; nothing but stops is sent afterwards.
  void beginShutdown(Time now);

  /// Bytes to write now, in order; after writing n of them call consumeOutput(n).
  [[nodiscard]] std::span<const std::uint8_t> pendingOutput() const;
  void consumeOutput(std::size_t n);
  std::vector<LinkAction> takeActions();
  std::vector<Telemetry> takeTelemetry();
  /// One-line warnings (link lost, Passive, ...), for a rate-limited log and Health.last_error.
  std::vector<std::string> takeMessages();

  [[nodiscard]] const RobotConfig& config() const { return config_; }
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] LinkState linkState() const { return link_state_; }
  [[nodiscard]] bool connected() const { return phase_ != Phase::kClosed; }
  [[nodiscard]] const LinkCounters& counters() const { return counters_; }
  [[nodiscard]] const oi::StreamParserStats& parserStats() const { return parser_.stats(); }
  [[nodiscard]] std::optional<oi::OiModeEncoding> oiModeEncoding() const { return encoding_; }
  /// [s] the delay before the next reopen after a failure.
  [[nodiscard]] Duration currentBackoff() const { return backoff_; }

 private:
  void onFrame(Time now, const oi::SensorData& data);
  void fail(Time now, LinkState reported, const std::string& reason);
  void enqueue(std::span<const std::uint8_t> bytes);
  // Takes the Setpoint whole: two loose speeds are easily swapped (the wire sends right first).
  void enqueueDrive(Time now, const Setpoint& wheels);
  void enqueueStop(Time now) { enqueueDrive(now, Setpoint{}); }
  // Checks a frame's requested wheel speeds against what was sent (Active phase).
  void checkObeying(Time now, const oi::SensorData& data);
  void forgetOldWheels(Time now);
  void sendSafe(Time now);
  void enterActive(Time now);
  [[nodiscard]] bool commandFresh(Time now) const;
  void emitTelemetry();

  RobotConfig config_;
  LinkTiming timing_;
  oi::StreamParser parser_;

  Phase phase_ = Phase::kClosed;
  LinkState link_state_ = LinkState::kUnknown;
  Time reopen_at_{};  // epoch: open at the first tick
  Duration backoff_;
  Time opened_at_{};
  Time safe_sent_at_{};
  std::optional<Time> last_frame_time_;  // this connection
  std::optional<Time> last_frame_ever_;  // for telemetry
  std::optional<oi::OiModeEncoding> encoding_;  // kept across reconnects: same firmware
  std::optional<std::uint8_t> handshake_raw_mode_;  // the mode byte, and since when, while
  Time handshake_raw_since_{};                      // learning the encoding
  std::optional<oi::OiMode> mode_;
  std::optional<std::uint16_t> charge_mah_;
  std::optional<std::uint16_t> capacity_mah_;
  std::uint8_t bumps_ = 0;

  bool estop_ = false;
  bool shutting_down_ = false;
  std::uint64_t setpoints_received_ = 0;
  std::optional<Setpoint> setpoint_;
  std::optional<Time> setpoint_time_;
  bool driving_ = false;  // the last Drive Direct queued was not a stop
  struct SentWheels {
    Time at;
    std::int16_t right_mm_s;
    std::int16_t left_mm_s;
  };
  // Drive Directs of this connection queued within obey_timeout, and the last one before.
  std::vector<SentWheels> sent_wheels_;
  bool not_obeying_ = false;
  Time last_stop_retry_{};

  std::vector<std::uint8_t> outbox_;
  std::size_t sent_ = 0;                     // bytes of outbox_ already written
  std::optional<std::size_t> drive_offset_;  // a queued Drive Direct not yet begun

  std::vector<LinkAction> actions_;
  std::vector<Telemetry> telemetry_;
  std::vector<std::string> messages_;
  std::uint32_t telemetry_sequence_ = 0;
  LinkCounters counters_;
};

/// One WheelCommand as received, in plain values.
struct CommandSample {
  int robot_id = 0;
  std::optional<WallTime> stamp;  ///< nullopt: unset or malformed
  std::uint32_t sequence_number = 0;
  double left_speed = 0.0;   ///< [m/s]
  double right_speed = 0.0;  ///< [m/s]
};

/// Why a command was dropped (or kAccepted).
enum class CommandVerdict : std::uint8_t {
  kAccepted,
  kUnknownId,
  kNotFinite,
  kOutOfRange,  ///< unset stamp
  kUntimely,    ///< stamped further than max_command_age ahead of or behind the bridge's clock
  kStale,       ///< stamp not after the last accepted one
};

/// Input counters, as published on Health.
struct InputCounters {
  std::uint64_t samples_received = 0;
  std::uint64_t dropped_not_finite = 0;
  std::uint64_t dropped_out_of_range = 0;
  std::uint64_t dropped_unknown_id = 0;
  std::uint64_t dropped_stale = 0;
  std::uint64_t dropped_untimely = 0;
};

/// All links of the bridge, and the checks every command passes before it can move a robot.
class BridgeCore {
 public:
  /// `robots` must have unique ids (the config loader checks it).
  BridgeCore(const std::vector<RobotConfig>& robots, const LinkTiming& timing);

  /// Validates `sample` (known id, finite speeds, a stamp that is set, moves forward and is not
  /// older than max_command_age against `wall_now`) and hands it to its link.
  CommandVerdict onCommand(Time now, WallTime wall_now, const CommandSample& sample);
  void setEmergencyStop(Time now, bool engaged);
  void tick(Time now);
  void beginShutdown(Time now);

  std::vector<RobotLink>& links() { return links_; }
  [[nodiscard]] const std::vector<RobotLink>& links() const { return links_; }
  /// The link of robot `id`, or nullptr.
  RobotLink* link(int id);
  [[nodiscard]] const InputCounters& counters() const { return counters_; }
  [[nodiscard]] bool emergencyStopEngaged() const { return estop_; }
  /// True when no link has bytes left to write.
  [[nodiscard]] bool outputDrained() const;

 private:
  LinkTiming timing_;
  std::vector<RobotLink> links_;
  std::vector<std::optional<WallTime>> last_stamp_;  // per link
  InputCounters counters_;
  bool estop_ = false;
};

}  // namespace hrvo::bridge
