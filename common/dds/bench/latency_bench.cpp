// SPDX-License-Identifier: Apache-2.0
// dds_latency_bench: one-way latency between two processes on this host, for RobotState at
// 100 Hz and 1024x768 mono8 CameraFrames at 15 Hz, over shared memory (hrvo_shm_only) and over
// UDPv4 loopback (hrvo_udp_only), with the QoS profiles of config/dds/hrvo_qos.xml.
//
// The benchmark process is the subscriber; it starts itself again as the publisher
// (`--publisher <type> <profile> <domain> <rate_hz> <count>`). The publisher stamps
// capture_stamp with CLOCK_REALTIME just before write(); the subscriber takes CLOCK_REALTIME when
// its callback gets the deserialised sample. Both clocks are the same on one host, so the
// difference is the one-way latency, and each iteration's manual time is one sample's latency.
// Counters: p50_us, p99_us, max_us, lost (gaps in sequence_number). Targets: RobotState p99 < 1 ms,
// CameraFrame p99 < 10 ms.
//
// Environment: HRVO_DDS_BENCH_DOMAIN (default 200), HRVO_DDS_BENCH_SECONDS scales the run
// (default 10 s of RobotState, 20 s of frames per transport), HRVO_DDS_PROFILES_FILE replaces
// the profiles file (to compare QoS variants; profile names must stay), HRVO_DDS_BENCH_FRAME_WIDTH
// sets the frames' width (height 3/4 of it; default 1024, the lab's HD camera 2048),
// HRVO_DDS_BENCH_SECURITY_DIR
// turns DDS Security on with the identities of a deploy/security/hrvo-security directory (the
// publisher is localization for RobotState and simulator for CameraFrame, the subscriber monitor;
// make it with `hrvo-security init DIR --robots 1 --monitor`).

#include <benchmark/benchmark.h>
// NOLINTNEXTLINE(modernize-deprecated-headers): POSIX declares kill() here, not in <csignal>.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "hrvo/dds/dds.h"

// NOLINTNEXTLINE(readability-redundant-declaration): POSIX says to declare it; glibc may not.
extern char** environ;

namespace {

using namespace std::chrono_literals;
namespace msg = hrvo_msgs::msg;
using hrvo::dds::Participant;
using hrvo::dds::ParticipantConfig;

constexpr int kWarmupSamples = 20;  // discovery and first-allocation outliers, not measured

std::atomic<bool> g_stop{false};

extern "C" void onTerminate(int /*signal*/) { g_stop = true; }

int benchDomain() {
  const char* text = std::getenv("HRVO_DDS_BENCH_DOMAIN");
  return text != nullptr ? std::atoi(text) : 200;
}

std::filesystem::path profilesFile() {
  const char* text = std::getenv("HRVO_DDS_PROFILES_FILE");
  return text != nullptr ? std::filesystem::path(text) : std::filesystem::path(HRVO_DDS_QOS_FILE);
}

/// The participant of one side; secured when HRVO_DDS_BENCH_SECURITY_DIR names a lab directory.
ParticipantConfig benchConfig(const std::string& profile, int domain, const char* identity) {
  ParticipantConfig config{profilesFile(), profile, domain};
  if (const char* dir = std::getenv("HRVO_DDS_BENCH_SECURITY_DIR")) {
    config.security = hrvo::dds::SecurityConfig{true, dir, identity};
  }
  return config;
}

template <typename T>
const char* publisherIdentity() {
  return std::is_same_v<T, msg::CameraFrame> ? "simulator" : "localization";
}

double benchSeconds(double fallback) {
  const char* text = std::getenv("HRVO_DDS_BENCH_SECONDS");
  return text != nullptr ? std::atof(text) : fallback;
}

/// The <type> argument of --publisher.
template <typename T>
constexpr std::string_view publisherTypeArg();
template <>
constexpr std::string_view publisherTypeArg<msg::RobotState>() {
  return "robot_state";
}
template <>
constexpr std::string_view publisherTypeArg<msg::CameraFrame>() {
  return "camera_frame";
}

template <typename T>
T makeSample();

template <>
msg::RobotState makeSample() {
  msg::RobotState state;
  state.robot_id(1);
  state.x(1.0);
  state.y(2.0);
  state.radius(0.17);
  state.cooperative(true);
  return state;
}

template <>
msg::CameraFrame makeSample() {
  const char* width_text = std::getenv("HRVO_DDS_BENCH_FRAME_WIDTH");
  const int width = std::clamp(width_text != nullptr ? std::atoi(width_text) : 1024, 64, 4096);
  const int height = width * 3 / 4;
  msg::CameraFrame frame;
  frame.camera_id(0);
  frame.width(static_cast<std::uint32_t>(width));
  frame.height(static_cast<std::uint32_t>(height));
  frame.step(static_cast<std::uint32_t>(width));
  frame.encoding("mono8");
  frame.data().assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0x5a);
  return frame;
}

/// Publisher role, in the child process.
template <typename T>
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): profile, domain, rate, count: named.
int publish(const std::string& profile, int domain, double rate_hz, long count) {
  signal(SIGTERM, onTerminate);
  ParticipantConfig config = benchConfig(profile, domain, publisherIdentity<T>());
  if constexpr (std::is_same_v<T, msg::CameraFrame>) {
    config.largest_sample_bytes = makeSample<T>().data().size() + 4096;  // a camera's segment
  }
  Participant participant(config, "dds_latency_bench_pub");
  hrvo::dds::Writer<T> writer(participant);
  if (!writer.waitForMatch(1, 30s)) {
    std::fprintf(stderr, "dds_latency_bench: no subscriber matched\n");
    return 1;
  }
  T sample = makeSample<T>();
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  auto next = std::chrono::steady_clock::now();
  for (long i = 0; i < count && !g_stop; ++i) {
    sample.sequence_number(static_cast<std::uint32_t>(i));
    sample.capture_stamp(hrvo::dds::nowStamp());
    writer.write(sample);
    next += period;
    std::this_thread::sleep_until(next);
  }
  return 0;
}

/// The publisher child: this executable again, with --publisher.
class PublisherProcess {
 public:
  explicit PublisherProcess(std::vector<std::string> args) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (auto& arg : args) {
      argv.push_back(arg.data());
    }
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) {
      pid_ = -1;
    }
  }
  ~PublisherProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);  // ends its loop; it then leaves DDS cleanly (no /dev/shm leftovers)
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  PublisherProcess(const PublisherProcess&) = delete;
  PublisherProcess& operator=(const PublisherProcess&) = delete;
  [[nodiscard]] bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const auto index =
      static_cast<std::size_t>(std::lround(p * static_cast<double>(values.size() - 1)));
  return values[std::min(index, values.size() - 1)];
}

/// Subscriber role: the benchmark itself.
template <typename T>
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): rate, then sample count.
void latency(benchmark::State& state, const char* label, const std::string& profile, double rate_hz,
             long samples) {
  const int domain = benchDomain();
  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<double> latencies;  // [s]
  long seen = 0;
  std::optional<std::uint32_t> last_sequence;
  long lost = 0;  // gaps in sequence_number after the warm-up
  {
    Participant participant(benchConfig(profile, domain, "monitor"), "dds_latency_bench_sub");
    hrvo::dds::Reader<T> reader(participant, [&](const T& sample, const hrvo::dds::SampleInfo&) {
      const auto now = std::chrono::system_clock::now();
      const double one_way =
          std::chrono::duration<double>(now - hrvo::dds::fromStamp(sample.capture_stamp())).count();
      const std::lock_guard lock(mutex);
      if (++seen > kWarmupSamples) {
        latencies.push_back(one_way);
        if (last_sequence && sample.sequence_number() > *last_sequence + 1) {
          lost += static_cast<long>(sample.sequence_number() - *last_sequence - 1);
        }
      }
      last_sequence = sample.sequence_number();
      arrived.notify_all();
    });
    const long count =
        samples + kWarmupSamples + 50;  // spare samples: the child is stopped at the end
    PublisherProcess publisher({"dds_latency_bench", "--publisher",
                                std::string(publisherTypeArg<T>()), profile, std::to_string(domain),
                                std::to_string(rate_hz), std::to_string(count)});
    if (!publisher.started()) {
      state.SkipWithError("cannot start the publisher process");
      return;
    }
    std::vector<double> measured;
    measured.reserve(static_cast<std::size_t>(samples));
    for (auto _ : state) {
      std::unique_lock lock(mutex);
      if (!arrived.wait_for(lock, 30s, [&] { return !latencies.empty(); })) {
        state.SkipWithError("no sample within 30 s");
        break;
      }
      const double one_way = latencies.front();
      latencies.pop_front();
      measured.push_back(one_way);
      state.SetIterationTime(one_way);
    }
    if (measured.empty()) {
      return;
    }
    const double p50 = percentile(measured, 0.5) * 1e6;
    const double p99 = percentile(measured, 0.99) * 1e6;
    const double max = percentile(measured, 1.0) * 1e6;
    state.counters["p50_us"] = p50;
    state.counters["p99_us"] = p99;
    state.counters["max_us"] = max;
    long lost_now = 0;
    {
      const std::lock_guard lock(mutex);
      lost_now = lost;
    }
    state.counters["lost"] = static_cast<double>(lost_now);
    std::printf("%-28s median %8.1f us  p99 %8.1f us  max %8.1f us  (%zu samples, %ld lost)\n",
                label, p50, p99, max, measured.size(), lost_now);
    std::fflush(stdout);
  }
}

int publisherMain(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(
        stderr,
        "usage: dds_latency_bench --publisher <type> <profile> <domain> <rate_hz> <count>\n");
    return 1;
  }
  const std::string type = argv[2];
  const std::string profile = argv[3];
  const int domain = std::atoi(argv[4]);
  const double rate = std::atof(argv[5]);
  const long count = std::atol(argv[6]);
  try {
    if (type == "robot_state") {
      return publish<msg::RobotState>(profile, domain, rate, count);
    }
    if (type == "camera_frame") {
      return publish<msg::CameraFrame>(profile, domain, rate, count);
    }
  } catch (const hrvo::dds::DdsError& error) {
    std::fprintf(stderr, "dds_latency_bench: %s\n", error.what());
    return 1;
  }
  std::fprintf(stderr, "dds_latency_bench: unknown type %s\n", type.c_str());
  return 1;
}

void registerCase(const char* name,
                  void (*fn)(benchmark::State&, const char*, const std::string&, double, long),
                  const std::string& profile, double rate_hz, double seconds) {
  const long samples = static_cast<long>(rate_hz * seconds);
  benchmark::RegisterBenchmark(name, fn, name, profile, rate_hz, samples)
      ->Iterations(samples)
      ->UseManualTime()
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--publisher") {
    return publisherMain(argc, argv);
  }
  const std::string shm(hrvo::dds::kShmOnlyParticipantProfile);
  const std::string udp(hrvo::dds::kUdpOnlyParticipantProfile);
  const double state_seconds = benchSeconds(10.0);
  const double frame_seconds = 2.0 * benchSeconds(10.0);
  registerCase("RobotState/100Hz/shm", latency<msg::RobotState>, shm, 100.0, state_seconds);
  registerCase("RobotState/100Hz/udp", latency<msg::RobotState>, udp, 100.0, state_seconds);
  registerCase("CameraFrame/15Hz/shm", latency<msg::CameraFrame>, shm, 15.0, frame_seconds);
  registerCase("CameraFrame/15Hz/udp", latency<msg::CameraFrame>, udp, 15.0, frame_seconds);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
