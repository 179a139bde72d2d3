// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace hrvo::log {

/// Lets an event of each key through at most once per period and counts the ones it holds back,
/// so that the next one out can say how many were not. Pure: the caller gives the time. Not
/// thread-safe (Logger locks around it).
class RateLimiter {
 public:
  using Clock = std::chrono::steady_clock;

  /// Keys tracked one by one; events of further keys share one more slot, so that keys made from
  /// data cannot grow the table without bound.
  static constexpr std::size_t kMaxKeys = 256;

  /// Whether an event of `key` at `now` goes out: nullopt if one went out less than `period`
  /// before (this one is counted), otherwise the number of `key`'s events held back since the
  /// last that went out.
  std::optional<std::uint64_t> admit(std::string_view key, Clock::duration period,
                                     Clock::time_point now);

 private:
  struct Slot {
    Clock::time_point last_out;
    std::uint64_t held_back = 0;
  };
  std::map<std::string, Slot, std::less<>> slots_;
};

}  // namespace hrvo::log
