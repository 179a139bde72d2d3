// SPDX-License-Identifier: Apache-2.0
#include "hrvo/oi/packets.h"

#include <algorithm>
#include <array>

namespace hrvo::oi {
namespace {

constexpr std::int32_t kI16Min = -32768;
constexpr std::int32_t kI16Max = 32767;
constexpr std::int32_t kU16Max = 65535;

// Sizes and ranges: Create Open Interface manual (packets 7..42) and Create 2 OI spec
// (packets 7..58). Where the models differ the range is their union.
constexpr std::array<PacketInfo, kLastPacketId - kFirstPacketId + 1> kPackets = {{
    {7, 1, false, 0, 31, true, true, "bumps and wheel drops"},  // bit 4 caster: Create 1
    {8, 1, false, 0, 1, true, true, "wall"},
    {9, 1, false, 0, 1, true, true, "cliff left"},
    {10, 1, false, 0, 1, true, true, "cliff front left"},
    {11, 1, false, 0, 1, true, true, "cliff front right"},
    {12, 1, false, 0, 1, true, true, "cliff right"},
    {13, 1, false, 0, 1, true, true, "virtual wall"},
    {14, 1, false, 0, 31, true, true, "overcurrents"},
    {15, 1, false, 0, 255, true, true, "dirt detect"},  // unused on Create 1
    {16, 1, false, 0, 255, true, true, "unused"},
    {17, 1, false, 0, 255, true, true, "infrared omni"},
    {18, 1, false, 0, 255, true, true, "buttons"},
    {19, 2, true, kI16Min, kI16Max, true, true, "distance"},
    {20, 2, true, kI16Min, kI16Max, true, true, "angle"},
    {21, 1, false, 0, 5, true, true, "charging state"},
    {22, 2, false, 0, kU16Max, true, true, "voltage"},
    {23, 2, true, kI16Min, kI16Max, true, true, "current"},
    {24, 1, true, -128, 127, true, true, "temperature"},
    {25, 2, false, 0, kU16Max, true, true, "battery charge"},
    {26, 2, false, 0, kU16Max, true, true, "battery capacity"},
    {27, 2, false, 0, 4095, true, true, "wall signal"},
    {28, 2, false, 0, 4095, true, true, "cliff left signal"},
    {29, 2, false, 0, 4095, true, true, "cliff front left signal"},
    {30, 2, false, 0, 4095, true, true, "cliff front right signal"},
    {31, 2, false, 0, 4095, true, true, "cliff right signal"},
    {32, 1, false, 0, 255, true, true, "cargo bay digital inputs"},  // unused on Create 2
    {33, 2, false, 0, kU16Max, true, true, "cargo bay analog signal"},  // unused on Create 2
    {34, 1, false, 0, 3, true, true, "charging sources available"},
    {35, 1, false, 0, 4, true, true, "oi mode"},  // 4: firmware reporting mode + 1
    {36, 1, false, 0, 15, true, true, "song number"},
    {37, 1, false, 0, 1, true, true, "song playing"},
    {38, 1, false, 0, 108, true, true, "number of stream packets"},
    {39, 2, true, -500, 500, true, true, "requested velocity"},
    {40, 2, true, kI16Min, kI16Max, true, true, "requested radius"},
    {41, 2, true, -500, 500, true, true, "requested right velocity"},
    {42, 2, true, -500, 500, true, true, "requested left velocity"},
    {43, 2, true, kI16Min, kI16Max, false, true, "left encoder counts"},
    {44, 2, true, kI16Min, kI16Max, false, true, "right encoder counts"},
    {45, 1, false, 0, 127, false, true, "light bumper"},
    {46, 2, false, 0, 4095, false, true, "light bump left signal"},
    {47, 2, false, 0, 4095, false, true, "light bump front left signal"},
    {48, 2, false, 0, 4095, false, true, "light bump center left signal"},
    {49, 2, false, 0, 4095, false, true, "light bump center right signal"},
    {50, 2, false, 0, 4095, false, true, "light bump front right signal"},
    {51, 2, false, 0, 4095, false, true, "light bump right signal"},
    {52, 1, false, 0, 255, false, true, "infrared left"},
    {53, 1, false, 0, 255, false, true, "infrared right"},
    {54, 2, true, kI16Min, kI16Max, false, true, "left motor current"},
    {55, 2, true, kI16Min, kI16Max, false, true, "right motor current"},
    {56, 2, true, kI16Min, kI16Max, false, true, "main brush motor current"},
    {57, 2, true, kI16Min, kI16Max, false, true, "side brush motor current"},
    {58, 1, false, 0, 3, false, true, "stasis"},
}};

template <std::uint8_t kFirst, std::uint8_t kLast>
constexpr std::array<std::uint8_t, kLast - kFirst + 1> idRange() {
  std::array<std::uint8_t, kLast - kFirst + 1> ids{};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    ids[i] = static_cast<std::uint8_t>(kFirst + i);
  }
  return ids;
}

constexpr auto kGroup0 = idRange<7, 26>();
constexpr auto kGroup1 = idRange<7, 16>();
constexpr auto kGroup2 = idRange<17, 20>();
constexpr auto kGroup3 = idRange<21, 26>();
constexpr auto kGroup4 = idRange<27, 34>();
constexpr auto kGroup5 = idRange<35, 42>();
constexpr auto kGroup6 = idRange<7, 42>();
constexpr auto kGroup100 = idRange<7, 58>();
constexpr auto kGroup101 = idRange<43, 58>();
constexpr auto kGroup106 = idRange<46, 51>();
constexpr auto kGroup107 = idRange<54, 58>();

constexpr bool tableIsDense() {
  for (std::size_t i = 0; i < kPackets.size(); ++i) {
    if (kPackets[i].id != kFirstPacketId + i) {
      return false;
    }
  }
  return true;
}
static_assert(tableIsDense(), "packet table must list ids 7..58 in order");

}  // namespace

std::optional<PacketInfo> packetInfo(std::uint8_t id) {
  if (id < kFirstPacketId || id > kLastPacketId) {
    return std::nullopt;
  }
  return kPackets[id - kFirstPacketId];
}

std::span<const std::uint8_t> groupMembers(std::uint8_t id) {
  switch (id) {
    case 0: return kGroup0;
    case 1: return kGroup1;
    case 2: return kGroup2;
    case 3: return kGroup3;
    case 4: return kGroup4;
    case 5: return kGroup5;
    case 6: return kGroup6;
    case 100: return kGroup100;
    case 101: return kGroup101;
    case 106: return kGroup106;
    case 107: return kGroup107;
    default: return {};
  }
}

bool isGroup(std::uint8_t id) { return !groupMembers(id).empty(); }

std::optional<std::size_t> packetDataSize(std::uint8_t id) {
  if (const auto info = packetInfo(id)) {
    return info->size;
  }
  const auto members = groupMembers(id);
  if (members.empty()) {
    return std::nullopt;
  }
  std::size_t size = 0;
  for (const std::uint8_t member : members) {
    size += kPackets[member - kFirstPacketId].size;
  }
  return size;
}

bool isAvailable(std::uint8_t id, Model model) {
  const auto available = [model](const PacketInfo& info) {
    return model == Model::kCreate1 ? info.on_create1 : info.on_create2;
  };
  if (const auto info = packetInfo(id)) {
    return available(*info);
  }
  const auto members = groupMembers(id);
  if (members.empty()) {
    return false;
  }
  return std::ranges::all_of(members, [&available](const std::uint8_t member) {
    return available(kPackets[member - kFirstPacketId]);
  });
}

std::optional<std::size_t> dataSize(std::span<const std::uint8_t> ids) {
  std::size_t total = 0;
  for (const std::uint8_t id : ids) {
    const auto size = packetDataSize(id);
    if (!size) {
      return std::nullopt;
    }
    total += *size;
  }
  return total;
}

}  // namespace hrvo::oi
