// SPDX-License-Identifier: Apache-2.0
#include "hrvo/dds/time.h"

#include <cstdint>

namespace hrvo::dds {

namespace {
constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;
}  // namespace

builtin_interfaces::msg::Time toStamp(WallTime time) {
  const std::int64_t ns = nanosSinceEpoch(time);
  // Floor division keeps nanosec in [0, 1e9) for times before the epoch as well.
  std::int64_t sec = ns / kNanosecondsPerSecond;
  std::int64_t rem = ns % kNanosecondsPerSecond;
  if (rem < 0) {
    rem += kNanosecondsPerSecond;
    --sec;
  }
  builtin_interfaces::msg::Time stamp;
  stamp.sec(static_cast<std::int32_t>(sec));
  stamp.nanosec(static_cast<std::uint32_t>(rem));
  return stamp;
}

WallTime fromStamp(const builtin_interfaces::msg::Time& stamp) {
  const std::int64_t ns = static_cast<std::int64_t>(stamp.sec()) * kNanosecondsPerSecond +
                          static_cast<std::int64_t>(stamp.nanosec());
  return WallTime(std::chrono::duration_cast<WallTime::duration>(std::chrono::nanoseconds(ns)));
}

builtin_interfaces::msg::Time nowStamp() { return toStamp(std::chrono::system_clock::now()); }

bool isValidStamp(const builtin_interfaces::msg::Time& stamp) {
  if (stamp.nanosec() >= static_cast<std::uint32_t>(kNanosecondsPerSecond)) {
    return false;
  }
  return stamp.sec() != 0 || stamp.nanosec() != 0;
}

}  // namespace hrvo::dds
