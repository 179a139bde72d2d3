// SPDX-License-Identifier: Apache-2.0
// The emulated robot fed bytes, without I/O: modes, Drive Direct, the stream, truncated and
// corrupt commands, wheel drops and the link latency.
#include "emulated_robot.h"

#include <gtest/gtest.h>

#include <optional>
#include <variant>
#include <vector>

#include "hrvo/oi/commands.h"
#include "hrvo/oi/stream_parser.h"

namespace hrvo::simulator {
namespace {

namespace oi = hrvo::oi;

template <typename Array>
std::vector<std::uint8_t> bytesOf(const Array& array) {
  return {array.begin(), array.end()};
}

std::vector<std::uint8_t> concat(std::initializer_list<std::vector<std::uint8_t>> parts) {
  std::vector<std::uint8_t> out;
  for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

std::vector<std::uint8_t> flatten(const std::vector<TimedBytes>& chunks) {
  std::vector<std::uint8_t> out;
  for (const TimedBytes& chunk : chunks) out.insert(out.end(), chunk.bytes.begin(), chunk.bytes.end());
  return out;
}

TEST(SimulatorEmulatedRobot, IgnoresEverythingButStartWhenOff) {
  EmulatedRobot robot;
  robot.receive(bytesOf(oi::encodeDriveDirect(0.2, 0.2)), 0.0);
  EXPECT_EQ(robot.mode(), oi::OiMode::kOff);
  EXPECT_EQ(robot.wheelSpeeds().left, 0.0);
  EXPECT_EQ(robot.stats().ignored_commands, 1U);
  robot.receive(bytesOf(oi::encodeStart()), 0.01);
  EXPECT_EQ(robot.mode(), oi::OiMode::kPassive);
}

TEST(SimulatorEmulatedRobot, DriveDirectIsRightWheelFirstAndOnlyInSafeOrFull) {
  EmulatedRobot robot;
  robot.receive(bytesOf(oi::encodeStart()), 0.0);
  // 145 00 C8 FF 9C: right +200 mm/s, left -100 mm/s.
  const std::vector<std::uint8_t> drive = {145, 0x00, 0xC8, 0xFF, 0x9C};
  robot.receive(drive, 0.01);
  EXPECT_EQ(robot.wheelSpeeds().right, 0.0);  // Passive ignores drives
  EXPECT_EQ(robot.stats().ignored_commands, 1U);
  robot.receive(bytesOf(oi::encodeSafe()), 0.02);
  robot.receive(drive, 0.03);
  EXPECT_EQ(robot.mode(), oi::OiMode::kSafe);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.2);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().left, -0.1);
  robot.receive(bytesOf(oi::encodeFull()), 0.04);
  robot.receive(bytesOf(oi::encodeDriveDirectMmS(-50, 70)), 0.05);
  EXPECT_EQ(robot.mode(), oi::OiMode::kFull);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, -0.05);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().left, 0.07);
}

TEST(SimulatorEmulatedRobot, ClampsSpeedsToFiveHundredMillimetresPerSecond) {
  EmulatedRobot robot;
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        oi::encodeCommand(oi::cmd::DriveDirect{700, -900})}),
                0.0);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.5);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().left, -0.5);
  EXPECT_EQ(robot.stats().clamped_speeds, 2U);
}

TEST(SimulatorEmulatedRobot, DriveWithRadiusTurnsLeftForPositiveRadius) {
  EmulatedRobotParams params;
  params.wheel_base = 0.26;
  EmulatedRobot robot(params);
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        bytesOf(oi::encodeDrive(200, 500))}),
                0.0);
  // v (R +- L/2) / R: 200 * 630 / 500 = 252, 200 * 370 / 500 = 148 mm/s.
  EXPECT_NEAR(robot.wheelSpeeds().right, 0.252, 1e-9);
  EXPECT_NEAR(robot.wheelSpeeds().left, 0.148, 1e-9);
  robot.receive(bytesOf(oi::encodeDrive(100, oi::kDriveRadiusSpinCounterClockwise)), 0.1);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.1);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().left, -0.1);
}

TEST(SimulatorEmulatedRobot, StreamsRequestedPacketsEveryFifteenMillisecondsWithChecksums) {
  EmulatedRobot robot;
  const std::vector<std::uint8_t> ids = {oi::packet_id::kOiMode, oi::packet_id::kBumpsWheelDrops,
                                         oi::packet_id::kVoltage, oi::packet_id::kCurrent,
                                         oi::packet_id::kBatteryCharge, oi::packet_id::kBatteryCapacity,
                                         oi::packet_id::kRequestedRightVelocity,
                                         oi::packet_id::kRequestedLeftVelocity};
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        *oi::encodeStream(ids, oi::BaudCode::k57600, oi::Model::kCreate1),
                        bytesOf(oi::encodeDriveDirect(0.15, 0.1))}),
                1.0);
  robot.advance(1.0 + 0.15 + 1e-9);
  const std::vector<TimedBytes> out = robot.takeOutput();
  ASSERT_EQ(out.size(), 11U);  // at 1.000, 1.015, ..., 1.150
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i].time, 1.0 + 0.015 * i, 1e-9);
  auto parser = *oi::StreamParser::create(ids);
  const std::vector<oi::SensorData> frames = parser.feed(flatten(out));
  ASSERT_EQ(frames.size(), 11U);
  EXPECT_EQ(parser.stats().framesCorrupt(), 0U);
  const oi::SensorData& last = frames.back();
  EXPECT_EQ(*oi::decodeOiMode(*last.oi_mode_raw), oi::OiMode::kSafe);
  EXPECT_EQ(*last.requested_right_velocity_mm_s, 150);
  EXPECT_EQ(*last.requested_left_velocity_mm_s, 100);
  EXPECT_EQ(*last.voltage_mv, 15800);
  EXPECT_LT(*last.current_ma, 0);
  EXPECT_EQ(*last.capacity_mah, 2700);
  EXPECT_EQ(*last.bumps_wheel_drops, 0);
  // Pause stops the frames.
  robot.receive(bytesOf(oi::encodePauseResume(false)), 1.2);
  robot.takeOutput();  // the frames up to 1.2 s
  robot.advance(1.5);
  EXPECT_TRUE(robot.takeOutput().empty());
}

TEST(SimulatorEmulatedRobot, StreamOverTheSlotBandwidthOrWithUnknownIdsIsRejected) {
  EmulatedRobot robot;  // Create 1 at 57600: 86 bytes per slot; group 6 alone is 52 + 4
  robot.receive(bytesOf(oi::encodeStart()), 0.0);
  robot.receive(oi::encodeCommand(oi::cmd::Stream{{6, 6}}), 0.0);
  robot.receive(oi::encodeCommand(oi::cmd::Stream{{99}}), 0.0);
  robot.receive(oi::encodeCommand(oi::cmd::Stream{{43}}), 0.0);  // Create 2 only
  EXPECT_FALSE(robot.streaming());
  EXPECT_EQ(robot.stats().invalid_commands, 3U);
}

TEST(SimulatorEmulatedRobot, AnswersSensorsAndQueryList) {
  EmulatedRobot robot;
  robot.receive(bytesOf(oi::encodeStart()), 0.0);
  robot.receive(bytesOf(*oi::encodeSensors(oi::packet_id::kOiMode)), 0.0);
  const std::vector<std::uint8_t> ids = {oi::packet_id::kVoltage, oi::packet_id::kOiMode};
  robot.receive(*oi::encodeQueryList(ids), 0.0);
  const std::vector<TimedBytes> out = robot.takeOutput();
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0].bytes, std::vector<std::uint8_t>{1});  // Passive
  const auto reply = oi::decodeSensorReply(out[1].bytes, ids);
  ASSERT_TRUE(reply);
  EXPECT_EQ(*reply->voltage_mv, 15800);
}

TEST(SimulatorEmulatedRobot, TruncatedCommandIsDroppedAndCountedAfterTheTimeout) {
  EmulatedRobotParams params;
  params.command_timeout = 0.1;
  EmulatedRobot robot(params);
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe())}), 0.0);
  robot.receive(std::vector<std::uint8_t>{145, 0x00, 0x64}, 0.01);  // 2 bytes missing
  robot.advance(0.2);
  EXPECT_EQ(robot.stats().truncated_commands, 1U);
  // The next command is parsed on its own, not as the missing data bytes.
  robot.receive(bytesOf(oi::encodeDriveDirectMmS(100, 120)), 0.21);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.1);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().left, 0.12);
}

TEST(SimulatorEmulatedRobot, WithoutTimeoutLaterBytesCompleteAStaleCommandLikeTheRealOi) {
  EmulatedRobotParams params;
  params.command_timeout = 0.0;
  EmulatedRobot robot(params);
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe())}), 0.0);
  robot.receive(std::vector<std::uint8_t>{145}, 0.01);
  robot.advance(10.0);
  robot.receive(bytesOf(oi::encodeWakeFlushPreamble()), 10.0);  // zeros complete it as a stop
  EXPECT_EQ(robot.stats().truncated_commands, 0U);
  EXPECT_EQ(robot.wheelSpeeds().right, 0.0);
  EXPECT_EQ(robot.mode(), oi::OiMode::kSafe);
}

TEST(SimulatorEmulatedRobot, CorruptBytesAreSkippedAndCounted) {
  EmulatedRobot robot;
  robot.receive(std::vector<std::uint8_t>{0x01, 0x02, 0x03, 0xFF}, 0.0);
  robot.receive(bytesOf(oi::encodeStart()), 0.0);
  EXPECT_EQ(robot.stats().unknown_bytes, 4U);
  EXPECT_EQ(robot.mode(), oi::OiMode::kPassive);
  robot.receive(std::vector<std::uint8_t>{129, 42}, 0.0);  // Baud with no such code
  EXPECT_EQ(robot.stats().invalid_commands, 1U);
}

TEST(SimulatorEmulatedRobot, WheelDropInSafeModeStopsAndGoesPassive) {
  EmulatedRobot robot;
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        bytesOf(oi::encodeDriveDirect(0.2, 0.2))}),
                0.0);
  robot.setWheelDrop(true, 0.5);
  EXPECT_EQ(robot.mode(), oi::OiMode::kPassive);
  EXPECT_EQ(robot.wheelSpeeds().right, 0.0);
  EXPECT_EQ(robot.stats().safety_stops, 1U);
  robot.receive(bytesOf(oi::encodeDriveDirect(0.2, 0.2)), 0.6);
  EXPECT_EQ(robot.wheelSpeeds().right, 0.0);
  EXPECT_EQ(*robot.sensorData().bumps_wheel_drops,
            oi::kWheelDropLeftBit | oi::kWheelDropRightBit);
  robot.receive(bytesOf(oi::encodeSafe()), 0.7);  // still dropped: back to Passive at once
  EXPECT_EQ(robot.mode(), oi::OiMode::kPassive);
  robot.setWheelDrop(false, 0.8);
  robot.receive(concat({bytesOf(oi::encodeSafe()), bytesOf(oi::encodeDriveDirect(0.2, 0.2))}), 0.9);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.2);
}

TEST(SimulatorEmulatedRobot, ReceiveReturnsTheCommandsItCompletedObeyedOrNot) {
  EmulatedRobot robot;
  // A Drive Direct while Off (ignored), Start, and the first two bytes of Safe + Drive Direct.
  const std::vector<std::uint8_t> drive = bytesOf(oi::encodeDriveDirectMmS(100, -100));
  const std::vector<std::uint8_t> first = concat({drive, bytesOf(oi::encodeStart()),
                                                  bytesOf(oi::encodeSafe()), {drive[0]}});
  const std::vector<oi::Command> completed = robot.receive(first, 0.0);
  ASSERT_EQ(completed.size(), 3U);
  EXPECT_TRUE(std::holds_alternative<oi::cmd::DriveDirect>(completed[0]));
  EXPECT_TRUE(std::holds_alternative<oi::cmd::Start>(completed[1]));
  EXPECT_TRUE(std::holds_alternative<oi::cmd::Safe>(completed[2]));
  EXPECT_EQ(robot.stats().ignored_commands, 1U);
  // The rest of the Drive Direct completes it.
  const std::vector<oi::Command> rest =
      robot.receive(std::vector<std::uint8_t>(drive.begin() + 1, drive.end()), 0.01);
  ASSERT_EQ(rest.size(), 1U);
  const auto* direct = std::get_if<oi::cmd::DriveDirect>(rest.data());
  ASSERT_NE(direct, nullptr);
  EXPECT_EQ(direct->right_mm_s, 100);
  EXPECT_EQ(direct->left_mm_s, -100);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.1);
  EXPECT_TRUE(robot.receive({}, 0.02).empty());
}

TEST(SimulatorEmulatedRobot, AForcedReportedModeIsWhatPacket35SaysInItsEncoding) {
  EmulatedRobotParams params;
  params.mode_encoding = oi::OiModeEncoding::kPlusOne;
  EmulatedRobot robot(params);
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        bytesOf(oi::encodeDriveDirect(0.2, 0.2))}),
                0.0);
  ASSERT_EQ(robot.mode(), oi::OiMode::kSafe);
  EXPECT_EQ(*robot.sensorData().oi_mode_raw, oi::encodeOiMode(oi::OiMode::kSafe, params.mode_encoding));
  robot.setReportedMode(oi::OiMode::kPassive);
  EXPECT_EQ(*robot.sensorData().oi_mode_raw,
            oi::encodeOiMode(oi::OiMode::kPassive, oi::OiModeEncoding::kPlusOne));
  // Only the report lies: the robot stays in Safe and keeps driving.
  EXPECT_EQ(robot.mode(), oi::OiMode::kSafe);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.2);
  robot.setReportedMode(std::nullopt);
  EXPECT_EQ(*robot.sensorData().oi_mode_raw,
            oi::encodeOiMode(oi::OiMode::kSafe, oi::OiModeEncoding::kPlusOne));
}

TEST(SimulatorEmulatedRobot, KeepsTheLastWheelSpeedsWithoutCommands) {
  EmulatedRobot robot;
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        bytesOf(oi::encodeDriveDirect(0.2, 0.1))}),
                0.0);
  robot.advance(100.0);
  EXPECT_DOUBLE_EQ(robot.wheelSpeeds().right, 0.2);
}

TEST(SimulatorEmulatedRobot, Create2EncodersCountWheelTravel) {
  EmulatedRobotParams params;
  params.model = oi::Model::kCreate2;
  EmulatedRobot robot(params);
  robot.receive(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        bytesOf(oi::encodeDriveDirect(0.1, 0.1))}),
                0.0);
  robot.advance(1.0);
  // 100 mm at 508.8 / (72 pi) counts per mm = 224.9 counts.
  EXPECT_EQ(*robot.sensorData().left_encoder_counts, 224);
}

TEST(SimulatorRobotLink, BytesTakeTheLatencyInEachDirection) {
  RobotLink link(EmulatedRobotParams{}, 0.05);
  link.fromHost(concat({bytesOf(oi::encodeStart()), bytesOf(oi::encodeSafe()),
                        bytesOf(oi::encodeDriveDirect(0.2, 0.2)),
                        bytesOf(*oi::encodeSensors(oi::packet_id::kOiMode))}),
                0.0);
  link.advance(0.049);
  EXPECT_EQ(link.robot().wheelSpeeds().right, 0.0);
  link.advance(0.05);
  EXPECT_DOUBLE_EQ(link.robot().wheelSpeeds().right, 0.2);
  EXPECT_TRUE(link.toHost(0.099).empty());
  EXPECT_EQ(link.toHost(0.1), std::vector<std::uint8_t>{2});  // Safe, sent at 0.05
}

TEST(SimulatorDelayLine, KeepsTheOrderWhenTheLatencyDrops) {
  DelayLine line(0.2);
  line.push(0.0, std::vector<std::uint8_t>{1});
  line.setLatency(0.0);
  line.push(0.1, std::vector<std::uint8_t>{2});
  EXPECT_TRUE(line.pop(0.15).empty());
  const std::vector<TimedBytes> due = line.pop(0.2);
  ASSERT_EQ(due.size(), 2U);
  EXPECT_EQ(due[0].bytes[0], 1);
  EXPECT_EQ(due[1].bytes[0], 2);
  line.push(0.3, std::vector<std::uint8_t>{3, 4});
  EXPECT_EQ(line.clear(), 2U);
}

}  // namespace
}  // namespace hrvo::simulator
