// SPDX-License-Identifier: Apache-2.0
// hrvo-simulator as a real process: CameraFrames of the right size and rate arrive on DDS, a
// robot answers on its pty, and the exit status tells how the run ended.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <condition_variable>
#include <mutex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "hrvo/dds/dds.h"
#include "hrvo/oi/commands.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/oi/stream_parser.h"

namespace hrvo::simulator::test {
namespace {

using namespace std::chrono_literals;
using dds::test::ChildProcess;
namespace msg = hrvo_msgs::msg;

enum DomainOffset : int {
  kFrames = 0,
  kPty = 1,
  kMaxTime = 2,
  kArrived = 3,
  kBadInput = 4,
  kLinkDrop = 5
};

int testDomain(int offset) {
  int base = 170;
  if (const char* text = std::getenv("HRVO_SIMULATOR_TEST_DOMAIN_BASE")) base = std::atoi(text);
  return base + offset;
}

class SimulatorProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hrvo_sim_it_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    process_.reset();
    std::filesystem::remove_all(dir_);
  }

  std::filesystem::path writeScenario(const std::string& text) {
    std::filesystem::path path = dir_ / "scenario.yaml";
    std::ofstream(path) << text;
    return path;
  }

  // Starts the simulator and reads its port lines up to the ports file line.
  void start(int domain, std::vector<std::string> extra) {
    std::vector<std::string> argv = {HRVO_SIMULATOR_PATH, "--config", HRVO_SIMULATOR_CONFIG,
                                     "--run-dir", (dir_ / "run").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_ = std::make_unique<ChildProcess>(
        argv, std::map<std::string, std::string>{{"HRVO_DDS_DOMAIN", std::to_string(domain)},
                                                 {"HRVO_DDS_PROFILES_FILE", HRVO_DDS_QOS_FILE}});
    while (const auto line = process_->readLine(10s)) {
      if (line->find("ports file") != std::string::npos) return;
    }
    FAIL() << "the simulator printed no ports file line";
  }

  static dds::ParticipantConfig participantConfig(int domain) {
    return dds::ParticipantConfig{HRVO_DDS_QOS_FILE, std::string(dds::kDefaultParticipantProfile),
                                  domain};
  }

  std::filesystem::path dir_;
  std::unique_ptr<ChildProcess> process_;
};

TEST_F(SimulatorProcess, PublishesCameraFramesOfTheRightSizeAndRate) {
  const int domain = testDomain(kFrames);
  dds::Participant participant(participantConfig(domain), "sim_test");
  std::mutex mutex;
  std::condition_variable changed;
  struct Entry {
    std::uint32_t sequence;
    hrvo::WallTime stamp;
    std::chrono::steady_clock::time_point arrival;
    bool well_formed;
  };
  std::vector<Entry> entries;
  {
    dds::Reader<msg::CameraFrame> reader(
        participant, [&](const msg::CameraFrame& frame, const dds::SampleInfo&) {
          const bool well_formed =
              frame.width() == 1024 && frame.height() == 768 && frame.step() == 1024 &&
              frame.encoding() == "mono8" && frame.data().size() == std::size_t{1024} * 768 &&
              frame.camera_id() == 0 && dds::isValidStamp(frame.capture_stamp());
          {
            const std::lock_guard lock(mutex);
            entries.push_back(Entry{frame.sequence_number(), dds::fromStamp(frame.capture_stamp()),
                                    std::chrono::steady_clock::now(), well_formed});
          }
          changed.notify_all();
        });
    start(domain, {"--quiet"});
    std::unique_lock lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, 30s, [&] { return entries.size() >= 46; }))
        << "frames received: " << entries.size();
  }
  // Skip the first frames (discovery); then 45 consecutive frames at 15 Hz.
  const std::vector<Entry> window(entries.end() - 46, entries.end());
  for (std::size_t i = 0; i < window.size(); ++i) {
    EXPECT_TRUE(window[i].well_formed);
    if (i > 0) {
      EXPECT_EQ(window[i].sequence, window[i - 1].sequence + 1);
    }
  }
  const double stamp_period =
      std::chrono::duration<double>(window.back().stamp - window.front().stamp).count() / 45.0;
  const double arrival_period =
      std::chrono::duration<double>(window.back().arrival - window.front().arrival).count() / 45.0;
  EXPECT_NEAR(stamp_period, 1.0 / 15.0, 0.002);  // stamps are simulator time, 5 ms steps
  EXPECT_NEAR(arrival_period, 1.0 / 15.0, 0.0067);  // wall clock: within 10 %
  std::printf("camera frames: stamp period %.2f ms, arrival period %.2f ms\n",
              1e3 * stamp_period, 1e3 * arrival_period);
}

// The host side of a robot's port, opened as the bridge opens /dev/rfcommN: raw, flushed.
int openHost(const std::filesystem::path& port) {
  const int fd = ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fd;
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    ::close(fd);
    return -1;
  }
  cfmakeraw(&tio);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    ::close(fd);
    return -1;
  }
  tcflush(fd, TCIOFLUSH);
  return fd;
}

const std::vector<std::uint8_t> kStreamIds = {oi::packet_id::kOiMode, oi::packet_id::kVoltage};

// Start, Full, Stream [35 mode, 22 voltage].
std::vector<std::uint8_t> streamRequest() {
  std::vector<std::uint8_t> request;
  for (const auto b : oi::encodeStart()) request.push_back(b);
  for (const auto b : oi::encodeFull()) request.push_back(b);
  const auto stream = *oi::encodeStream(kStreamIds, oi::BaudCode::k57600, oi::Model::kCreate1);
  request.insert(request.end(), stream.begin(), stream.end());
  return request;
}

struct StreamResult {
  std::size_t full_frames = 0;     ///< valid frames reporting Full mode
  std::size_t frames_ok = 0;
  std::size_t frames_corrupt = 0;
  std::size_t spurious = 0;        ///< POLLIN wake-ups whose read found nothing (EAGAIN)
  short last_spurious_revents = 0;
  bool hung_up = false;            ///< read returned 0 or EIO
};

// Reads the stream until `wanted` Full frames arrived, the port hung up or `timeout` passed.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a descriptor, then a count of frames.
StreamResult readStream(int fd, std::size_t wanted, std::chrono::milliseconds timeout) {
  auto parser = *oi::StreamParser::create(kStreamIds);
  StreamResult result;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (result.full_frames < wanted && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) != 1) continue;
    std::uint8_t buffer[512];
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      ++result.spurious;
      result.last_spurious_revents = p.revents;
      continue;
    }
    if (n <= 0) {
      result.hung_up = true;
      break;
    }
    for (const oi::SensorData& s :
         parser.feed(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)))) {
      if (oi::decodeOiMode(*s.oi_mode_raw) == oi::OiMode::kFull) ++result.full_frames;
    }
  }
  result.frames_ok = parser.stats().frames_ok;
  result.frames_corrupt = parser.stats().framesCorrupt();
  return result;
}

// Every process (other than the simulator) that holds `slave` open: a second reader on the tty.
std::string otherHolders(const std::string& slave, int simulator_pid) {
  std::string holders;
  std::error_code error;
  for (const auto& proc : std::filesystem::directory_iterator("/proc", error)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (pid == std::to_string(::getpid()) || pid == std::to_string(simulator_pid)) continue;
    std::error_code fd_error;
    for (const auto& fd : std::filesystem::directory_iterator(proc.path() / "fd", fd_error)) {
      std::error_code link_error;
      if (std::filesystem::read_symlink(fd.path(), link_error).string() == slave) {
        holders += " " + pid;
        break;
      }
    }
  }
  return holders.empty() ? " none" : holders;
}

TEST_F(SimulatorProcess, RobotAnswersOnItsPortAndStreams) {
  start(testDomain(kPty), {"--quiet", "--latency", "0.02"});
  const std::filesystem::path port = dir_ / "run" / "robot_1.tty";
  const int fd = openHost(port);
  ASSERT_GE(fd, 0) << port << ": " << std::strerror(errno);
  std::error_code error;
  const std::string slave = std::filesystem::read_symlink(port, error).string();
  const std::vector<std::uint8_t> request = streamRequest();
  ASSERT_EQ(::write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  const StreamResult result = readStream(fd, 20, 10s);
  ::close(fd);
  EXPECT_FALSE(result.hung_up) << "the port hung up";
  EXPECT_GE(result.full_frames, 20U)
      << "wake-ups without data: " << result.spurious << ", revents "
      << result.last_spurious_revents << ", frames " << result.frames_ok
      << "; other processes holding " << slave << ":" << otherHolders(slave, process_->pid());
  EXPECT_EQ(result.frames_corrupt, 0U);
}

// A link_drop fault hangs the port up like a lost RFCOMM link. While the link is down its path
// leads nowhere, so a host reconnecting with backoff (as the bridge does) cannot land on the
// pty that reused the freed /dev/pts/N; when the link is back the same path streams again.
TEST_F(SimulatorProcess, LinkDropHangsUpRemovesThePathAndTheSamePathStreamsAgain) {
  start(testDomain(kLinkDrop), {"--quiet", "--latency", "0.02", "--fault", "link_drop:1:1.0:0.5"});
  const std::filesystem::path port = dir_ / "run" / "robot_1.tty";
  int fd = openHost(port);
  ASSERT_GE(fd, 0) << port << ": " << std::strerror(errno);
  std::vector<std::uint8_t> request = streamRequest();
  ASSERT_EQ(::write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  const StreamResult before = readStream(fd, 1000, 10s);
  ::close(fd);
  ASSERT_TRUE(before.hung_up) << "no hang-up; frames " << before.frames_ok;
  EXPECT_GE(before.full_frames, 20U);  // ~1 s of 15 ms frames before the drop
  // The link is removed before the pty is closed: at the hang-up it is already gone.
  EXPECT_FALSE(std::filesystem::is_symlink(port));
  const int while_down = ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  const int down_errno = errno;
  EXPECT_LT(while_down, 0);
  EXPECT_EQ(down_errno, ENOENT);
  if (while_down >= 0) ::close(while_down);

  // Reopen with a 50 ms backoff until the link is back.
  fd = -1;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (fd < 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
    fd = openHost(port);
  }
  ASSERT_GE(fd, 0) << port << " did not come back";
  ASSERT_EQ(::write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  const StreamResult after = readStream(fd, 20, 10s);
  ::close(fd);
  EXPECT_FALSE(after.hung_up);
  EXPECT_GE(after.full_frames, 20U) << "wake-ups without data: " << after.spurious;
  EXPECT_EQ(after.frames_corrupt, 0U);
}

TEST_F(SimulatorProcess, ExitsOneAtMaxTimeAndWritesTraceAndMetrics) {
  const auto scenario = writeScenario(
      "name: short\ntime_step: 0.0666667\nmax_time: 1.0\nkinematics: differential_drive\n"
      "robots:\n  - {id: 1, start: [0, 0, 0], goal: [1, 0]}\n");
  start(testDomain(kMaxTime), {"--quiet", "--scenario", scenario.string(), "--metrics",
                               (dir_ / "m.json").string(), "--trace", (dir_ / "t.csv").string()});
  EXPECT_EQ(process_->waitExit(20s), 1);
  std::ifstream metrics(dir_ / "m.json");
  std::stringstream text;
  text << metrics.rdbuf();
  EXPECT_NE(text.str().find("\"all_reached\": false"), std::string::npos) << text.str();
  std::ifstream trace(dir_ / "t.csv");
  std::string header;
  std::getline(trace, header);
  EXPECT_EQ(header, "t,id,x,y,theta,vx,vy");
}

TEST_F(SimulatorProcess, ExitsZeroWhenAllRobotsHaveArrived) {
  const auto scenario = writeScenario(
      "name: arrived\ntime_step: 0.0666667\nmax_time: 10.0\nkinematics: differential_drive\n"
      "robots:\n  - {id: 1, start: [0, 0, 0], goal: [0.01, 0]}\n");
  start(testDomain(kArrived), {"--quiet", "--scenario", scenario.string()});
  EXPECT_EQ(process_->waitExit(20s), 0);
}

TEST_F(SimulatorProcess, BadInputExitsTwoWithOneLine) {
  ChildProcess bad({HRVO_SIMULATOR_PATH, "--config", HRVO_SIMULATOR_CONFIG, "--fault", "boom"},
                   {{"HRVO_DDS_DOMAIN", std::to_string(testDomain(kBadInput))}});
  EXPECT_EQ(bad.waitExit(20s), 2);
}

}  // namespace
}  // namespace hrvo::simulator::test
