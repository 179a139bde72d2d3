// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hrvo/oi/commands.h"
#include "hrvo/oi/packets.h"

namespace hrvo::oi {

/// Bytes a command with `opcode` takes on `model` in total (opcode included) once `received`
/// (its first bytes, opcode included) are known; for variable-length commands (Stream,
/// Query List, Song, Script) the answer grows as the count bytes arrive. nullopt for an
/// opcode `model` does not know.
std::optional<std::size_t> commandLength(std::span<const std::uint8_t> received, Model model);

/// Robot side: turns the bytes a robot receives into commands, like the real OI does.
///
/// A command is yielded only when all its data bytes have arrived, across any number of
/// feed() calls; data bytes are taken whatever their value (so a partial Drive Direct followed
/// by zeros completes, as on the robot). A byte that is not a known opcode while no command is
/// pending is counted and skipped. Known commands without a typed struct are yielded as
/// cmd::Other so the parser stays in step with the robot.
class CommandParser {
 public:
  /// `model` selects the opcode set (e.g. 136 has a data byte on the Create 1 only).
  explicit CommandParser(Model model = Model::kCreate2) : model_(model) {}

  /// Consumes `bytes`; returns the commands completed by them, in order.
  std::vector<Command> feed(std::span<const std::uint8_t> bytes);

  /// Drops a pending partial command (e.g. after the link closed).
  void reset() { pending_.clear(); }

  /// True if no command is partially received.
  [[nodiscard]] bool idle() const { return pending_.empty(); }
  /// Bytes of the partially received command (opcode included).
  [[nodiscard]] std::size_t pendingBytes() const { return pending_.size(); }
  /// Opcode of the partially received command, if any.
  [[nodiscard]] std::optional<std::uint8_t> pendingOpcode() const;

  [[nodiscard]] Model model() const { return model_; }
  /// Bytes fed.
  [[nodiscard]] std::size_t bytesTotal() const { return bytes_total_; }
  /// Commands yielded.
  [[nodiscard]] std::size_t commandsParsed() const { return commands_parsed_; }
  /// Bytes skipped.
  [[nodiscard]] std::size_t unknownOpcodes() const { return unknown_opcodes_; }

 private:
  Model model_;
  std::vector<std::uint8_t> pending_;
  std::size_t bytes_total_ = 0;
  std::size_t commands_parsed_ = 0;
  std::size_t unknown_opcodes_ = 0;
};

}  // namespace hrvo::oi
