// SPDX-License-Identifier: Apache-2.0
#include "hrvo/fuzz/fuzz_input.h"

#include <array>
#include <bit>
#include <limits>

namespace hrvo::fuzz {

std::uint8_t FuzzInput::byte() { return empty() ? 0 : data_[pos_++]; }

std::uint16_t FuzzInput::u16() {
  return static_cast<std::uint16_t>((static_cast<unsigned>(byte()) << 8U) | byte());
}

std::uint32_t FuzzInput::u32() { return (static_cast<std::uint32_t>(u16()) << 16U) | u16(); }

std::uint64_t FuzzInput::u64() { return (static_cast<std::uint64_t>(u32()) << 32U) | u32(); }

std::size_t FuzzInput::index(std::size_t n) {
  if (n == 0) return 0;
  return n <= 256 ? byte() % n : u32() % n;
}

double FuzzInput::uniform(double low, double high) {
  return low + (high - low) * (static_cast<double>(u16()) / 65535.0);
}

double FuzzInput::number(double low, double high) {
  using Limits = std::numeric_limits<double>;
  const std::uint8_t choice = byte();
  if (choice < 128) return uniform(low, high);
  const std::array<double, 16> hostile = {Limits::quiet_NaN(), Limits::infinity(),
                                          -Limits::infinity(), Limits::max(),
                                          Limits::lowest(),    1e300,
                                          -1e300,              Limits::min(),
                                          Limits::denorm_min(), -1.0,
                                          0.0,                 -0.0,
                                          -low,                1000.0 * high,
                                          -1000.0 * high,      1e9};
  if (choice < 240) return hostile[choice % hostile.size()];
  return std::bit_cast<double>(u64());
}

int FuzzInput::id(int low, int high) {
  using Limits = std::numeric_limits<int>;
  const std::uint8_t choice = byte();
  if (choice < 160) {
    return low + static_cast<int>(index(static_cast<std::size_t>(high - low) + 1));
  }
  const std::array<int, 6> hostile = {-1, Limits::min(), Limits::max(), low - 1, high + 1, 1000};
  if (choice < 250) return hostile[choice % hostile.size()];
  return static_cast<int>(u32());
}

}  // namespace hrvo::fuzz
