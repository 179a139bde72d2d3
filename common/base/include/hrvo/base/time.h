// SPDX-License-Identifier: Apache-2.0
#pragma once

// The one time type of the services' cores. A point in time is a WallTime: nanoseconds of
// CLOCK_REALTIME since the Unix epoch, exactly what a DDS stamp carries, so a stamp goes in and
// comes back out without rounding and "unset" is std::nullopt rather than 0. Spans of time enter
// the planning and filtering mathematics as double seconds (beside metres and m/s), made with
// seconds(); the batch simulator runs the same cores on a virtual WallTime clock.
//
// Local deadlines that must not jump with the wall clock (the bridge's command timeout, a
// service's own periods) are SteadyTime: they never leave their process.

#include <chrono>
#include <cmath>
#include <cstdint>

namespace hrvo {

using WallClock = std::chrono::system_clock;
using Duration = std::chrono::nanoseconds;
using WallTime = std::chrono::time_point<WallClock, Duration>;
using SteadyClock = std::chrono::steady_clock;
using SteadyTime = SteadyClock::time_point;

/// [s] A span of time as the mathematics uses it.
constexpr double seconds(Duration span) { return std::chrono::duration<double>(span).count(); }

/// A span of `s` seconds, rounded to the nanosecond. `s` must be finite.
inline Duration fromSeconds(double s) {
  return Duration(static_cast<Duration::rep>(std::llround(s * 1e9)));
}

/// The time `s` seconds after the Unix epoch (virtual clocks, tests, seconds read from a log).
inline WallTime wallTimeAt(double s) { return WallTime(fromSeconds(s)); }

/// [ns] since the Unix epoch: the integer the lab's CSV logs carry (0 there: unset).
constexpr std::int64_t nanosSinceEpoch(WallTime time) { return time.time_since_epoch().count(); }

/// The wall clock now, in nanoseconds.
inline WallTime wallNow() { return std::chrono::time_point_cast<Duration>(WallClock::now()); }

}  // namespace hrvo
