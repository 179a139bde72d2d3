// SPDX-License-Identifier: Apache-2.0
#include "hrvo/oi/stream.h"

#include "hrvo/oi/packets.h"

namespace hrvo::oi {

namespace {
constexpr std::size_t kMaxPayload = 255;
}  // namespace

std::optional<std::size_t> streamPayloadSize(std::span<const std::uint8_t> ids) {
  const auto data = dataSize(ids);
  if (!data) {
    return std::nullopt;
  }
  const std::size_t payload = ids.size() + *data;
  if (payload > kMaxPayload) {
    return std::nullopt;
  }
  return payload;
}

std::optional<std::size_t> streamFrameSize(std::span<const std::uint8_t> ids) {
  const auto payload = streamPayloadSize(ids);
  if (!payload) {
    return std::nullopt;
  }
  return *payload + 3;
}

std::uint8_t streamChecksum(std::span<const std::uint8_t> frame_without_checksum) {
  std::uint32_t sum = 0;
  for (const std::uint8_t byte : frame_without_checksum) {
    sum += byte;
  }
  return static_cast<std::uint8_t>((256U - (sum & 0xFFU)) & 0xFFU);
}

bool streamChecksumValid(std::span<const std::uint8_t> frame) {
  std::uint32_t sum = 0;
  for (const std::uint8_t byte : frame) {
    sum += byte;
  }
  return (sum & 0xFFU) == 0;
}

std::optional<std::vector<std::uint8_t>> encodeStreamFrame(const SensorData& data,
                                                           std::span<const std::uint8_t> ids) {
  const auto payload = streamPayloadSize(ids);
  if (!payload) {
    return std::nullopt;
  }
  std::vector<std::uint8_t> frame;
  frame.reserve(*payload + 3);
  frame.push_back(kStreamHeader);
  frame.push_back(static_cast<std::uint8_t>(*payload));
  for (const std::uint8_t id : ids) {
    frame.push_back(id);
    appendPacketData(data, id, frame);
  }
  frame.push_back(streamChecksum(frame));
  return frame;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): bytes, then ids, as every decoder here.
std::optional<SensorData> decodeStreamFrame(std::span<const std::uint8_t> frame,
                                            std::span<const std::uint8_t> ids,
                                            bool check_ranges) {
  const auto payload = streamPayloadSize(ids);
  if (!payload || frame.size() != *payload + 3 || frame[0] != kStreamHeader ||
      frame[1] != *payload || !streamChecksumValid(frame)) {
    return std::nullopt;
  }
  SensorData result;
  std::size_t pos = 2;
  for (const std::uint8_t id : ids) {
    if (frame[pos] != id) {
      return std::nullopt;
    }
    ++pos;
    const std::size_t size = *packetDataSize(id);
    if (!decodePacketData(id, frame.subspan(pos, size), result, check_ranges)) {
      return std::nullopt;
    }
    pos += size;
  }
  return result;
}

}  // namespace hrvo::oi
