// SPDX-License-Identifier: Apache-2.0
#include "hrvo/oi/command_parser.h"

namespace hrvo::oi {
namespace {

enum class Shape : std::uint8_t {
  kUnknown,
  kFixed,      // opcode + fixed data bytes
  kCountList,  // opcode, n, n bytes (Stream, Query List, Script)
  kSong,       // opcode, song number, length L, 2L bytes
};

struct Layout {
  Shape shape = Shape::kUnknown;
  std::size_t data = 0;  // data bytes, for kFixed
};

// Opcodes and data bytes: Create OI manual (Create 1) and Create 2 OI spec.
Layout layoutOf(std::uint8_t op, Model model) {
  const bool c1 = model == Model::kCreate1;
  switch (op) {
    case 128: case 130: case 131: case 132: case 134: case 135: case 143:
      return {Shape::kFixed, 0};
    case 129: case 138: case 141: case 142: case 150:
      return {Shape::kFixed, 1};
    case 139: case 144:
      return {Shape::kFixed, 3};
    case 137: case 145:
      return {Shape::kFixed, 4};
    case 140:
      return {Shape::kSong, 0};
    case 148: case 149:
      return {Shape::kCountList, 0};
    case 136:  // Demo (Create 1) / Max (Create 2)
      return {Shape::kFixed, c1 ? 1U : 0U};
    default:
      break;
  }
  if (c1) {
    switch (op) {
      case 147: case 151: case 155: case 158: return {Shape::kFixed, 1};
      case 156: case 157: return {Shape::kFixed, 2};
      case 153: case 154: return {Shape::kFixed, 0};
      case 152: return {Shape::kCountList, 0};
      default: return {};
    }
  }
  switch (op) {
    case 7: case 133: case 173: return {Shape::kFixed, 0};
    case 165: return {Shape::kFixed, 1};
    case 162: return {Shape::kFixed, 2};
    case 168: return {Shape::kFixed, 3};
    case 146: case 163: case 164: return {Shape::kFixed, 4};
    case 167: return {Shape::kFixed, 15};
    default: return {};
  }
}

std::int16_t int16At(const std::vector<std::uint8_t>& bytes, std::size_t pos) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((bytes[pos] << 8U) | bytes[pos + 1]));
}

Command toCommand(const std::vector<std::uint8_t>& b) {
  switch (b[0]) {
    case opcode::kStart: return cmd::Start{};
    case opcode::kBaud: return cmd::Baud{b[1]};
    case opcode::kControl:
    case opcode::kSafe: return cmd::Safe{};
    case opcode::kFull: return cmd::Full{};
    case opcode::kDrive: return cmd::Drive{int16At(b, 1), int16At(b, 3)};
    case opcode::kDriveDirect: return cmd::DriveDirect{int16At(b, 1), int16At(b, 3)};
    case opcode::kSensors: return cmd::Sensors{b[1]};
    case opcode::kQueryList: return cmd::QueryList{{b.begin() + 2, b.end()}};
    case opcode::kStream: return cmd::Stream{{b.begin() + 2, b.end()}};
    case opcode::kPauseResumeStream: return cmd::PauseResume{b[1] != 0};
    case opcode::kStop: return cmd::Stop{};
    default: break;
  }
  return cmd::Other{b[0], {b.begin() + 1, b.end()}};
}

}  // namespace

std::optional<std::size_t> commandLength(std::span<const std::uint8_t> received, Model model) {
  if (received.empty()) {
    return std::nullopt;
  }
  const Layout layout = layoutOf(received[0], model);
  switch (layout.shape) {
    case Shape::kUnknown: return std::nullopt;
    case Shape::kFixed: return 1 + layout.data;
    case Shape::kCountList:
      return received.size() < 2 ? std::size_t{2} : std::size_t{2} + received[1];
    case Shape::kSong:
      return received.size() < 3 ? std::size_t{3} : std::size_t{3} + (std::size_t{2} * received[2]);
  }
  return std::nullopt;
}

std::vector<Command> CommandParser::feed(std::span<const std::uint8_t> bytes) {
  std::vector<Command> commands;
  for (const std::uint8_t byte : bytes) {
    ++bytes_total_;
    if (pending_.empty()) {
      const std::uint8_t opcode_byte[] = {byte};
      if (!commandLength(opcode_byte, model_)) {
        ++unknown_opcodes_;
        continue;
      }
    }
    pending_.push_back(byte);
    if (pending_.size() == commandLength(pending_, model_)) {
      commands.push_back(toCommand(pending_));
      ++commands_parsed_;
      pending_.clear();
    }
  }
  return commands;
}

std::optional<std::uint8_t> CommandParser::pendingOpcode() const {
  if (pending_.empty()) {
    return std::nullopt;
  }
  return pending_[0];
}

}  // namespace hrvo::oi
