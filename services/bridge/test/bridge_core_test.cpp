// SPDX-License-Identifier: Apache-2.0
// BridgeCore: every WheelCommand is checked (known id, finite, stamp set / moving forward /
// not too old) before it can move a robot; drops are counted; the emergency stop reaches all.

#include <gtest/gtest.h>

#include <limits>

#include "link_test_util.h"

namespace hrvo::bridge::test {
namespace {

const WallTime kWall0 = WallTime{} + std::chrono::hours(24 * 365 * 50);

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): left, right, as CommandSample has them.
CommandSample command(int id, WallTime stamp, double left = 0.1, double right = 0.1) {
  CommandSample c;
  c.robot_id = id;
  c.stamp = stamp;
  c.left_speed = left;
  c.right_speed = right;
  return c;
}

class BridgeCoreTest : public ::testing::Test {
 protected:
  BridgeCoreTest() : core_({testRobot(1), testRobot(2, oi::Model::kCreate1)}, LinkTiming{}) {
    for (RobotLink& link : core_.links()) {
      t_ = bringUp(link, kT0);
    }
  }
  BridgeCore core_;
  Time t_;
};

TEST_F(BridgeCoreTest, AValidCommandDrivesItsRobotOnly) {
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(2, kWall0, 0.1, 0.2)), CommandVerdict::kAccepted);
  EXPECT_TRUE(core_.link(1)->pendingOutput().empty());
  EXPECT_EQ(drainBytes(*core_.link(2)), (std::vector<std::uint8_t>{145, 0, 200, 0, 100}));
  EXPECT_EQ(core_.counters().samples_received, 1U);
}

TEST_F(BridgeCoreTest, BadCommandsAreDroppedCountedAndNeverMoveARobot) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(9, kWall0)), CommandVerdict::kUnknownId);
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0, nan, 0.1)), CommandVerdict::kNotFinite);
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0, 0.1, -inf)), CommandVerdict::kNotFinite);
  CommandSample unset = command(1, kWall0);
  unset.stamp.reset();
  EXPECT_EQ(core_.onCommand(t_, kWall0, unset), CommandVerdict::kOutOfRange);
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0 + 2s)), CommandVerdict::kUntimely);
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0 - 2s)), CommandVerdict::kUntimely);
  EXPECT_TRUE(core_.link(1)->pendingOutput().empty());

  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0)), CommandVerdict::kAccepted);
  drainBytes(*core_.link(1));
  // Same stamp again, and going backwards.
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0, 0.3, 0.3)), CommandVerdict::kStale);
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(1, kWall0 - 1ms, 0.3, 0.3)),
            CommandVerdict::kStale);
  EXPECT_TRUE(core_.link(1)->pendingOutput().empty());
  // Each robot has its own stamp history.
  EXPECT_EQ(core_.onCommand(t_, kWall0, command(2, kWall0 - 1ms)), CommandVerdict::kAccepted);

  const InputCounters& c = core_.counters();
  EXPECT_EQ(c.samples_received, 10U);
  EXPECT_EQ(c.dropped_unknown_id, 1U);
  EXPECT_EQ(c.dropped_not_finite, 2U);
  EXPECT_EQ(c.dropped_out_of_range, 1U);
  EXPECT_EQ(c.dropped_untimely, 2U);
  EXPECT_EQ(c.dropped_stale, 2U);
}

TEST(BridgeCore, AgeCheckCanBeDisabled) {
  LinkTiming timing;
  timing.max_command_age = Duration::zero();
  BridgeCore core({testRobot(1)}, timing);
  const Time t = bringUp(*core.link(1), kT0);
  EXPECT_EQ(core.onCommand(t, kWall0, command(1, kWall0 - 1h)), CommandVerdict::kAccepted);
}

TEST_F(BridgeCoreTest, EmergencyStopStopsEveryRobot) {
  core_.onCommand(t_, kWall0, command(1, kWall0));
  core_.onCommand(t_, kWall0, command(2, kWall0));
  drainBytes(*core_.link(1));
  drainBytes(*core_.link(2));
  core_.setEmergencyStop(t_ + 1ms, true);
  EXPECT_TRUE(core_.emergencyStopEngaged());
  for (RobotLink& link : core_.links()) {
    EXPECT_EQ(drainBytes(link), (std::vector<std::uint8_t>{145, 0, 0, 0, 0}));
  }
  EXPECT_EQ(core_.onCommand(t_ + 2ms, kWall0 + 2ms, command(1, kWall0 + 2ms)),
            CommandVerdict::kAccepted);  // valid, but held by the emergency stop
  EXPECT_TRUE(core_.outputDrained());
}

TEST(BridgeCoreConstants, ModelsAndStream) {
  EXPECT_EQ(baudRate(oi::Model::kCreate1), 57600U);
  EXPECT_EQ(baudRate(oi::Model::kCreate2), 115200U);
  // The stream fits the Create 1's 86-byte slot at 57600 baud.
  EXPECT_TRUE(oi::encodeStream(streamPacketIds(), oi::BaudCode::k57600, oi::Model::kCreate1));
  EXPECT_EQ(oi::streamFrameSize(streamPacketIds()), 25U);
}

}  // namespace
}  // namespace hrvo::bridge::test
