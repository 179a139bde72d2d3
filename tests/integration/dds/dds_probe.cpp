// SPDX-License-Identifier: Apache-2.0
// dds_probe: the second process of the DDS integration tests. Publishes or checks the
// deterministic samples of probe_samples.h on one topic type. The participant comes from the
// environment exactly as in a service: HRVO_DDS_PROFILES_FILE, HRVO_DDS_PROFILE, HRVO_DDS_DOMAIN.
//
//   dds_probe publish <type> [--count N] [--rate HZ] [--first I] [--wait-readers K]
//                            [--strength S] [--robot ID] [--marker M] [--hold]
//       Waits for K matched readers (default 1), writes samples first..first+N-1 at HZ
//       (N = 0: until killed), prints "DONE", then with --hold stays alive until killed.
//       wheel_command only: --robot sets robot_id, --marker sets left_speed, --strength the
//       ownership strength.
//   dds_probe expect <type> [--count N] [--timeout S]
//       Exits 0 once N distinct samples arrived that equal makeSample(index); 3 on a sample that
//       differs, 2 on timeout.
//   dds_probe state
//       Writes Goals (robot 1: three updates, robot 2: one) and an engaged EmergencyStop, prints
//       "READY" and stays alive: the writer side of the late-joiner test.
//
// SIGTERM or SIGINT ends publish and state cleanly; SIGKILL is the crash the tests simulate.
//
// Exit codes: 0 ok, 1 usage or start-up error, 2 timeout, 3 wrong sample.

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "hrvo/dds/dds.h"
#include "probe_samples.h"

namespace {

using namespace std::chrono_literals;
using hrvo::dds::Participant;
using hrvo::dds::Reader;
using hrvo::dds::SampleInfo;
using hrvo::dds::Writer;
namespace msg = hrvo_msgs::msg;
namespace probe = hrvo::dds::probe;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitTimeout = 2;
constexpr int kExitMismatch = 3;

struct Options {
  std::string mode;
  std::string type;
  long count = 10;
  double rate_hz = 20.0;
  long first = 0;
  int wait_readers = 1;
  std::optional<std::uint32_t> strength;
  std::optional<int> robot;
  std::optional<double> marker;
  bool hold = false;
  double timeout = 20.0;  // [s]
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "dds_probe: " << problem << "\n";
  std::exit(kExitUsage);
}

Options parseOptions(int argc, char** argv) {
  Options options;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage("missing mode (publish, expect, state)");
  }
  options.mode = args[0];
  std::size_t next = 1;
  if (options.mode != "state") {
    if (args.size() < 2) {
      usage("missing type");
    }
    options.type = args[1];
    next = 2;
  }
  for (std::size_t i = next; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--hold") {
      options.hold = true;
      continue;
    }
    if (i + 1 >= args.size()) {
      usage("missing value of " + flag);
    }
    const std::string& value = args[++i];
    try {
      if (flag == "--count") {
        options.count = std::stol(value);
      } else if (flag == "--rate") {
        options.rate_hz = std::stod(value);
      } else if (flag == "--first") {
        options.first = std::stol(value);
      } else if (flag == "--wait-readers") {
        options.wait_readers = std::stoi(value);
      } else if (flag == "--strength") {
        options.strength = static_cast<std::uint32_t>(std::stoul(value));
      } else if (flag == "--robot") {
        options.robot = std::stoi(value);
      } else if (flag == "--marker") {
        options.marker = std::stod(value);
      } else if (flag == "--timeout") {
        options.timeout = std::stod(value);
      } else {
        usage("unknown flag " + flag);
      }
    } catch (const std::logic_error&) {
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): once, on the way out.
      usage("bad value '" + value + "' of " + flag);
    }
  }
  return options;
}

/// Set by SIGTERM/SIGINT: the probe stops and leaves DDS cleanly (no /dev/shm leftovers).
volatile std::sig_atomic_t g_stop = 0;

extern "C" void onStopSignal(int /*signal*/) { g_stop = 1; }

void holdUntilStopped() {
  while (g_stop == 0) {
    pause();
  }
}

template <typename T>
int publish(Participant& participant, const Options& options) {
  hrvo::dds::WriterOptions writer_options;
  writer_options.ownership_strength = options.strength;
  Writer<T> writer(participant, {}, writer_options);
  if (options.wait_readers > 0 && !writer.waitForMatch(options.wait_readers, 20s)) {
    std::cerr << "dds_probe: no reader matched on " << writer.topic() << "\n";
    return kExitTimeout;
  }
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options.rate_hz));
  auto next = std::chrono::steady_clock::now();
  for (long i = options.first;
       g_stop == 0 && (options.count == 0 || i < options.first + options.count); ++i) {
    T sample = probe::makeSample<T>(static_cast<std::uint32_t>(i));
    if constexpr (std::is_same_v<T, msg::WheelCommand>) {
      if (options.robot) {
        sample.robot_id(*options.robot);
      }
      if (options.marker) {
        sample.left_speed(*options.marker);
      }
    }
    if (!writer.write(sample)) {
      std::cerr << "dds_probe: write " << i << " failed\n";
    }
    next += period;
    std::this_thread::sleep_until(next);  // the publishing rate, not synchronisation
  }
  std::cout << "DONE" << std::endl;
  if (options.hold) {
    holdUntilStopped();
  }
  return kExitOk;
}

template <typename T>
int expect(Participant& participant, const Options& options) {
  std::mutex mutex;
  std::condition_variable changed;
  std::set<std::uint32_t> good;
  bool mismatch = false;
  Reader<T> reader(participant, [&](const T& sample, const SampleInfo&) {
    const std::optional<std::uint32_t> index = probe::indexOf(sample);
    const bool equal = index && sample == probe::makeSample<T>(*index);
    const std::lock_guard lock(mutex);
    if (equal) {
      good.insert(*index);
    } else {
      mismatch = true;
    }
    changed.notify_all();
  });
  std::unique_lock lock(mutex);
  const bool done = changed.wait_for(lock, std::chrono::duration<double>(options.timeout), [&] {
    return mismatch || static_cast<long>(good.size()) >= options.count;
  });
  if (mismatch) {
    std::cerr << "dds_probe: a " << options.type << " sample differs from what was sent\n";
    return kExitMismatch;
  }
  if (!done) {
    std::cerr << "dds_probe: " << good.size() << " of " << options.count << " samples in time\n";
    return kExitTimeout;
  }
  return kExitOk;
}

int writeState(Participant& participant) {
  Writer<msg::Goal> goals(participant);
  Writer<msg::EmergencyStop> stops(participant);
  for (const double x : {1.0, 2.0, 3.0}) {
    msg::Goal goal;
    goal.robot_id(1);
    goal.x(x);
    goal.y(-x);
    goal.preferred_speed(0.2);
    goal.stamp(hrvo::dds::nowStamp());
    goals.write(goal);
  }
  msg::Goal other;
  other.robot_id(2);
  other.x(10.0);
  other.y(20.0);
  other.preferred_speed(0.4);
  other.stamp(hrvo::dds::nowStamp());
  goals.write(other);
  msg::EmergencyStop stop;
  stop.engaged(false);
  stop.reason("released");
  stop.stamp(hrvo::dds::nowStamp());
  stops.write(stop);
  stop.engaged(true);
  stop.reason("operator");
  stops.write(stop);
  std::cout << "READY" << std::endl;
  holdUntilStopped();
  return kExitOk;
}

template <typename T>
int run(Participant& participant, const Options& options) {
  if (options.mode == "publish") {
    return publish<T>(participant, options);
  }
  if (options.mode == "expect") {
    return expect<T>(participant, options);
  }
  usage("unknown mode " + options.mode);
}

template <typename T, typename... Rest>
int dispatch(Participant& participant, const Options& options) {
  if (options.type == probe::probeTypeName<T>()) {
    return run<T>(participant, options);
  }
  if constexpr (sizeof...(Rest) > 0) {
    return dispatch<Rest...>(participant, options);
  } else {
    usage("unknown type " + options.type);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGINT, onStopSignal);
  try {
    hrvo::dds::ParticipantConfig config;
    config.profiles_file = HRVO_DDS_QOS_FILE;
    config = hrvo::dds::applyEnvironment(config);
    Participant participant(config, "dds_probe");
    if (options.mode == "state") {
      return writeState(participant);
    }
    return dispatch<msg::RobotState, msg::WheelCommand, msg::Goal, msg::CameraFrame,
                    msg::RobotTelemetry, msg::Health, msg::EmergencyStop>(participant, options);
  } catch (const hrvo::dds::DdsError& error) {
    std::cerr << "dds_probe: " << error.what() << "\n";
    return kExitUsage;
  }
}
