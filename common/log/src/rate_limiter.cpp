// SPDX-License-Identifier: Apache-2.0
#include "hrvo/log/rate_limiter.h"

namespace hrvo::log {
namespace {

/// The slot of every key beyond kMaxKeys (no key a caller gives is empty in practice; if one is,
/// it shares this slot, which is harmless).
constexpr std::string_view kOverflowKey;

}  // namespace

std::optional<std::uint64_t> RateLimiter::admit(std::string_view key, Clock::duration period,
                                                Clock::time_point now) {
  auto slot = slots_.find(key);
  if (slot == slots_.end()) {
    if (slots_.size() >= kMaxKeys) {
      key = kOverflowKey;
      slot = slots_.find(key);
    }
    if (slot == slots_.end()) {
      slots_.emplace(std::string(key), Slot{now, 0});
      return 0;
    }
  }
  if (now - slot->second.last_out < period) {
    ++slot->second.held_back;
    return std::nullopt;
  }
  const std::uint64_t held_back = slot->second.held_back;
  slot->second = Slot{now, 0};
  return held_back;
}

}  // namespace hrvo::log
