// SPDX-License-Identifier: Apache-2.0
// hrvo-bridge against emulated robots on real pseudo-terminals, over DDS: the exact
// Start/Safe/Drive Direct bytes, the stop after commands cease, emergency stop, reconnect after
// the pty disappears and reappears, a silent link, corrupt and truncated frames, Passive mode,
// SIGTERM. Measured latencies are printed.

#include <csignal>
#include <iostream>
#include <limits>

#include "bridge_test_support.h"
#include "bridge_core.h"
#include "hrvo/oi/stream.h"

namespace hrvo::bridge::test {
namespace {

namespace K = msg::RobotTelemetry_Constants;
using oi::Command;
namespace cmd = oi::cmd;

// Slack for a loaded 2-core machine (the bridge ticks every 10 ms; DDS adds ~0.1-3 ms).
constexpr double kSlackMs = 60.0;
constexpr double kCommandPeriodMs = 1000.0 / 15.0;
constexpr double kStaleAfterMs = 3 * kCommandPeriodMs;

const std::vector<std::uint8_t> kHandshakeBytes = {
    0, 0, 0, 0,              // flush: completes any stale partial command
    145, 0, 0, 0, 0,         // Drive Direct stop, before anything else
    128,                     // Start
    148, 8, 7, 35, 22, 23, 25, 26, 41, 42,  // Stream: drops, mode, battery, requested speeds
};

using BridgeIntegration = BridgeFixture;

TEST_F(BridgeIntegration, HandshakeAndDriveDirectBytesAreExact) {
  start(0, {{1, oi::Model::kCreate2, 0.3}, {2, oi::Model::kCreate1, 0.5, oi::OiModeEncoding::kPlusOne}});
  waitUntilSafe(0, 1);
  waitUntilSafe(1, 2);  // mode + 1 firmware is recognised from the Passive frame after Start
  for (const auto& robot : robots_) {
    std::vector<std::uint8_t> expected = kHandshakeBytes;
    expected.push_back(131);  // Safe, once a frame in Passive showed the mode encoding
    const std::vector<std::uint8_t> got = robot->bytes(0);
    ASSERT_GE(got.size(), expected.size());
    EXPECT_EQ(std::vector<std::uint8_t>(got.begin(), got.begin() + static_cast<long>(expected.size())),
              expected);
  }
  // Left 0.1, right 0.2 m/s -> [145][0 200][0 100]: right wheel first, mm/s.
  agents_[0]->start(0.1, 0.2);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 100), 5s));
  const auto bytes = robots_[0]->bytes(0);
  const std::vector<std::uint8_t> drive = {145, 0x00, 0xC8, 0x00, 0x64};
  EXPECT_NE(std::search(bytes.begin(), bytes.end(), drive.begin(), drive.end()), bytes.end());
  // Clamped to robot 1's max_wheel_speed 0.3 m/s; reverse is negative big-endian.
  agents_[0]->start(-1.0, 2.0);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(300, -300), 5s));
  agents_[0]->stop();
  // The commands taken are counted in robot 1's telemetry (the launcher's readiness uses it).
  ASSERT_TRUE(telemetry_.waitFor(1, [](const msg::RobotTelemetry& s) {
    return s.commands_received() >= 2;
  }, 5s));
  // Robot 2 (Create 1, 57600 baud) is driven by its own commands only.
  agents_[1]->start(0.05, 0.05);
  ASSERT_TRUE(robots_[1]->waitFor(driveAfter(50, 50), 5s));
  EXPECT_FALSE(driveAfter(300, -300)(robots_[1]->commands()));
  // Telemetry reports Safe once the handshake is through (the mode is unknown while the first
  // handshake learns the firmware's encoding).
  auto t = telemetry_.waitFor(2, [](const msg::RobotTelemetry& s) {
    return s.packets_total() > 5 && s.oi_mode() == K::OI_MODE_SAFE;
  }, 5s);
  ASSERT_TRUE(t);
  EXPECT_FLOAT_EQ(t->sample.battery_charge(), 2100 * 3.6F);
  EXPECT_FLOAT_EQ(t->sample.battery_capacity(), 3000 * 3.6F);
  EXPECT_EQ(t->sample.packets_corrupt(), 0U);
}

TEST_F(BridgeIntegration, StopsWithinTheDeadlineAfterCommandsCease) {
  start(1, {{1, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  // An attempt in which this process was descheduled past the deadline between two commands
  // proves nothing (the bridge rightly stopped during the pause): it is repeated, a few times.
  constexpr int kAttempts = 3;
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    const Clock::time_point begun = Clock::now();
    agents_[0]->start(0.2, 0.2);
    ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200, begun), 5s));
    const Clock::time_point last = agents_[0]->stop();  // the agent dies
    // The stop that follows the last drive the robot obeyed: a stop the bridge sent earlier (it
    // still waited for the first command, or a command reached it late on a busy machine) can
    // reach the robot after the agent's last command was written, and the drive after it too (CI
    // once measured such a stop 2 ms after the only command; a loaded machine 0.05 ms).
    ASSERT_TRUE(robots_[0]->waitFor(driveAfter(0, 0, last), 5s));
    const Clock::time_point after = std::max(last, *lastDrive(*robots_[0], 200, 200, begun));
    ASSERT_TRUE(robots_[0]->waitFor(driveAfter(0, 0, after), 5s));
    const double stop_ms = msBetween(last, *firstDrive(*robots_[0], 0, 0, after));
    const double gap_ms = std::chrono::duration<double, std::milli>(agents_[0]->longestGap()).count();
    std::cout << "stop after commands ceased: " << stop_ms << " ms after the last command (deadline "
              << kStaleAfterMs << " ms; longest pause between commands " << gap_ms << " ms)\n";
    if (stop_ms < kStaleAfterMs - 5.0 && gap_ms >= kStaleAfterMs - 5.0) {
      ASSERT_LT(attempt, kAttempts) << "this process was descheduled past the deadline in every attempt";
      continue;
    }
    EXPECT_GE(stop_ms, kStaleAfterMs - 5.0);  // not before the deadline
    EXPECT_LE(stop_ms, kStaleAfterMs + kSlackMs);
    break;
  }
}

TEST_F(BridgeIntegration, EmergencyStopStopsAllRobotsWithinOneCommandPeriod) {
  ASSERT_NO_FATAL_FAILURE(startTwoRobotsDriving(2));
  const Clock::time_point engaged = Clock::now();
  setEmergencyStop(true);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    ASSERT_TRUE(robots_[i]->waitFor(driveAfter(0, 0, engaged), 2s));
    const double ms = msBetween(engaged, *firstDrive(*robots_[i], 0, 0, engaged));
    std::cout << "emergency stop: robot " << i + 1 << " stopped " << ms << " ms after engage\n";
    EXPECT_LE(ms, kCommandPeriodMs);
  }
  // Held while engaged although the agents keep commanding: observe a few command periods.
  const Clock::time_point held_from = Clock::now();
  ASSERT_FALSE(robots_[0]->waitFor(driveAfter(200, 200, held_from), 400ms));
  EXPECT_FALSE(driveAfter(300, 300, held_from)(robots_[1]->commands()));
  const Clock::time_point released = Clock::now();
  setEmergencyStop(false);
  EXPECT_TRUE(robots_[0]->waitFor(driveAfter(200, 200, released), 2s));
  EXPECT_TRUE(robots_[1]->waitFor(driveAfter(300, 300, released), 2s));
}

TEST_F(BridgeIntegration, ReconnectsAfterThePtyClosesAndReappears) {
  start(3, {{1, oi::Model::kCreate2}, {2, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  waitUntilSafe(1, 2);
  agents_[0]->start(0.2, 0.2);
  agents_[1]->start(0.1, 0.1);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200), 5s));
  const Clock::time_point hung_up = Clock::now();
  robots_[0]->hangUp();
  auto down = telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.link_state() == K::LINK_DOWN;
  }, 5s, hung_up);
  ASSERT_TRUE(down) << "link loss not reported";
  std::cout << "reconnect: hang-up reported LINK_DOWN after " << msBetween(hung_up, down->arrival)
            << " ms\n";
  // The other robot keeps being driven while robot 1's link is dead.
  const Clock::time_point meanwhile = Clock::now();
  ASSERT_TRUE(robots_[1]->waitFor(
      [&](const std::vector<EmulatedRobot::Received>& received) {
        return std::count_if(received.begin(), received.end(), [&](const auto& r) {
                 return r.time >= meanwhile && std::holds_alternative<cmd::DriveDirect>(r.command);
               }) >= 3;
      },
      2s));

  const Clock::time_point reappeared = Clock::now();
  robots_[0]->reappear();
  ASSERT_TRUE(robots_[0]->waitFor(
      [](const auto& received) {
        return std::any_of(received.begin(), received.end(),
                           [](const auto& r) { return r.connection == 1; });
      },
      5s));
  auto up = telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.link_state() == K::LINK_UP && t.oi_mode() == K::OI_MODE_SAFE;
  }, 5s, reappeared);
  ASSERT_TRUE(up) << "no Safe telemetry after the reconnect";
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200, reappeared), 5s));
  const auto first_bytes = robots_[0]->bytes(1);
  std::cout << "reconnect: back in Safe " << msBetween(reappeared, up->arrival)
            << " ms after the pty reappeared (" << msBetween(hung_up, up->arrival)
            << " ms after the hang-up)\n";
  // On reconnect the robot is sent a stop before anything else.
  ASSERT_GE(first_bytes.size(), kHandshakeBytes.size());
  EXPECT_EQ(std::vector<std::uint8_t>(first_bytes.begin(),
                                      first_bytes.begin() + static_cast<long>(kHandshakeBytes.size())),
            kHandshakeBytes);
}

TEST_F(BridgeIntegration, SilentLinkIsReportedStaleAndReopened) {
  start(4, {{1, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  const Clock::time_point silent_from = Clock::now();
  robots_[0]->setSilent(true);
  auto stale = telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.link_state() == K::LINK_STALE;
  }, 5s, silent_from);
  ASSERT_TRUE(stale);
  std::cout << "silent link: LINK_STALE after " << msBetween(silent_from, stale->arrival)
            << " ms (link timeout 200 ms)\n";
  EXPECT_GE(msBetween(silent_from, stale->arrival), 180.0);
  // The bridge reopens the same path and starts again with a stop and Start.
  const auto so_far = robots_[0]->commands();
  const auto starts_before = std::count_if(so_far.begin(), so_far.end(), [](const auto& r) {
    return std::holds_alternative<cmd::Start>(r.command);
  });
  EXPECT_EQ(starts_before, 1);
  ASSERT_TRUE(robots_[0]->waitFor([](const auto& received) {
    return std::count_if(received.begin(), received.end(), [](const auto& r) {
             return std::holds_alternative<cmd::Start>(r.command);
           }) >= 2;
  }, 5s));
  const Clock::time_point resumed = Clock::now();
  robots_[0]->setSilent(false);
  EXPECT_TRUE(telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.link_state() == K::LINK_UP && t.oi_mode() == K::OI_MODE_SAFE;
  }, 5s, resumed));
}

TEST_F(BridgeIntegration, CorruptAndTruncatedFramesAreCountedAndResynchronised) {
  start(5, {{1, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  oi::SensorData data;
  data.oi_mode_raw = 2;
  std::vector<std::uint8_t> corrupt = *oi::encodeStreamFrame(data, streamPacketIds());
  corrupt[8] ^= 0x5A;  // a voltage byte: the checksum fails
  std::vector<std::uint8_t> truncated = *oi::encodeStreamFrame(data, streamPacketIds());
  truncated.resize(12);
  std::vector<std::uint8_t> garbage = {19, 0, 19, 22, 7, 255, 3};
  std::vector<std::uint8_t> faults = corrupt;
  faults.insert(faults.end(), truncated.begin(), truncated.end());
  faults.insert(faults.end(), garbage.begin(), garbage.end());
  const Clock::time_point injected = Clock::now();
  robots_[0]->inject(faults);
  auto counted = telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.packets_corrupt() >= 2;
  }, 5s, injected);
  ASSERT_TRUE(counted) << "corrupt frames not counted";
  // Resynchronised: valid frames keep coming, the link stays up and in Safe.
  const std::uint32_t total = counted->sample.packets_total();
  auto later = telemetry_.waitFor(1, [&](const msg::RobotTelemetry& t) {
    return t.packets_total() >= total + 10 && t.link_state() == K::LINK_UP &&
           t.oi_mode() == K::OI_MODE_SAFE;
  }, 5s, counted->arrival);
  ASSERT_TRUE(later);
  std::cout << "corrupt frames: " << later->sample.packets_corrupt() << " of "
            << later->sample.packets_total() << " counted corrupt\n";
  EXPECT_LE(later->sample.packets_corrupt(), 4U);
  agents_[0]->start(0.1, 0.1);
  EXPECT_TRUE(robots_[0]->waitFor(driveAfter(100, 100), 5s));
}

TEST_F(BridgeIntegration, PassiveModeIsReportedAndNotForcedBack) {
  start(6, {{1, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  agents_[0]->start(0.2, 0.2);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200), 5s));
  const Clock::time_point dropped = Clock::now();
  robots_[0]->setWheelDrop(true);
  auto passive = telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.oi_mode() == K::OI_MODE_PASSIVE && (t.bumps_wheel_drops() & K::WHEEL_DROP_LEFT) != 0;
  }, 5s, dropped);
  ASSERT_TRUE(passive);
  // The agent keeps commanding; the bridge sends neither Safe nor the agent's drives, only stops
  // (which a Passive robot ignores): observe 0.5 s.
  const auto no_safe = [&](const std::vector<EmulatedRobot::Received>& received) {
    return std::any_of(received.begin(), received.end(), [&](const auto& r) {
      const auto* drive = std::get_if<cmd::DriveDirect>(&r.command);
      return r.time >= dropped && (std::holds_alternative<cmd::Safe>(r.command) ||
                                   (drive && (drive->right_mm_s != 0 || drive->left_mm_s != 0)));
    });
  };
  EXPECT_FALSE(robots_[0]->waitFor(no_safe, 500ms));
  EXPECT_EQ(robots_[0]->mode(), oi::OiMode::kPassive);
}

// A robot that stops hearing the bridge but keeps streaming drives on with its last command.
// Once the agent's command changes, the bridge sees the robot's requested wheels (packets 41/42)
// disagree, reports the link not obeying and keeps sending stops; the first thing the robot hears
// when its radio recovers is a stop, and the link is up again.
TEST_F(BridgeIntegration, ARobotThatStopsHearingIsReportedNotObeyingAndStopped) {
  start(9, {{1, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  agents_[0]->start(0.2, 0.2);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200), 5s));
  robots_[0]->setDeaf(true);
  const Clock::time_point deaf = Clock::now();
  agents_[0]->start(0.1, 0.3);
  ASSERT_TRUE(telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.link_state() == K::LINK_NOT_OBEYING;
  }, 3s, deaf));
  EXPECT_EQ(robots_[0]->wheels(), (std::pair<std::int16_t, std::int16_t>{200, 200}));
  const Clock::time_point hears = Clock::now();
  robots_[0]->setDeaf(false);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(0, 0, hears), 2s));
  for (const auto& r : robots_[0]->commands()) {
    if (r.time < hears) continue;
    EXPECT_EQ(std::get<cmd::DriveDirect>(r.command), (cmd::DriveDirect{0, 0}))
        << "the first command heard again must be a stop";
    break;
  }
  // Obeying again: the link is up and the agent's commands go through.
  ASSERT_TRUE(telemetry_.waitFor(1, [](const msg::RobotTelemetry& t) {
    return t.link_state() == K::LINK_UP;
  }, 3s, hears));
  EXPECT_TRUE(robots_[0]->waitFor(driveAfter(300, 100, hears), 3s));
}

// A robot whose mode byte says Passive while it really stays in Safe would keep driving if the
// bridge only stopped talking to it: the bridge sends it stops, so it stops.
TEST_F(BridgeIntegration, ARobotThatOnlySaysItIsPassiveIsStopped) {
  start(20, {{1, oi::Model::kCreate2}});  // domain 220: 209 is the last below the localization's
  waitUntilSafe(0, 1);
  agents_[0]->start(0.2, 0.2);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200), 5s));
  const Clock::time_point lies = Clock::now();
  robots_[0]->setReportsPassive(true);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(0, 0, lies), 2s));
  EXPECT_EQ(robots_[0]->mode(), oi::OiMode::kSafe);
  EXPECT_EQ(robots_[0]->wheels(), (std::pair<std::int16_t, std::int16_t>{0, 0}));
}

// A second WheelCommand writer for the one robot, of ownership strength 100, takes it over (DDS
// gives the strongest writer the instance): the bridge cannot tell whose command is true, but it
// says in Health that more writers than one agent per robot are on the domain.
TEST_F(BridgeIntegration, AnExtraWheelCommandWriterIsReported) {
  start(21, {{1, oi::Model::kCreate2}});  // domain 221: 210-219 are the localization's
  waitUntilSafe(0, 1);
  agents_[0]->start(0.2, 0.2);
  ASSERT_TRUE(robots_[0]->waitFor(driveAfter(200, 200), 5s));
  LatestHealth health_log(*participant_);
  dds::Participant intruder(dds::ParticipantConfig{HRVO_DDS_QOS_FILE, "hrvo_default", domain_},
                            "intruder");
  dds::WriterOptions strong;
  strong.ownership_strength = 100;
  dds::Writer<msg::WheelCommand> rogue_writer(intruder, dds::WriterEvents{}, strong);
  ASSERT_TRUE(rogue_writer.waitForMatch(1, 15s));
  Agent rogue(rogue_writer, 1);
  rogue.start(0.4, 0.4);
  const auto health =
      health_log.waitFor([](const msg::Health& h) { return h.extra_writers() == 1; }, 10s);
  ASSERT_TRUE(health);
  EXPECT_EQ(health->last_error(),
            "2 WheelCommand writers for 1 robot(s): 1 more than one agent per robot is on the domain");
  rogue.stop();
}

TEST_F(BridgeIntegration, SigtermStopsEveryRobotThenExits) {
  ASSERT_NO_FATAL_FAILURE(startTwoRobotsDriving(7));
  const Clock::time_point term = Clock::now();
  bridge_->signal(SIGTERM);
  const auto exit_code = bridge_->waitExit(5s);
  ASSERT_TRUE(exit_code);
  EXPECT_EQ(*exit_code, 0);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    ASSERT_TRUE(robots_[i]->waitFor(driveAfter(0, 0, term), 1s)) << "robot " << i + 1;
    // The stop is the last thing it received.
    const auto received = robots_[i]->commands();
    ASSERT_FALSE(received.empty());
    EXPECT_EQ(received.back().command, (Command{cmd::DriveDirect{0, 0}}));
    std::cout << "SIGTERM: robot " << i + 1 << " stopped "
              << msBetween(term, *firstDrive(*robots_[i], 0, 0, term)) << " ms after the signal\n";
  }
}

TEST_F(BridgeIntegration, BadCommandsAreDroppedAndCountedOnHealth) {
  start(8, {{1, oi::Model::kCreate2}});
  waitUntilSafe(0, 1);
  LatestHealth health_log(*participant_);
  const Clock::time_point from = Clock::now();
  agents_[0]->publish(std::numeric_limits<double>::quiet_NaN(), 0.2);
  Agent stranger(*commands_, 42);  // not in the bridge's YAML
  stranger.publish(0.2, 0.2);
  const auto health = health_log.waitFor(
      [](const msg::Health& h) { return h.dropped_not_finite() >= 1 && h.dropped_unknown_id() >= 1; },
      10s);
  ASSERT_TRUE(health);
  EXPECT_EQ(health->service(), "bridge");
  EXPECT_EQ(health->instance(), "bridge");
  EXPECT_GE(health->samples_received(), 2U);
  // Nothing moved the robot (the stop the bridge sends on entering Safe may arrive meanwhile).
  const auto received = robots_[0]->commands();
  EXPECT_FALSE(std::any_of(received.begin(), received.end(), [&](const auto& r) {
    const auto* drive = std::get_if<cmd::DriveDirect>(&r.command);
    return r.time >= from && drive && (drive->right_mm_s != 0 || drive->left_mm_s != 0);
  }));
}

TEST(BridgeCli, BadConfigExitsWithCode2AndOneLine) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hrvo_bridge_bad_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << "dds: {profiles_file: x.xml}\nrobots:\n  - {id: 1, device: /dev/a, "
                         "model: roomba}\n";
  dds::test::ChildProcess bridge({HRVO_BRIDGE_PATH, "--config", path.string()}, {});
  EXPECT_EQ(bridge.waitExit(10s), 2);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hrvo::bridge::test
