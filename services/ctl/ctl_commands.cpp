// SPDX-License-Identifier: Apache-2.0
#include "ctl_commands.h"

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <ostream>
#include <string_view>
#include <thread>

#include "ctl_json.h"
#include "hrvo/dds/dds.h"
#include "lab_status.h"

namespace hrvo::ctl {

std::atomic<bool> g_interrupted{false};

namespace {

namespace msg = hrvo_msgs::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Ctrl-C is noticed within this (the waits below are on DDS events, sliced to look at it).
constexpr milliseconds kInterruptSlice{100};

std::string domainText(const dds::Participant& participant) {
  return "domain " + std::to_string(participant.domainId()) +
         (participant.secure() ? " (secured)" : " (open)");
}

std::string seconds(milliseconds duration) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", static_cast<double>(duration.count()) / 1000.0);
  return text;
}

std::string nobodyLine(const dds::Participant& participant, std::string_view what,
                       milliseconds timeout) {
  return "hrvo-ctl: no " + std::string(what) + " on " + domainText(participant) + " within " +
         seconds(timeout) + ": is the lab running, on this domain, with this profile and security?";
}

// Waits for a first matched reader, then for more until none is new for discovery_settle.
template <typename T>
bool awaitReaders(dds::Writer<T>& writer, const Timing& timing) {
  const Clock::time_point deadline = Clock::now() + timing.timeout;
  if (!writer.waitForMatch(1, timing.timeout)) return false;
  for (;;) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left <= milliseconds::zero()) return true;
    if (!writer.waitForMatch(writer.matchedCount() + 1, std::min(left, timing.discovery_settle))) {
      return true;
    }
  }
}

template <typename T>
int writeOnce(dds::Participant& participant, dds::Writer<T>& writer, const T& sample,
              const std::string& done, const Timing& timing, std::ostream& out,
              std::ostream& err) {
  if (!awaitReaders(writer, timing)) {
    err << nobodyLine(participant, "reader of " + writer.topic(), timing.timeout) << '\n';
    return 1;
  }
  if (!writer.write(sample)) {
    err << "hrvo-ctl: DDS refused the sample on " << writer.topic() << '\n';
    return 1;
  }
  const int readers = writer.matchedCount();
  if (!writer.waitForAcknowledgments(timing.timeout)) {
    err << "hrvo-ctl: " << done << " written, but not every one of the " << readers
        << " readers of " << writer.topic() << " acknowledged it within the timeout\n";
    return 1;
  }
  out << "hrvo-ctl: " << done << ": acknowledged by " << readers << " reader(s) on "
      << domainText(participant) << '\n';
  return 0;
}

// Waits until `done` or an interrupt, at most `timeout`; returns whether `done` held.
bool waitUntil(std::mutex& mutex, std::condition_variable& changed, milliseconds timeout,
               const std::function<bool()>& done) {
  const Clock::time_point deadline = Clock::now() + timeout;
  std::unique_lock lock(mutex);
  while (!done()) {
    if (g_interrupted || Clock::now() >= deadline) return false;
    changed.wait_for(lock, std::min<Clock::duration>(kInterruptSlice, deadline - Clock::now()));
  }
  return true;
}

// One echo subscription: prints each sample as a JSON line, counts them.
struct Echo {
  std::mutex mutex;
  std::condition_variable changed;
  long printed = 0;
  std::optional<long> limit;  // no more lines than asked for
  std::ostream* out = nullptr;

  template <typename T>
  auto callback() {
    return [this](const T& sample, const dds::SampleInfo&) {
      const std::string line = jsonLine(toJson(sample));
      {
        const std::lock_guard lock(mutex);
        if (limit && printed >= *limit) return;
        *out << line << '\n';
        out->flush();
        ++printed;
      }
      changed.notify_all();
    };
  }
};

template <typename T>
int echo(dds::Participant& participant, std::optional<long> count, const Timing& timing,
         // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): stdout, then stderr.
         std::ostream& out, std::ostream& err, dds::ReaderOptions options) {
  Echo state;
  state.out = &out;
  state.limit = count;
  const dds::Reader<T> reader(participant, state.callback<T>(), {}, std::move(options));
  const std::string_view topic = dds::TopicTraits<T>::kTopic;
  if (!waitUntil(state.mutex, state.changed, timing.timeout, [&] { return state.printed > 0; })) {
    if (g_interrupted) return 0;
    err << nobodyLine(participant, "sample of " + std::string(topic), timing.timeout) << '\n';
    return 1;
  }
  const auto enough = [&] { return count && state.printed >= *count; };
  while (!g_interrupted && !waitUntil(state.mutex, state.changed, milliseconds(1000), enough)) {
  }
  return 0;
}

using EchoFunction = int (*)(dds::Participant&, std::optional<long>, const Timing&,
                             std::ostream&, std::ostream&, dds::ReaderOptions);

// A topic `echo` knows: its short name, its DDS name, how it is printed, and whether it is
// written in each robot's own partition when secured.
struct EchoableTopic {
  std::string_view name;
  std::string_view dds_name;
  EchoFunction echo;
  bool robot_partitions = false;
};

template <typename T>
constexpr EchoableTopic echoable(std::string_view name, bool robot_partitions = false) {
  return {name, dds::TopicTraits<T>::kTopic, &echo<T>, robot_partitions};
}

constexpr std::array kEchoTopics = {
    echoable<msg::RobotState>("robot_state"),
    echoable<msg::WheelCommand>("wheel_command", true),
    echoable<msg::Goal>("goal"),
    echoable<msg::EmergencyStop>("emergency_stop"),
    echoable<msg::RobotTelemetry>("robot_telemetry"),
    echoable<msg::Health>("health"),
    echoable<msg::CameraFrame>("camera_frame"),
};

// The entry `topic` names by its short or its DDS name; nullptr if none.
const EchoableTopic* findEchoTopic(std::string_view topic) {
  for (const EchoableTopic& entry : kEchoTopics) {
    if (topic == entry.name || topic == entry.dds_name) return &entry;
  }
  return nullptr;
}

}  // namespace

int emergencyStop(dds::Participant& participant, bool engaged, const std::string& reason,
                  const Timing& timing, std::ostream& out, std::ostream& err) {
  dds::Writer<msg::EmergencyStop> writer(participant);
  msg::EmergencyStop sample;
  sample.engaged(engaged);
  sample.reason(reason);
  sample.stamp(dds::nowStamp());
  return writeOnce(participant, writer, sample,
                   engaged ? "emergency stop engaged" : "emergency stop released", timing, out, err);
}

int sendGoal(dds::Participant& participant, const msg::Goal& goal, const Timing& timing,
             std::ostream& out, std::ostream& err) {
  dds::Writer<msg::Goal> writer(participant);
  char done[160];
  std::snprintf(done, sizeof done, "goal (%.3f, %.3f) at %.3f m/s for robot %d", goal.x(),
                goal.y(), goal.preferred_speed(), goal.robot_id());
  return writeOnce(participant, writer, goal, done, timing, out, err);
}

int showStatus(dds::Participant& participant, milliseconds listen, bool watch,
               const Timing& timing, std::ostream& out, std::ostream& err) {
  std::mutex mutex;
  std::condition_variable changed;
  LabStatus status;
  const auto keep = [&](const auto& sample, const dds::SampleInfo&) {
    {
      const std::lock_guard lock(mutex);
      status.add(sample, std::chrono::system_clock::now());
    }
    changed.notify_all();
  };
  const dds::Reader<msg::RobotState> states(participant, keep);
  const dds::Reader<msg::RobotTelemetry> telemetry(participant, keep);
  const dds::Reader<msg::Health> health(participant, keep);
  if (!waitUntil(mutex, changed, timing.timeout, [&] { return !status.empty(); })) {
    if (g_interrupted) return 0;
    err << nobodyLine(participant, "RobotState, RobotTelemetry or Health", timing.timeout) << '\n';
    return 1;
  }
  // The rest of the listening window: every service publishes Health about once a second.
  waitUntil(mutex, changed, listen, [] { return false; });
  do {
    {
      const std::lock_guard lock(mutex);
      out << formatStatus(status, std::chrono::system_clock::now());
    }
    out.flush();
    if (watch) {
      out << '\n';
      waitUntil(mutex, changed, milliseconds(1000), [] { return false; });
    }
  } while (watch && !g_interrupted);
  return 0;
}

std::vector<std::string> echoTopics() {
  std::vector<std::string> names;
  names.reserve(kEchoTopics.size());
  for (const EchoableTopic& entry : kEchoTopics) names.emplace_back(entry.name);
  return names;
}

bool isEchoTopic(const std::string& topic) { return findEchoTopic(topic) != nullptr; }

int echoTopic(dds::Participant& participant, const std::string& topic, std::optional<long> count,
              const Timing& timing, std::ostream& out, std::ostream& err) {
  if (const EchoableTopic* entry = findEchoTopic(topic)) {
    dds::ReaderOptions options;
    // Secured, each robot's commands are in its own partition.
    if (entry->robot_partitions && participant.secure()) {
      options.partitions = {std::string(dds::kAllRobotsPartition)};
    }
    return entry->echo(participant, count, timing, out, err, std::move(options));
  }
  std::string known;
  for (const std::string& name : echoTopics()) known += (known.empty() ? "" : ", ") + name;
  err << "hrvo-ctl: echo: unknown topic '" << topic << "' (known: " << known << ")\n";
  return 2;
}

}  // namespace hrvo::ctl
