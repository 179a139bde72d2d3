// SPDX-License-Identifier: Apache-2.0
#include "hrvo/oi/sensor_data.h"

#include <type_traits>

#include "hrvo/oi/packets.h"

namespace hrvo::oi {
namespace {

// Calls f(field) for the SensorData field of single packet `id`. Returns false when the packet
// has no field (16 or unknown). D is SensorData or const SensorData.
template <typename D, typename F>
bool forField(D& d, std::uint8_t id, F&& f) {
  switch (id) {
    case 7: f(d.bumps_wheel_drops); return true;
    case 8: f(d.wall); return true;
    case 9: f(d.cliff_left); return true;
    case 10: f(d.cliff_front_left); return true;
    case 11: f(d.cliff_front_right); return true;
    case 12: f(d.cliff_right); return true;
    case 13: f(d.virtual_wall); return true;
    case 14: f(d.overcurrents); return true;
    case 15: f(d.dirt_detect); return true;
    case 17: f(d.ir_omni); return true;
    case 18: f(d.buttons); return true;
    case 19: f(d.distance_mm); return true;
    case 20: f(d.angle_deg); return true;
    case 21: f(d.charging_state); return true;
    case 22: f(d.voltage_mv); return true;
    case 23: f(d.current_ma); return true;
    case 24: f(d.temperature_c); return true;
    case 25: f(d.charge_mah); return true;
    case 26: f(d.capacity_mah); return true;
    case 27: f(d.wall_signal); return true;
    case 28: f(d.cliff_left_signal); return true;
    case 29: f(d.cliff_front_left_signal); return true;
    case 30: f(d.cliff_front_right_signal); return true;
    case 31: f(d.cliff_right_signal); return true;
    case 32: f(d.cargo_bay_digital_inputs); return true;
    case 33: f(d.cargo_bay_analog_signal); return true;
    case 34: f(d.charging_sources); return true;
    case 35: f(d.oi_mode_raw); return true;
    case 36: f(d.song_number); return true;
    case 37: f(d.song_playing); return true;
    case 38: f(d.stream_packet_count); return true;
    case 39: f(d.requested_velocity_mm_s); return true;
    case 40: f(d.requested_radius_mm); return true;
    case 41: f(d.requested_right_velocity_mm_s); return true;
    case 42: f(d.requested_left_velocity_mm_s); return true;
    case 43: f(d.left_encoder_counts); return true;
    case 44: f(d.right_encoder_counts); return true;
    case 45: f(d.light_bumper); return true;
    case 46: f(d.light_bump_left_signal); return true;
    case 47: f(d.light_bump_front_left_signal); return true;
    case 48: f(d.light_bump_center_left_signal); return true;
    case 49: f(d.light_bump_center_right_signal); return true;
    case 50: f(d.light_bump_front_right_signal); return true;
    case 51: f(d.light_bump_right_signal); return true;
    case 52: f(d.ir_left); return true;
    case 53: f(d.ir_right); return true;
    case 54: f(d.left_motor_current_ma); return true;
    case 55: f(d.right_motor_current_ma); return true;
    case 56: f(d.main_brush_current_ma); return true;
    case 57: f(d.side_brush_current_ma); return true;
    case 58: f(d.stasis); return true;
    default: return false;
  }
}

template <typename T>
std::int32_t toRaw(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<std::int32_t>(static_cast<std::underlying_type_t<T>>(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? 1 : 0;
  } else {
    return static_cast<std::int32_t>(value);
  }
}

template <typename T>
T fromRaw(std::int32_t raw) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(static_cast<std::underlying_type_t<T>>(raw));
  } else if constexpr (std::is_same_v<T, bool>) {
    return raw != 0;
  } else {
    return static_cast<T>(raw);
  }
}

void appendRaw(const PacketInfo& info, std::int32_t raw, std::vector<std::uint8_t>& out) {
  const auto bits = static_cast<std::uint32_t>(raw);
  if (info.size == 2) {
    out.push_back(static_cast<std::uint8_t>((bits >> 8U) & 0xFFU));
  }
  out.push_back(static_cast<std::uint8_t>(bits & 0xFFU));
}

std::int32_t readRaw(const PacketInfo& info, std::span<const std::uint8_t> bytes) {
  if (info.size == 2) {
    const auto word = static_cast<std::uint16_t>((bytes[0] << 8U) | bytes[1]);
    return info.is_signed ? static_cast<std::int32_t>(static_cast<std::int16_t>(word))
                          : static_cast<std::int32_t>(word);
  }
  return info.is_signed ? static_cast<std::int32_t>(static_cast<std::int8_t>(bytes[0]))
                        : static_cast<std::int32_t>(bytes[0]);
}

bool appendSingle(const SensorData& data, const PacketInfo& info, std::vector<std::uint8_t>& out) {
  std::int32_t raw = 0;
  forField(data, info.id, [&raw](const auto& field) {
    if (field) {
      raw = toRaw(*field);
    }
  });
  appendRaw(info, raw, out);
  return true;
}

// Decodes the single packets `ids` laid out back to back in `bytes` (sizes already checked).
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): bytes, then ids, as every decoder here.
bool decodeSingles(std::span<const std::uint8_t> bytes, std::span<const std::uint8_t> ids,
                   SensorData& out, bool check_ranges) {
  SensorData result = out;
  std::size_t pos = 0;
  for (const std::uint8_t id : ids) {
    const auto info = packetInfo(id);
    if (!info || pos + info->size > bytes.size()) {
      return false;
    }
    const std::int32_t raw = readRaw(*info, bytes.subspan(pos, info->size));
    pos += info->size;
    if (check_ranges && (raw < info->min || raw > info->max)) {
      return false;
    }
    forField(result, id, [raw](auto& field) {
      using T = typename std::remove_cvref_t<decltype(field)>::value_type;
      field = fromRaw<T>(raw);
    });
  }
  if (pos != bytes.size()) {
    return false;
  }
  out = result;
  return true;
}

}  // namespace

bool appendPacketData(const SensorData& data, std::uint8_t id, std::vector<std::uint8_t>& out) {
  if (const auto info = packetInfo(id)) {
    return appendSingle(data, *info, out);
  }
  const auto members = groupMembers(id);
  if (members.empty()) {
    return false;
  }
  for (const std::uint8_t member : members) {
    appendSingle(data, *packetInfo(member), out);
  }
  return true;
}

std::optional<std::vector<std::uint8_t>> encodeSensorReply(const SensorData& data,
                                                           std::span<const std::uint8_t> ids) {
  std::vector<std::uint8_t> out;
  for (const std::uint8_t id : ids) {
    if (!appendPacketData(data, id, out)) {
      return std::nullopt;
    }
  }
  return out;
}

bool decodePacketData(std::uint8_t id, std::span<const std::uint8_t> bytes, SensorData& out,
                      bool check_ranges) {
  if (packetInfo(id)) {
    const std::uint8_t single[] = {id};
    return decodeSingles(bytes, single, out, check_ranges);
  }
  const auto members = groupMembers(id);
  if (members.empty()) {
    return false;
  }
  return decodeSingles(bytes, members, out, check_ranges);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): bytes, then ids, as every decoder here.
std::optional<SensorData> decodeSensorReply(std::span<const std::uint8_t> bytes,
                                            std::span<const std::uint8_t> ids,
                                            bool check_ranges) {
  const auto expected = dataSize(ids);
  if (!expected || *expected != bytes.size()) {
    return std::nullopt;
  }
  SensorData result;
  std::size_t pos = 0;
  for (const std::uint8_t id : ids) {
    const std::size_t size = *packetDataSize(id);
    if (!decodePacketData(id, bytes.subspan(pos, size), result, check_ranges)) {
      return std::nullopt;
    }
    pos += size;
  }
  return result;
}

void merge(SensorData& into, const SensorData& newer) {
  for (std::uint8_t id = kFirstPacketId; id <= kLastPacketId; ++id) {
    forField(newer, id, [&into, id](const auto& from) {
      if (from) {
        forField(into, id, [&from](auto& to) {
          if constexpr (std::is_same_v<std::remove_cvref_t<decltype(to)>,
                                       std::remove_cvref_t<decltype(from)>>) {
            to = from;
          }
        });
      }
    });
  }
}

std::int32_t encoderDeltaCounts(std::int16_t previous, std::int16_t current) {
  const auto diff = static_cast<std::uint16_t>(static_cast<std::uint16_t>(current) -
                                               static_cast<std::uint16_t>(previous));
  return static_cast<std::int16_t>(diff);
}

}  // namespace hrvo::oi
