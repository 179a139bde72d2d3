// SPDX-License-Identifier: Apache-2.0
#pragma once

// Every service's log: one line per event on stderr (systemd's journal takes a line as an event),
//
//   2025-03-01T12:00:00.250Z hrvo-bridge [warn] robot 2: link lost
//
// the time in UTC to the millisecond, the service, the level and the message. What a program
// produces (hrvo-sim's metrics, the calibration report, the simulator's port list) stays on
// stdout; a start-up failure stays one plain line "<program>: <what>" before the exit.

#include <array>
#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace hrvo::log {

enum class Level { kTrace, kDebug, kInfo, kWarn, kError, kOff };

/// The names of the levels, in the order of Level: what --log-level takes and the lines show.
inline constexpr std::array<std::string_view, 6> kLevelNames = {"trace", "debug", "info",
                                                                "warn",  "error", "off"};

/// The level called `name` (one of kLevelNames), if any.
std::optional<Level> parseLevel(std::string_view name);
std::string_view levelName(Level level);

/// The clocks a logger reads: the wall clock for the time on a line, the steady clock for rate
/// limits. Tests give their own.
struct Clocks {
  std::function<std::chrono::system_clock::time_point()> wall = [] {
    return std::chrono::system_clock::now();
  };
  std::function<std::chrono::steady_clock::time_point()> steady = [] {
    return std::chrono::steady_clock::now();
  };
};

/// One service's log (the format above; line breaks in a message shown as spaces). Events below
/// the level are dropped. Thread-safe.
class Logger {
 public:
  /// Lines go to `out` (which must outlive the logger), or to stderr if it is null.
  Logger(std::string service, Level level, std::ostream* out = nullptr, Clocks clocks = {});
  ~Logger();
  Logger(const Logger&) = delete;
  Logger& operator=(const Logger&) = delete;

  void setLevel(Level level);
  [[nodiscard]] Level level() const;
  [[nodiscard]] bool enabled(Level level) const;

  void log(Level level, std::string_view message);
  /// Like log(), but at most one line of `key` per `period`; the next line of `key` that goes out
  /// ends with " (N more suppressed)" when N were held back. `key` names a kind of event: a
  /// constant, or one of a bounded set (a configured robot), never a value off the wire.
  void logLimited(Level level, std::string_view key, std::chrono::steady_clock::duration period,
                  std::string_view message);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The process's logger, on stderr: service "hrvo" at level info until configure().
Logger& processLogger();

/// Names the process's service (its program name, e.g. "hrvo-bridge") and sets its level. Call
/// in main, before any thread logs.
void configure(std::string service, Level level);

inline void log(Level level, std::string_view message) { processLogger().log(level, message); }
inline void trace(std::string_view message) { log(Level::kTrace, message); }
inline void debug(std::string_view message) { log(Level::kDebug, message); }
inline void info(std::string_view message) { log(Level::kInfo, message); }
inline void warn(std::string_view message) { log(Level::kWarn, message); }
inline void error(std::string_view message) { log(Level::kError, message); }
inline void logLimited(Level level, std::string_view key,
                       std::chrono::steady_clock::duration period, std::string_view message) {
  processLogger().logLimited(level, key, period, message);
}

}  // namespace hrvo::log
