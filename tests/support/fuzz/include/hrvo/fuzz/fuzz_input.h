// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace hrvo::fuzz {

/// Reads fuzz bytes as the fields of samples. Hostile values come often: NaN, +-inf, huge,
/// tiny, negative and zero numbers; ids just outside, far outside or among the known ones.
/// Once the bytes run out every read gives 0 (and empty() is true), so a decoder always ends.
class FuzzInput {
 public:
  explicit FuzzInput(std::span<const std::uint8_t> data) : data_(data) {}

  [[nodiscard]] bool empty() const { return pos_ >= data_.size(); }
  [[nodiscard]] std::size_t remaining() const { return data_.size() - pos_; }

  std::uint8_t byte();
  std::uint16_t u16();
  std::uint32_t u32();
  std::uint64_t u64();
  bool flag() { return (byte() & 1U) != 0; }
  /// In [0, n); 0 when n is 0.
  std::size_t index(std::size_t n);
  /// In [low, high].
  double uniform(double low, double high);

  /// A typical value in [low, high] about half the time, otherwise a hostile one: NaN, +-inf,
  /// +-DBL_MAX, +-1e300, +-DBL_MIN, a denormal, -1, 0, -low, 1000 * high or raw bits.
  double number(double low, double high);
  /// One of the known ids [low, high] about half the time, otherwise -1, INT_MIN, INT_MAX,
  /// low - 1, high + 1 or any int.
  int id(int low, int high);

 private:
  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
};

}  // namespace hrvo::fuzz
