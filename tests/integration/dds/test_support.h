// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "child_process.h"
#include "hrvo/dds/dds.h"

namespace hrvo::dds::test {

/// Domain offsets of the integration tests: every test has its own domain, so `ctest -j` can run
/// them in parallel. The base is HRVO_DDS_TEST_DOMAIN_BASE (default 100) so that two checkouts on
/// one host can keep apart; offsets 0..13 are the round trips (two per type).
enum DomainOffset : int {
  kRoundTripFirst = 0,
  kLateJoiner = 14,
  kWheelCommandKill = 15,
  kOwnership = 16,
  kDiscoveryServer = 17,
  kUnicastPeers = 18,
  kRobotStateKill = 19,
  kDiscoveryServerProfile = 20,
  kDomainOffsetCount = 21,
};

inline int testDomain(int offset) {
  int base = 100;
  if (const char* text = std::getenv("HRVO_DDS_TEST_DOMAIN_BASE")) {
    base = std::atoi(text);
  }
  return base + offset;
}

inline ParticipantConfig testConfig(int domain,
                                    std::string profile = std::string(kDefaultParticipantProfile)) {
  return ParticipantConfig{HRVO_DDS_QOS_FILE, std::move(profile), domain};
}

/// A participant that writes width x height mono8 CameraFrames, its shared-memory segment sized
/// for them as the simulator's is.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a domain id, then width x height.
inline ParticipantConfig cameraConfig(int domain, std::uint64_t width = 1024,
                                      std::uint64_t height = 768) {
  ParticipantConfig config = testConfig(domain);
  config.largest_sample_bytes = width * height + 4096;
  return config;
}

/// Starts dds_probe on `domain` with the given participant profile; `env` adds variables (and
/// may replace HRVO_DDS_PROFILES_FILE).
inline std::unique_ptr<ChildProcess> startProbe(
    int domain, std::vector<std::string> args,
    const std::string& profile = std::string(kDefaultParticipantProfile),
    std::map<std::string, std::string> env = {}) {
  std::vector<std::string> argv;
  argv.reserve(args.size() + 1);
  argv.emplace_back(DDS_PROBE_PATH);
  for (auto& arg : args) {
    argv.push_back(std::move(arg));
  }
  env.try_emplace("HRVO_DDS_PROFILES_FILE", HRVO_DDS_QOS_FILE);
  env["HRVO_DDS_DOMAIN"] = std::to_string(domain);
  env["HRVO_DDS_PROFILE"] = profile;
  return std::make_unique<ChildProcess>(std::move(argv), env);
}

/// Removes the shared-memory files that a SIGKILLed Fast DDS process leaves in /dev/shm (only
/// those no live process holds).
inline void cleanSharedMemory() {
  ChildProcess clean({HRVO_FASTDDS_TOOL, "shm", "clean"}, {});
  clean.waitExit(std::chrono::seconds(20));
}

/// Everything a Reader received, with the steady-clock arrival time, and a bounded wait.
template <typename T>
class Collector {
 public:
  struct Entry {
    T sample;
    SampleInfo info;
    std::chrono::steady_clock::time_point arrival;
  };

  typename Reader<T>::DataCallback callback() {
    return [this](const T& sample, const SampleInfo& info) {
      {
        const std::lock_guard lock(mutex_);
        entries_.push_back(Entry{sample, info, std::chrono::steady_clock::now()});
      }
      changed_.notify_all();
    };
  }

  /// Waits until `done(entries)` holds or the timeout expires; returns whether it held.
  bool waitUntil(const std::function<bool(const std::vector<Entry>&)>& done,
                 std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(entries_); });
  }

  std::vector<Entry> entries() const {
    const std::lock_guard lock(mutex_);
    return entries_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Entry> entries_;
};

/// A moment that some callback marks once, with a bounded wait.
class Moment {
 public:
  void mark() {
    {
      const std::lock_guard lock(mutex_);
      if (!time_) {
        time_ = std::chrono::steady_clock::now();
      }
    }
    changed_.notify_all();
  }
  std::optional<std::chrono::steady_clock::time_point> wait(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return time_.has_value(); });
    return time_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::chrono::steady_clock::time_point> time_;
};

inline double millisecondsBetween(std::chrono::steady_clock::time_point from,
                                  std::chrono::steady_clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

}  // namespace hrvo::dds::test
