// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "delay_line.h"
#include "hrvo/kinematics/differential_drive.h"
#include "hrvo/oi/command_parser.h"
#include "hrvo/oi/commands.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/oi/packets.h"
#include "hrvo/oi/sensor_data.h"

namespace hrvo::simulator {

/// Parameters of one emulated Create. Times on the simulator clock [s].
struct EmulatedRobotParams {
  oi::Model model = oi::Model::kCreate1;
  oi::OiModeEncoding mode_encoding = oi::OiModeEncoding::kSpec;  ///< how packet 35 is reported
  double wheel_base = 0.26;       ///< [m] for Drive (137) radii and odometry
  double stream_period = 0.015;   ///< [s] Stream (148) frame period of the OI
  /// [s] A command whose data bytes stop arriving for this long is dropped and counted as
  /// truncated. The real OI waits forever (then later bytes complete the stale command);
  /// 0 emulates that.
  double command_timeout = 0.25;
  std::uint16_t voltage_mv = 15800;    ///< packet 22
  std::uint16_t capacity_mah = 2700;   ///< packet 26
  double initial_charge_mah = 2500.0;  ///< packet 25 at start
  double idle_current_ma = 180.0;      ///< [mA] drawn standing
  double drive_current_ma = 1000.0;    ///< [mA] extra drawn at 0.5 m/s on both wheels
};

/// Counters of an emulated robot.
struct EmulatedRobotStats {
  std::uint64_t bytes_received = 0;
  std::uint64_t commands = 0;            ///< complete commands parsed
  std::uint64_t unknown_bytes = 0;       ///< bytes that were no opcode (skipped)
  std::uint64_t truncated_commands = 0;  ///< partial commands dropped after command_timeout
  /// Complete commands with an invalid argument (unknown packet id, stream over the slot
  /// bandwidth, a baud code > 11), ignored.
  std::uint64_t invalid_commands = 0;
  std::uint64_t ignored_commands = 0;  ///< not allowed in the mode (drive in Passive, all but Start in Off)
  std::uint64_t clamped_speeds = 0;    ///< drive commands with a speed beyond +-500 mm/s
  std::uint64_t safety_stops = 0;      ///< Safe mode dropped to Passive (wheel drop)
  std::uint64_t stream_frames = 0;
  std::uint64_t sensor_replies = 0;
};

/// The robot side of the iRobot Create Open Interface, without I/O or clocks: bytes in (at a
/// time), wheel speeds and bytes out. Modes Off -> (Start) Passive -> (Safe) Safe / (Full) Full;
/// Drive and Drive Direct are honoured in Safe and Full only and clamped to +-500 mm/s; a wheel
/// drop in Safe mode stops the wheels and drops to Passive; Stream (148) sends the requested
/// packets every stream_period with the checksum; Sensors and Query List are answered. Like the
/// real robot it has no command watchdog: the wheels keep the last command.
class EmulatedRobot {
 public:
  explicit EmulatedRobot(const EmulatedRobotParams& params = {});

  /// Bytes from the host arriving at time `t` [s]; `t` never decreases across calls. Returns
  /// the commands they completed, in order, whether the robot obeyed them or not.
  std::vector<oi::Command> receive(std::span<const std::uint8_t> bytes, double t);

  /// Advances the robot to time `t`: odometry and battery, stream frames due, the partial
  /// command timeout.
  void advance(double t);

  /// Bytes the robot sent since the last call (replies, stream frames) with their send times.
  std::vector<TimedBytes> takeOutput();

  /// Wheel drop sensor (both wheels) at time `t`: in Safe mode a drop stops and goes Passive.
  void setWheelDrop(bool dropped, double t);
  void setBumps(bool left, bool right);
  /// Packet 35 reports `mode` instead of the robot's real mode (a lying mode byte); nothing:
  /// the real mode again.
  void setReportedMode(std::optional<oi::OiMode> mode) { reported_mode_ = mode; }

  [[nodiscard]] oi::OiMode mode() const { return mode_; }
  /// [m/s] wheel speeds the robot is executing.
  [[nodiscard]] const kinematics::WheelSpeeds& wheelSpeeds() const { return wheels_; }
  [[nodiscard]] bool streaming() const { return streaming_ && !stream_ids_.empty(); }
  [[nodiscard]] const std::vector<std::uint8_t>& streamIds() const { return stream_ids_; }
  [[nodiscard]] const EmulatedRobotStats& stats() const { return stats_; }
  [[nodiscard]] const EmulatedRobotParams& params() const { return params_; }
  /// The values the robot would send now (distance and angle since the last send).
  [[nodiscard]] oi::SensorData sensorData() const;

 private:
  void apply(const oi::Command& command, double t);
  // Sets both wheels to `wheels` (speeds already clamped to the robot's range).
  void drive(const oi::cmd::DriveDirect& wheels);
  void enterPassive();
  void send(std::span<const std::uint8_t> ids, bool stream, double t);
  void integrate(double dt);
  [[nodiscard]] bool idsValid(std::span<const std::uint8_t> ids) const;

  EmulatedRobotParams params_;
  oi::CommandParser parser_;
  oi::OiMode mode_ = oi::OiMode::kOff;
  std::optional<oi::OiMode> reported_mode_;
  kinematics::WheelSpeeds wheels_;
  std::int16_t requested_velocity_mm_s_ = 0;
  std::int16_t requested_radius_mm_ = 0;
  std::int16_t requested_right_mm_s_ = 0;
  std::int16_t requested_left_mm_s_ = 0;
  std::uint8_t bumps_wheel_drops_ = 0;
  bool wheel_drop_ = false;
  std::uint8_t baud_code_;
  std::vector<std::uint8_t> stream_ids_;
  bool streaming_ = false;
  double next_frame_time_ = 0.0;
  double time_ = 0.0;
  double last_byte_time_ = 0.0;
  double distance_mm_ = 0.0;   // since last sent, packet 19
  double angle_deg_ = 0.0;     // since last sent, packet 20
  double left_travel_mm_ = 0.0;   // cumulative, packets 43/44
  double right_travel_mm_ = 0.0;
  double charge_mah_;
  std::vector<TimedBytes> output_;
  EmulatedRobotStats stats_;
};

/// An emulated robot behind a serial link with a latency in each direction (the paper measured
/// ~50 ms over Bluetooth). The node moves bytes between a pty and this link.
class RobotLink {
 public:
  RobotLink(const EmulatedRobotParams& params, double latency);

  /// Bytes the host wrote, read from the port at time `t`.
  void fromHost(std::span<const std::uint8_t> bytes, double t);
  /// Advances the robot to `t`, delivering the host bytes due by then.
  void advance(double t);
  /// Bytes due at the host by `t` (call after advance(t)).
  std::vector<std::uint8_t> toHost(double t);

  /// [s] latency of bytes sent from now on, both directions.
  void setLatency(double latency);
  /// The link broke: bytes in flight are lost (the robot keeps its state and wheel speeds).
  /// Returns the number of bytes dropped.
  std::size_t drop();

  EmulatedRobot& robot() { return robot_; }
  [[nodiscard]] const EmulatedRobot& robot() const { return robot_; }
  [[nodiscard]] double latency() const { return to_robot_.latency(); }

 private:
  EmulatedRobot robot_;
  DelayLine to_robot_;
  DelayLine to_host_;
};

}  // namespace hrvo::simulator
