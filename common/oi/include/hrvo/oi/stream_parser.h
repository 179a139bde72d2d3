// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "hrvo/oi/sensor_data.h"

namespace hrvo::oi {

/// Counters of a StreamParser. Every byte fed is, at any time, in exactly one of: a committed
/// frame, skipped, or buffered (bytes_total = frames_ok * frame size + bytes_skipped + buffered).
struct StreamParserStats {
  std::size_t bytes_total = 0;        ///< bytes fed
  std::size_t bytes_skipped = 0;      ///< bytes dropped while resynchronising
  std::size_t frames_ok = 0;          ///< frames validated and committed
  std::size_t header_mismatches = 0;  ///< a 19 whose next byte is not the expected N
  std::size_t checksum_errors = 0;    ///< right header and N, bad checksum
  std::size_t layout_errors = 0;      ///< checksum fine, but an id is not where expected
  std::size_t range_errors = 0;       ///< checksum and layout fine, a value out of range

  /// Frames that had a plausible header and N but failed validation.
  [[nodiscard]] std::size_t framesCorrupt() const {
    return checksum_errors + layout_errors + range_errors;
  }
};

/// Host side: finds, validates and decodes stream frames [19][N][id1][data1]...[checksum] for
/// the id list that was requested with Stream (148), from bytes arriving in arbitrary chunks.
///
/// A frame is committed only if its header is 19, N equals the payload size of the id list,
/// every id byte is the requested id at its position, the checksum is valid and (optionally)
/// every value is within its packet's range. On any failure the parser drops only the header
/// byte and scans again from the next byte, so a 19 inside data does not hide the real frame
/// that follows a corrupt or truncated one. Buffering is bounded by one frame.
class StreamParser {
 public:
  using FrameCallback = std::function<void(const SensorData&)>;

  /// A parser for frames of `ids` (single packets or groups, as sent in the Stream command).
  /// nullopt if `ids` is empty, has an unknown id or its frame would exceed N = 255.
  /// `check_ranges`: reject frames with a value no real robot sends (see PacketInfo).
  static std::optional<StreamParser> create(std::span<const std::uint8_t> ids,
                                            bool check_ranges = true);

  /// Consumes `bytes`; returns the frames they completed, decoded, in order.
  std::vector<SensorData> feed(std::span<const std::uint8_t> bytes);
  /// Consumes `bytes`; calls `on_frame` for every frame they complete, in order. `on_frame`
  /// must not call back into this parser.
  void feed(std::span<const std::uint8_t> bytes, const FrameCallback& on_frame);

  /// Drops buffered bytes (e.g. after reopening the link), counting them as skipped.
  void reset();

  [[nodiscard]] const std::vector<std::uint8_t>& ids() const { return ids_; }
  /// [bytes] whole frame: N + 3.
  [[nodiscard]] std::size_t frameSize() const { return payload_size_ + 3; }
  /// Bytes held back waiting for the rest of a possible frame.
  [[nodiscard]] std::size_t buffered() const { return buffer_.size() - start_; }
  [[nodiscard]] const StreamParserStats& stats() const { return stats_; }

 private:
  StreamParser(std::vector<std::uint8_t> ids, std::size_t payload_size, bool check_ranges);

  std::vector<std::uint8_t> ids_;
  std::size_t payload_size_;
  bool check_ranges_;
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;  // first unconsumed byte of buffer_
  StreamParserStats stats_;
};

}  // namespace hrvo::oi
