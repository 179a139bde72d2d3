// SPDX-License-Identifier: Apache-2.0
// RobotLink with byte sequences and a fake clock: handshake bytes, Drive Direct encoding and
// clamping, newest-only, the staleness stop, emergency stop, Passive handling, link loss and
// backoff, corrupt and truncated frames.

#include <gtest/gtest.h>

#include "link_test_util.h"

namespace hrvo::bridge::test {
namespace {

using oi::Command;
namespace cmd = oi::cmd;

TEST(RobotLink, FirstTickAsksToOpen) {
  RobotLink link(testRobot(), LinkTiming{});
  EXPECT_EQ(link.phase(), Phase::kClosed);
  link.tick(kT0);
  EXPECT_EQ(link.takeActions(), std::vector<LinkAction>{LinkAction::kOpen});
  EXPECT_TRUE(link.pendingOutput().empty());
}

TEST(RobotLink, OpenSendsFlushAndStopBeforeStartThenStream) {
  RobotLink link(testRobot(), LinkTiming{});
  link.tick(kT0);
  link.takeActions();
  link.onOpened(kT0);
  // 4 zeros complete a stale partial command; Drive Direct 0,0; Start; Stream of 8 packets:
  // 7 bumps, 35 mode, 22 voltage, 23 current, 25 charge, 26 capacity, 41/42 requested speeds.
  const std::vector<std::uint8_t> expected = {0,   0, 0, 0, 145, 0,  0,  0,  0,  128,
                                              148, 8, 7, 35, 22, 23, 25, 26, 41, 42};
  EXPECT_EQ(drainBytes(link), expected);
  EXPECT_EQ(link.phase(), Phase::kHandshake);
}

// A bridge restarted while the robot still streams Safe (spec byte 2, which would read as
// Passive in the +1 encoding): the old frames must not decide the encoding.
TEST(RobotLink, FramesOfAnEarlierSessionDoNotDecideTheEncoding) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  link.tick(kT0);
  link.takeActions();
  link.onOpened(kT0);
  drain(link, robot);
  Time t = kT0 + 15ms;
  for (; t < kT0 + 100ms; t += 15ms) {  // old Safe frames until Start arrives
    link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kSafe, oi::OiModeEncoding::kSpec)));
  }
  const Time passive_from = t;
  for (; link.pendingOutput().empty() && t < kT0 + 1s; t += 15ms) {
    link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kPassive, oi::OiModeEncoding::kSpec)));
  }
  EXPECT_EQ(link.oiModeEncoding(), oi::OiModeEncoding::kSpec);
  EXPECT_GE(t - passive_from, kEncodingSettle);
  EXPECT_EQ(drainBytes(link), std::vector<std::uint8_t>{131});  // Safe
}

// After a link drop the robot is still in Safe and streaming; the reconnect's Start takes it to
// Passive a round trip later. The known encoding reads the old frames right, and Safe goes out
// at the first Passive frame.
TEST(RobotLink, ReconnectWaitsForPassiveWithTheKnownEncoding) {
  for (const auto encoding : {oi::OiModeEncoding::kSpec, oi::OiModeEncoding::kPlusOne}) {
    RobotLink link(testRobot(), LinkTiming{});
    Time t = bringUp(link, kT0, encoding);
    ASSERT_EQ(link.phase(), Phase::kActive);
    link.onLinkError(t, "hang-up");
    t += 1s;
    link.tick(t);
    ASSERT_EQ(link.takeActions(), (std::vector<LinkAction>{LinkAction::kClose, LinkAction::kOpen}));
    link.onOpened(t);
    drainBytes(link);
    for (int i = 0; i < 6; ++i) {  // 90 ms of old Safe frames
      t += 15ms;
      link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kSafe, encoding)));
      EXPECT_TRUE(link.pendingOutput().empty());
    }
    t += 15ms;
    link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kPassive, encoding)));
    EXPECT_EQ(drainBytes(link), std::vector<std::uint8_t>{131});
    t += 15ms;
    link.onBytes(t, frame(oi::encodeOiMode(oi::OiMode::kSafe, encoding)));
    EXPECT_EQ(link.phase(), Phase::kActive);
  }
}

TEST(RobotLink, PassiveFrameAfterStartGivesEncodingThenSafe) {
  for (const auto encoding : {oi::OiModeEncoding::kSpec, oi::OiModeEncoding::kPlusOne}) {
    RobotLink link(testRobot(), LinkTiming{});
    oi::CommandParser robot;
    link.tick(kT0);
    link.takeActions();
    link.onOpened(kT0);
    drain(link, robot);
    // A frame younger than kStartSettle may predate Start: not used.
    link.onBytes(kT0 + 5ms, frame(oi::encodeOiMode(oi::OiMode::kPassive, encoding)));
    EXPECT_TRUE(link.pendingOutput().empty());
    link.onBytes(kT0 + 20ms, frame(oi::encodeOiMode(oi::OiMode::kPassive, encoding)));
    // The mode byte must settle before it tells the encoding.
    EXPECT_FALSE(link.oiModeEncoding());
    EXPECT_TRUE(link.pendingOutput().empty());
    const Time settled = kT0 + 20ms + kEncodingSettle;
    link.onBytes(settled, frame(oi::encodeOiMode(oi::OiMode::kPassive, encoding)));
    EXPECT_EQ(link.oiModeEncoding(), encoding);
    EXPECT_EQ(drainBytes(link), std::vector<std::uint8_t>{131});  // Safe
    EXPECT_EQ(link.phase(), Phase::kAwaitingSafe);
    link.onBytes(settled + 15ms, frame(oi::encodeOiMode(oi::OiMode::kSafe, encoding)));
    EXPECT_EQ(link.phase(), Phase::kActive);
    const auto telemetry = link.takeTelemetry();
    ASSERT_FALSE(telemetry.empty());
    EXPECT_EQ(telemetry.back().oi_mode, oi::OiMode::kSafe);
    EXPECT_EQ(telemetry.back().link_state, LinkState::kUp);
    EXPECT_EQ(telemetry.back().charge_mah, 2000);
  }
}

TEST(RobotLink, DriveDirectIsRightWheelFirstInMmPerSecond) {
  RobotLink link(testRobot(), LinkTiming{});
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.1, 0.2});  // left 100 mm/s, right 200 mm/s
  EXPECT_EQ(drainBytes(link), (std::vector<std::uint8_t>{145, 0x00, 0xC8, 0x00, 0x64}));
  link.onSetpoint(t + 10ms, Setpoint{-0.1, 0.0});  // left -100 = 0xFF9C
  EXPECT_EQ(drainBytes(link), (std::vector<std::uint8_t>{145, 0x00, 0x00, 0xFF, 0x9C}));
}

TEST(RobotLink, TelemetryCountsTheCommandsTaken) {
  RobotLink link(testRobot(), LinkTiming{});
  const Time t = bringUp(link, kT0);
  link.takeTelemetry();
  link.onSetpoint(t, Setpoint{0.1, 0.1});
  link.onSetpoint(t + 1ms, Setpoint{0.2, 0.2});
  link.onBytes(t + 15ms, frame(oi::encodeOiMode(oi::OiMode::kSafe, oi::OiModeEncoding::kSpec)));
  const auto telemetry = link.takeTelemetry();
  ASSERT_FALSE(telemetry.empty());
  EXPECT_EQ(telemetry.back().setpoints_received, 2U);
}

TEST(RobotLink, ClampsToTheRobotsMaxWheelSpeed) {
  RobotLink link(testRobot(1, oi::Model::kCreate2, 0.3), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{-2.0, 1.0});
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(300, -300)});
}

TEST(RobotLink, OnlyTheNewestUnsentCommandGoesOut) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.1, 0.1});
  link.onSetpoint(t + 1ms, Setpoint{0.2, 0.2});
  link.onSetpoint(t + 2ms, Setpoint{0.3, 0.25});
  EXPECT_EQ(link.pendingOutput().size(), 5U);
  EXPECT_EQ(link.counters().drives_coalesced, 2U);
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(250, 300)});

  // A command that has begun to go out is completed, the newer one follows it.
  link.onSetpoint(t + 3ms, Setpoint{0.1, 0.1});
  link.consumeOutput(2);
  link.onSetpoint(t + 4ms, Setpoint{0.05, 0.05});
  std::vector<std::uint8_t> rest(link.pendingOutput().begin(), link.pendingOutput().end());
  EXPECT_EQ(rest, (std::vector<std::uint8_t>{0x64, 0x00, 0x64, 145, 0, 50, 0, 50}));
}

TEST(RobotLink, StopsWithinTheStaleDeadlineAfterCommandsCease) {
  LinkTiming timing;  // stale_after 200 ms = 3 periods of 1/15 s
  RobotLink link(testRobot(), timing);
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.2, 0.2});
  drain(link, robot);
  const Time last_command = t;
  // Frames keep the link up while commands cease.
  for (Time now = t + 10ms; now <= last_command + 200ms; now += 10ms) {
    link.onBytes(now, frame(2, 0, 200, 200));
    link.tick(now);
    EXPECT_TRUE(link.pendingOutput().empty()) << "stopped early at +"
                                              << (now - last_command) / 1ms << " ms";
  }
  link.tick(last_command + 210ms);
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(0, 0)});
  EXPECT_EQ(link.counters().stale_stops, 1U);
  link.onBytes(last_command + 215ms, frame(2));
  link.tick(last_command + 220ms);
  EXPECT_TRUE(link.pendingOutput().empty());  // one stop, not a stream of them
  // A new command drives again.
  link.onSetpoint(last_command + 230ms, Setpoint{0.1, 0.1});
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(100, 100)});
}

TEST(RobotLink, AStandingRobotGetsNoExtraStop) {
  RobotLink link(testRobot(), LinkTiming{});
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.0, 0.0});
  drainBytes(link);
  link.onBytes(t + 150ms, frame(2));
  link.tick(t + 250ms);
  EXPECT_TRUE(link.pendingOutput().empty());
  EXPECT_EQ(link.counters().stale_stops, 0U);
}

TEST(RobotLink, EmergencyStopStopsHoldsAndNeedsAFreshCommandAfterRelease) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.2, 0.2});
  link.setEmergencyStop(t + 1ms, true);
  // The unsent command is replaced by the stop.
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(0, 0)});
  link.onSetpoint(t + 2ms, Setpoint{0.3, 0.3});
  EXPECT_TRUE(link.pendingOutput().empty());
  link.setEmergencyStop(t + 3ms, false);
  EXPECT_TRUE(link.pendingOutput().empty());  // the command from before the release is not used
  link.onSetpoint(t + 4ms, Setpoint{0.1, 0.1});
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(100, 100)});
}

TEST(RobotLink, FallingToPassiveIsReportedAndNotForcedBack) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.2, 0.2});
  drain(link, robot);
  // Wheel drop: the robot stops itself and reports Passive.
  link.onBytes(t + 15ms, frame(1, oi::kWheelDropLeftBit));
  EXPECT_EQ(link.phase(), Phase::kPassiveHold);
  EXPECT_EQ(link.counters().passive_drops, 1U);
  auto telemetry = link.takeTelemetry();
  ASSERT_FALSE(telemetry.empty());
  EXPECT_EQ(telemetry.back().oi_mode, oi::OiMode::kPassive);
  EXPECT_EQ(telemetry.back().bumps_wheel_drops, oi::kWheelDropLeftBit);
  EXPECT_FALSE(link.takeMessages().empty());
  // Neither Safe nor the agents' commands are sent while it stays in Passive: only a stop every
  // stop_retry (a true Passive robot ignores it; it stops one that only says it is Passive).
  for (int i = 1; i <= 20; ++i) {
    const Time now = t + 15ms + i * 15ms;
    link.onSetpoint(now, Setpoint{0.2, 0.2});
    link.onBytes(now, frame(1));
    link.tick(now);
  }
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(0, 0)});  // coalesced: newest
  EXPECT_EQ(link.counters().retried_stops, 2U);  // at +120 ms and +225 ms after the drop
  // The operator's engage-and-release re-arms it with Safe.
  const Time now = t + 400ms;
  link.setEmergencyStop(now, true);
  link.setEmergencyStop(now, false);
  EXPECT_EQ(drain(link, robot), (std::vector<Command>{driveDirect(0, 0), cmd::Safe{}}));
  link.onBytes(now + 15ms, frame(2));
  EXPECT_EQ(link.phase(), Phase::kActive);
}

TEST(RobotLink, RefusedSafeEndsInPassiveHold) {
  RobotLink link(testRobot(), LinkTiming{});
  link.tick(kT0);
  link.takeActions();
  link.onOpened(kT0);
  drainBytes(link);
  link.onBytes(kT0 + 20ms, frame(1));
  const Time safe_sent = kT0 + 20ms + kEncodingSettle;
  link.onBytes(safe_sent, frame(1));
  EXPECT_EQ(drainBytes(link), std::vector<std::uint8_t>{131});
  link.onBytes(safe_sent + 80ms, frame(1));
  EXPECT_EQ(link.phase(), Phase::kAwaitingSafe);  // the robot may take a frame to switch
  link.onBytes(safe_sent + 180ms, frame(1));
  EXPECT_EQ(link.phase(), Phase::kPassiveHold);
}

TEST(RobotLink, NoValidFrameForTheLinkTimeoutClosesReportsAndReopensWithBackoff) {
  LinkTiming timing;
  RobotLink link(testRobot(), timing);
  Time t = bringUp(link, kT0);
  const Time last_frame = t;
  link.tick(last_frame + 200ms);
  EXPECT_TRUE(link.takeActions().empty());
  link.tick(last_frame + 210ms);
  EXPECT_EQ(link.takeActions(), std::vector<LinkAction>{LinkAction::kClose});
  const auto telemetry = link.takeTelemetry();
  ASSERT_EQ(telemetry.size(), 2U);
  EXPECT_EQ(telemetry[0].link_state, LinkState::kStale);
  EXPECT_EQ(telemetry[1].link_state, LinkState::kDown);
  EXPECT_EQ(link.counters().link_losses, 1U);

  // Reopen after 100 ms, then 200, 400, ... capped at 2 s while it keeps failing.
  Time now = last_frame + 210ms;
  std::vector<long> delays_ms;
  for (int attempt = 0; attempt < 7; ++attempt) {
    const Time failed_at = now;
    do {
      now += 10ms;
      link.tick(now);
    } while (link.takeActions().empty());
    delays_ms.push_back(static_cast<long>((now - failed_at) / 1ms));
    link.onOpenFailed(now, "/dev/rfcomm0: open: No such device");
  }
  EXPECT_EQ(delays_ms, (std::vector<long>{100, 200, 400, 800, 1600, 2000, 2000}));

  // A valid frame after reopening resets the backoff.
  do {
    now += 10ms;
    link.tick(now);
  } while (link.takeActions().empty());
  link.onOpened(now);
  link.onBytes(now + 20ms, frame(1));
  EXPECT_EQ(link.linkState(), LinkState::kUp);
  EXPECT_EQ(link.currentBackoff(), timing.reconnect_backoff_min);
}

// A robot that has not answered yet gets the handshake timeout, not the link timeout: on a
// loaded host the first frame came later than 200 ms after every open, and closing the port then
// only started the wait again (16 links never came up in 60 s).
TEST(RobotLink, TheFirstFrameMayTakeTheHandshakeTimeout) {
  LinkTiming timing;
  RobotLink link(testRobot(), timing);
  link.tick(kT0);
  ASSERT_EQ(link.takeActions(), std::vector<LinkAction>{LinkAction::kOpen});
  link.onOpened(kT0);
  link.tick(kT0 + 600ms);
  EXPECT_TRUE(link.takeActions().empty());
  link.onBytes(kT0 + 700ms, frame(1));
  EXPECT_EQ(link.linkState(), LinkState::kUp);
  // Once it streams, the link timeout holds again.
  link.tick(kT0 + 700ms + 210ms);
  EXPECT_EQ(link.takeActions(), std::vector<LinkAction>{LinkAction::kClose});

  // Silent past the handshake timeout: closed and reopened later.
  RobotLink silent(testRobot(), timing);
  silent.tick(kT0);
  silent.takeActions();
  silent.onOpened(kT0);
  silent.tick(kT0 + 1000ms);
  EXPECT_TRUE(silent.takeActions().empty());
  silent.tick(kT0 + 1010ms);
  EXPECT_EQ(silent.takeActions(), std::vector<LinkAction>{LinkAction::kClose});
}

TEST(RobotLink, HangUpClosesAndTheReconnectStartsWithAStop) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.2, 0.2});
  link.onLinkError(t + 1ms, "read: Input/output error");
  EXPECT_EQ(link.takeActions(), std::vector<LinkAction>{LinkAction::kClose});
  EXPECT_TRUE(link.pendingOutput().empty());  // the unsent command is dropped, not kept
  EXPECT_EQ(link.takeTelemetry().back().link_state, LinkState::kDown);
  link.tick(t + 50ms);
  EXPECT_TRUE(link.takeActions().empty());
  link.tick(t + 110ms);
  EXPECT_EQ(link.takeActions(), std::vector<LinkAction>{LinkAction::kOpen});
  link.onOpened(t + 110ms);
  const auto commands = drain(link, robot);
  ASSERT_GE(commands.size(), 2U);
  EXPECT_EQ(commands[0], driveDirect(0, 0));
  EXPECT_EQ(commands[1], Command{cmd::Start{}});
  EXPECT_EQ(robot.unknownOpcodes(), 4U);  // the flush zeros
}

TEST(RobotLink, CorruptAndTruncatedFramesAreCountedAndResynchronised) {
  RobotLink link(testRobot(), LinkTiming{});
  Time t = bringUp(link, kT0);
  link.takeTelemetry();
  std::vector<std::uint8_t> bytes = frame(2);
  std::vector<std::uint8_t> corrupt = frame(2, 1);
  corrupt[5] ^= 0x40;  // checksum now wrong
  bytes.insert(bytes.end(), corrupt.begin(), corrupt.end());
  const std::vector<std::uint8_t> truncated = frame(2, 2);
  bytes.insert(bytes.end(), truncated.begin(), truncated.begin() + 11);
  const std::vector<std::uint8_t> good = frame(2, 3);
  bytes.insert(bytes.end(), good.begin(), good.end());
  // Byte by byte: chunking does not matter.
  for (const std::uint8_t b : bytes) {
    link.onBytes(t, std::span<const std::uint8_t>(&b, 1));
  }
  const auto telemetry = link.takeTelemetry();
  ASSERT_EQ(telemetry.size(), 2U);  // the two intact frames
  EXPECT_EQ(telemetry.back().bumps_wheel_drops, 3);
  EXPECT_EQ(telemetry.back().packets_corrupt, 2U);
  EXPECT_EQ(telemetry.back().packets_total, 4U + 3U);  // bringUp: 3, here: 2 good and 2 bad
  EXPECT_EQ(link.phase(), Phase::kActive);
}

TEST(RobotLink, ShutdownQueuesAStopAndIgnoresLaterCommands) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.2, 0.2});
  drain(link, robot);
  link.beginShutdown(t + 1ms);
  link.onSetpoint(t + 2ms, Setpoint{0.3, 0.3});
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(0, 0)});
}

TEST(RobotLink, TelemetrySequenceNumbersCountUp) {
  RobotLink link(testRobot(7), LinkTiming{});
  Time t = bringUp(link, kT0);
  link.onBytes(t + 15ms, frame(2));
  link.onBytes(t + 30ms, frame(2));
  const auto telemetry = link.takeTelemetry();
  ASSERT_EQ(telemetry.size(), 2U);
  EXPECT_EQ(telemetry[0].robot_id, 7);
  EXPECT_EQ(telemetry[1].sequence_number, telemetry[0].sequence_number + 1);
  EXPECT_EQ(telemetry[1].last_frame_time, t + 30ms);
}

// A robot that stopped hearing commands but keeps streaming: it goes on requesting the wheels of
// the last command it heard. Once a different command has been out for obey_timeout (300 ms), the
// link is reported not obeying, the agents' commands are held back and a stop goes out every
// stop_retry, until the robot reports the stop.
TEST(RobotLink, ARobotThatDoesNotDoWhatItWasSentIsReportedAndSentStops) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  Time t = bringUp(link, kT0);
  link.onSetpoint(t, Setpoint{0.2, 0.2});
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(200, 200)});
  for (int i = 1; i <= 30; ++i) link.onBytes(t + i * 15ms, frame(2, 0, 200, 200));
  EXPECT_EQ(link.linkState(), LinkState::kUp);

  t += 450ms;  // deaf from here: it keeps requesting (200, 200)
  link.onSetpoint(t, Setpoint{0.1, 0.3});  // left 0.1, right 0.3
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(300, 100)});
  link.takeMessages();
  Time now = t;
  while (link.linkState() == LinkState::kUp && now < t + 1s) {
    now += 15ms;
    link.onBytes(now, frame(2, 0, 200, 200));
  }
  EXPECT_EQ(link.linkState(), LinkState::kNotObeying);
  EXPECT_GT(now - t, 300ms);  // the robot had obey_timeout to follow
  EXPECT_LE(now - t, 315ms + 15ms);
  EXPECT_EQ(link.counters().not_obeying, 1U);
  const auto messages = link.takeMessages();
  ASSERT_EQ(messages.size(), 1U);
  EXPECT_EQ(messages[0], "robot 1: not obeying: it requests wheels (200, 200) mm/s (right, left), "
                         "the bridge sent (300, 100); sending stops");
  EXPECT_EQ(link.takeTelemetry().back().link_state, LinkState::kNotObeying);
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(0, 0)});
  // Commands are held back; stops keep going out.
  for (int i = 1; i <= 14; ++i) {
    now += 15ms;
    link.onSetpoint(now, Setpoint{0.2, 0.2});
    link.onBytes(now, frame(2, 0, 200, 200));
    link.tick(now);
    for (const Command& sent : drain(link, robot)) EXPECT_EQ(sent, driveDirect(0, 0));
  }
  EXPECT_EQ(link.counters().retried_stops, 2U);
  EXPECT_EQ(link.linkState(), LinkState::kNotObeying);
  // It hears again and reports the stop: obeying, and the next command is sent.
  now += 15ms;
  link.onBytes(now, frame(2, 0, 0, 0));
  EXPECT_EQ(link.linkState(), LinkState::kUp);
  EXPECT_EQ(link.takeMessages().back(), "robot 1: obeys again (reports the stop)");
  link.onSetpoint(now, Setpoint{0.2, 0.2});
  EXPECT_EQ(drain(link, robot), std::vector<Command>{driveDirect(200, 200)});
}

// An obeying robot under the agents' 15 Hz commands, every one different, reporting each 100 ms
// late (radio and stream frame), is never taken for a disobedient one.
TEST(RobotLink, AnObeyingRobotBehindALateRadioIsNeverFlagged) {
  RobotLink link(testRobot(), LinkTiming{});
  oi::CommandParser robot;
  const Time t = bringUp(link, kT0);
  std::vector<std::pair<Time, Command>> heard;  // what the robot received, and when
  std::int16_t right = 0;
  std::int16_t left = 0;
  for (int ms = 15; ms <= 5000; ms += 15) {
    const Time now = t + std::chrono::milliseconds(ms);
    if (ms % 60 == 0) {
      const double speed = 0.1 + 0.3 * ((ms / 60) % 7) / 7.0;
      link.onSetpoint(now, Setpoint{speed, 0.4 - speed});
    }
    for (const Command& sent : drain(link, robot)) heard.emplace_back(now + 100ms, sent);
    while (!heard.empty() && heard.front().first <= now) {
      const auto& drive = std::get<cmd::DriveDirect>(heard.front().second);
      right = drive.right_mm_s;
      left = drive.left_mm_s;
      heard.erase(heard.begin());
    }
    link.onBytes(now, frame(2, 0, right, left));
    link.tick(now);
  }
  EXPECT_EQ(link.counters().not_obeying, 0U);
  EXPECT_EQ(link.linkState(), LinkState::kUp);
  EXPECT_GT(link.counters().drive_commands, 80U);
}

}  // namespace
}  // namespace hrvo::bridge::test
