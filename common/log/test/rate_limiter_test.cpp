// SPDX-License-Identifier: Apache-2.0
#include "hrvo/log/rate_limiter.h"

#include <gtest/gtest.h>

namespace hrvo::log {
namespace {

using namespace std::chrono_literals;
using Time = RateLimiter::Clock::time_point;

TEST(RateLimiter, TheFirstGoesOutThenOncePerPeriodWithTheCountHeldBack) {
  RateLimiter limiter;
  const Time t0{1h};
  EXPECT_EQ(limiter.admit("a", 1s, t0), 0U);
  EXPECT_EQ(limiter.admit("a", 1s, t0), std::nullopt);
  EXPECT_EQ(limiter.admit("a", 1s, t0 + 999ms), std::nullopt);
  EXPECT_EQ(limiter.admit("a", 1s, t0 + 1s), 2U);
  EXPECT_EQ(limiter.admit("a", 1s, t0 + 2s), 0U);
}

TEST(RateLimiter, EachKeyHasItsOwnPeriod) {
  RateLimiter limiter;
  const Time t0{1h};
  EXPECT_EQ(limiter.admit("fast", 100ms, t0), 0U);
  EXPECT_EQ(limiter.admit("slow", 10s, t0), 0U);
  EXPECT_EQ(limiter.admit("fast", 100ms, t0 + 100ms), 0U);
  EXPECT_EQ(limiter.admit("slow", 10s, t0 + 100ms), std::nullopt);
}

TEST(RateLimiter, KeysBeyondTheTableShareOneSlot) {
  RateLimiter limiter;
  const Time t0{1h};
  for (std::size_t i = 0; i < RateLimiter::kMaxKeys; ++i) {
    ASSERT_EQ(limiter.admit("key " + std::to_string(i), 1s, t0), 0U);
  }
  EXPECT_EQ(limiter.admit("one more", 1s, t0), 0U);
  EXPECT_EQ(limiter.admit("and another", 1s, t0), std::nullopt);  // the shared slot is busy
  EXPECT_EQ(limiter.admit("key 7", 1s, t0), std::nullopt);        // tracked keys keep theirs
  EXPECT_EQ(limiter.admit("yet another", 1s, t0 + 1s), 1U);
}

}  // namespace
}  // namespace hrvo::log
