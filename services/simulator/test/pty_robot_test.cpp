// SPDX-License-Identifier: Apache-2.0
// An emulated robot behind a real pseudo-terminal, driven with real bytes from the host side
// exactly as the bridge drives /dev/rfcommN. Simulator time is stepped by the test (no sleeps):
// each step moves the bytes the host wrote into the core and the robot's bytes out to the pty.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hrvo/config/scenario.h"
#include "hrvo/kinematics/differential_drive.h"
#include "hrvo/oi/commands.h"
#include "hrvo/oi/stream_parser.h"
#include "pty_port.h"
#include "simulator_core.h"

namespace hrvo::simulator {
namespace {

namespace oi = hrvo::oi;

const char* const kScenario = R"(
name: one_robot
time_step: 0.0666667
max_time: 60.0
kinematics: differential_drive
robots:
  - {id: 4, start: [0.0, 0.0, 0.3], goal: [5.0, 5.0], wheel_base: 0.26}
)";

class PtyRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hrvo_sim_pty_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    SimulatorConfig config;
    config.link.latency = 0.05;
    config.link.command_timeout = 0.1;
    config.camera.noise_sigma = 0.0;
    core_.emplace(config::parseScenario(kScenario, "one_robot.yaml"), config);
    port_.emplace(dir_ / "robot_4.tty");
    port_->open();
    openHost();
  }
  void TearDown() override {
    if (host_ >= 0) ::close(host_);
    port_.reset();
    std::filesystem::remove_all(dir_);
  }

  // The host side: open the stable path like the bridge opens /dev/rfcommN.
  void openHost() {
    if (host_ >= 0) ::close(host_);
    host_ = ::open(port_->linkPath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(host_, 0) << std::strerror(errno);
    termios tio{};
    ASSERT_EQ(tcgetattr(host_, &tio), 0);
    cfmakeraw(&tio);
    cfsetispeed(&tio, B57600);
    cfsetospeed(&tio, B57600);
    ASSERT_EQ(tcsetattr(host_, TCSANOW, &tio), 0);
    tcflush(host_, TCIOFLUSH);
  }

  template <typename Bytes>
  void hostWrite(const Bytes& bytes) {
    ASSERT_EQ(::write(host_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }

  // NOLINTNEXTLINE(readability-make-member-function-const): it drains the pty; not const.
  std::vector<std::uint8_t> hostRead() {
    std::vector<std::uint8_t> bytes;
    std::uint8_t buffer[4096];
    while (true) {
      const ssize_t n = ::read(host_, buffer, sizeof buffer);
      if (n <= 0) break;
      bytes.insert(bytes.end(), buffer, buffer + n);
    }
    return bytes;
  }

  // One physics step, the way the node serves a port.
  void step() {
    core_->fromHost(0, port_->read());
    core_->step();
    port_->write(core_->toHost(0));
  }

  void run(double seconds) {
    const double end = core_->time() + seconds;
    while (core_->time() < end - 1e-9) step();
  }

  std::filesystem::path dir_;
  std::optional<SimulatorCore> core_;
  std::optional<PtyPort> port_;
  int host_ = -1;
};

TEST_F(PtyRobotTest, StartSafeStreamAndDriveDirectAreParsedAndAnswered) {
  const std::vector<std::uint8_t> ids = {oi::packet_id::kOiMode, oi::packet_id::kBumpsWheelDrops,
                                         oi::packet_id::kVoltage,
                                         oi::packet_id::kRequestedRightVelocity,
                                         oi::packet_id::kRequestedLeftVelocity};
  hostWrite(oi::encodeStart());
  hostWrite(oi::encodeSafe());
  hostWrite(*oi::encodeStream(ids, oi::BaudCode::k57600, oi::Model::kCreate1));
  hostWrite(oi::encodeDriveDirect(0.2, 0.1));
  run(1.0);
  auto parser = *oi::StreamParser::create(ids);
  const std::vector<oi::SensorData> frames = parser.feed(hostRead());
  // 1 s of 15 ms frames, the first sent 50 ms after the request and taking 50 ms back.
  EXPECT_GE(frames.size(), 55U);
  EXPECT_LE(frames.size(), 62U);
  EXPECT_EQ(parser.stats().framesCorrupt(), 0U);
  EXPECT_EQ(parser.stats().bytes_skipped, 0U);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(*oi::decodeOiMode(*frames.back().oi_mode_raw), oi::OiMode::kSafe);
  EXPECT_EQ(*frames.back().requested_right_velocity_mm_s, 200);
  EXPECT_EQ(*frames.back().requested_left_velocity_mm_s, 100);
}

TEST_F(PtyRobotTest, DriveDirectMovesTheRobotAsTheKinematicEquationsSay) {
  hostWrite(oi::encodeStart());
  hostWrite(oi::encodeSafe());
  hostWrite(oi::encodeDriveDirect(0.25, 0.15));
  // Find the step from which the world drives the commanded wheels.
  double started = -1.0;
  while (core_->time() < 1.0 && started < 0.0) {
    const double before = core_->time();
    step();
    if (core_->world().robots()[0].wheels.right != 0.0) started = before;
  }
  ASSERT_GE(started, 0.05 - 1e-9);  // not before the link latency
  ASSERT_LE(started, 0.05 + 0.005 + 1e-9);
  run(3.0);
  const kinematics::Pose2 expected = kinematics::integrate(
      kinematics::Pose2{0.0, 0.0, 0.3}, kinematics::WheelSpeeds{0.15, 0.25}, 0.26,
      core_->time() - started);
  const kinematics::Pose2& pose = core_->world().robots()[0].pose;
  EXPECT_NEAR(pose.x, expected.x, 1e-9);
  EXPECT_NEAR(pose.y, expected.y, 1e-9);
  EXPECT_NEAR(kinematics::wrapAngle(pose.theta - expected.theta), 0.0, 1e-9);
  EXPECT_GT(std::hypot(pose.x, pose.y), 0.5);
}

TEST_F(PtyRobotTest, TruncatedAndCorruptCommandsAreIgnoredAndCounted) {
  hostWrite(oi::encodeStart());
  hostWrite(oi::encodeSafe());
  hostWrite(std::vector<std::uint8_t>{0x01, 0x02, 0x03});  // no opcodes
  hostWrite(std::vector<std::uint8_t>{145, 0x01});         // Drive Direct cut short
  run(0.5);
  const EmulatedRobotStats& stats = core_->link(0).robot().stats();
  EXPECT_EQ(stats.unknown_bytes, 3U);
  EXPECT_EQ(stats.truncated_commands, 1U);
  EXPECT_EQ(core_->link(0).robot().wheelSpeeds().right, 0.0);
  hostWrite(oi::encodeDriveDirect(0.1, 0.1));
  run(0.2);
  EXPECT_DOUBLE_EQ(core_->link(0).robot().wheelSpeeds().right, 0.1);
}

TEST_F(PtyRobotTest, LinkDropHangsUpAndTheSamePathReopens) {
  hostWrite(oi::encodeStart());
  hostWrite(oi::encodeSafe());
  hostWrite(oi::encodeDriveDirect(0.2, 0.2));
  run(0.2);
  const std::string first = port_->slavePath();
  port_->close();
  core_->dropLink(0);
  // While the link is down the path leads nowhere (ENOENT), never to a freed /dev/pts/N.
  EXPECT_FALSE(std::filesystem::is_symlink(port_->linkPath()));
  const int reopened = ::open(port_->linkPath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  const int reopen_errno = errno;
  EXPECT_LT(reopened, 0);
  EXPECT_EQ(reopen_errno, ENOENT);
  if (reopened >= 0) ::close(reopened);
  pollfd fd{host_, POLLIN, 0};
  ASSERT_EQ(::poll(&fd, 1, 1000), 1);
  EXPECT_NE(fd.revents & (POLLHUP | POLLERR), 0);
  std::uint8_t byte = 0;
  EXPECT_LE(::read(host_, &byte, 1), 0);
  run(0.5);  // no watchdog: the robot keeps driving while the link is down
  EXPECT_DOUBLE_EQ(core_->link(0).robot().wheelSpeeds().right, 0.2);
  port_->open();
  EXPECT_EQ(std::filesystem::read_symlink(port_->linkPath()).string(), port_->slavePath());
  openHost();
  hostWrite(oi::encodeDriveDirect(0.0, 0.0));
  hostWrite(*oi::encodeSensors(oi::packet_id::kOiMode));
  run(0.2);
  EXPECT_EQ(core_->link(0).robot().wheelSpeeds().right, 0.0);
  EXPECT_EQ(hostRead(), std::vector<std::uint8_t>{2});  // still Safe
}

// The kernel gives a freed /dev/pts/N to the next pty anyone creates. A host reconnecting to a
// port that is down must not land on that other pty and steal its bytes.
TEST_F(PtyRobotTest, ClosedPortPathDoesNotReachAPtyThatReusedItsNumber) {
  const std::string first = port_->slavePath();
  ::close(std::exchange(host_, -1));  // nothing holds the old pty: its number is free
  port_->close();
  PtyPort other(dir_ / "other.tty");
  other.open();  // usually gets `first` back (another process may take it first)
  const int intruder = ::open(port_->linkPath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  EXPECT_LT(intruder, 0) << port_->linkPath() << " opened " << first << ", another port";
  if (intruder >= 0) ::close(intruder);
}

TEST_F(PtyRobotTest, ClosingLeavesALinkRepointedBySomeoneElse) {
  PtyPort newer(port_->linkPath());  // e.g. a newer simulator on the same run_dir
  newer.open();
  port_->close();
  EXPECT_EQ(std::filesystem::read_symlink(newer.linkPath()).string(), newer.slavePath());
}

}  // namespace
}  // namespace hrvo::simulator
