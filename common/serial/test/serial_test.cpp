// SPDX-License-Identifier: Apache-2.0
// hrvo::serial against real pseudo-terminals: raw round trips, hang-up seen as the notes
// describe (POLLHUP, read 0/EIO, write EIO), stale bytes flushed on open, the stable symlink.

#include <gtest/gtest.h>
#include <poll.h>
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <vector>

#include "hrvo/serial/pseudo_terminal.h"
#include "hrvo/serial/serial_port.h"

namespace hrvo::serial {
namespace {

PseudoTerminal makePty(const PseudoTerminal::Options& options = {}) {
  auto result = PseudoTerminal::create(options);
  if (auto* error = std::get_if<IoError>(&result)) {
    ADD_FAILURE() << error->message;
    std::abort();
  }
  return std::move(std::get<PseudoTerminal>(result));
}

sys::UniqueFd openPort(const std::filesystem::path& path, std::uint32_t baud = 57600) {
  auto result = openSerialPort(path, baud);
  if (auto* error = std::get_if<IoError>(&result)) {
    ADD_FAILURE() << error->message;
    return sys::UniqueFd();
  }
  return std::move(std::get<sys::UniqueFd>(result));
}

// Reads until `count` bytes arrived or 2 s passed.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a descriptor, then a count.
std::vector<std::uint8_t> readBytes(int fd, std::size_t count) {
  std::vector<std::uint8_t> out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (out.size() < count && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    std::array<std::uint8_t, 256> buffer{};
    const IoResult r = readSome(fd, buffer);
    if (r.status != IoStatus::kOk) break;
    out.insert(out.end(), buffer.begin(), buffer.begin() + static_cast<long>(r.bytes));
  }
  return out;
}

TEST(SerialPort, RawRoundTripBothWaysKeepsEveryByteValue) {
  PseudoTerminal pty = makePty();
  sys::UniqueFd port = openPort(pty.slavePath());
  ASSERT_TRUE(port);
  // Every byte value, including those a cooked tty would translate (CR, LF, ^C, ^S, DEL).
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);

  IoResult w = writeSome(pty.masterFd(), all);
  ASSERT_EQ(w.status, IoStatus::kOk);
  ASSERT_EQ(w.bytes, all.size());
  EXPECT_EQ(readBytes(port.get(), all.size()), all);

  w = writeSome(port.get(), all);
  ASSERT_EQ(w.status, IoStatus::kOk);
  ASSERT_EQ(w.bytes, all.size());
  EXPECT_EQ(readBytes(pty.masterFd(), all.size()), all);
}

TEST(SerialPort, EmptyReadWouldBlockNotEndOfFile) {
  PseudoTerminal pty = makePty();
  sys::UniqueFd port = openPort(pty.slavePath(), 115200);
  ASSERT_TRUE(port);
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_EQ(readSome(port.get(), buffer).status, IoStatus::kWouldBlock);
}

TEST(SerialPort, MasterCloseIsAHangUp) {
  PseudoTerminal pty = makePty();
  sys::UniqueFd port = openPort(pty.slavePath());
  ASSERT_TRUE(port);
  pty.close();
  pollfd p{port.get(), POLLIN, 0};
  ASSERT_EQ(poll(&p, 1, 1000), 1);
  EXPECT_NE(p.revents & POLLHUP, 0);
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_EQ(readSome(port.get(), buffer).status, IoStatus::kHangUp);
  const std::array<std::uint8_t, 1> byte{128};
  const IoResult w = writeSome(port.get(), byte);
  EXPECT_EQ(w.status, IoStatus::kHangUp);
  EXPECT_EQ(w.error_number, EIO);
}

TEST(SerialPort, OpenDiscardsBytesQueuedBeforeIt) {
  PseudoTerminal pty = makePty();
  const std::array<std::uint8_t, 3> stale{19, 5, 35};
  ASSERT_EQ(writeSome(pty.masterFd(), stale).status, IoStatus::kOk);
  sys::UniqueFd port = openPort(pty.slavePath());
  ASSERT_TRUE(port);
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_EQ(readSome(port.get(), buffer).status, IoStatus::kWouldBlock);
  const std::array<std::uint8_t, 2> fresh{1, 2};
  ASSERT_EQ(writeSome(pty.masterFd(), fresh).status, IoStatus::kOk);
  EXPECT_EQ(readBytes(port.get(), 2), std::vector<std::uint8_t>({1, 2}));
}

TEST(SerialPort, OpenErrorsNameTheDevice) {
  auto missing = openSerialPort("/nonexistent/rfcomm9", 57600);
  ASSERT_TRUE(std::holds_alternative<IoError>(missing));
  EXPECT_EQ(std::get<IoError>(missing).error_number, ENOENT);
  EXPECT_EQ(std::get<IoError>(missing).message,
            "/nonexistent/rfcomm9: open: No such file or directory");

  PseudoTerminal pty = makePty();
  auto bad_baud = openSerialPort(pty.slavePath(), 12345);
  ASSERT_TRUE(std::holds_alternative<IoError>(bad_baud));
  EXPECT_EQ(std::get<IoError>(bad_baud).message,
            pty.slavePath().string() + ": unsupported baud rate 12345");
}

TEST(SerialPort, TermiosSpeeds) {
  EXPECT_TRUE(termiosSpeed(57600).has_value());
  EXPECT_TRUE(termiosSpeed(115200).has_value());
  EXPECT_FALSE(termiosSpeed(0).has_value());
}

TEST(PseudoTerminal, SymlinkFollowsTheNewestPairAndIsRemovedOnClose) {
  const std::filesystem::path link =
      std::filesystem::temp_directory_path() / ("hrvo_serial_test_" + std::to_string(getpid()));
  PseudoTerminal first = makePty({link, true});
  EXPECT_EQ(first.devicePath(), link);
  EXPECT_EQ(std::filesystem::read_symlink(link), first.slavePath());
  {
    sys::UniqueFd port = openPort(link);
    ASSERT_TRUE(port);
    const std::array<std::uint8_t, 1> byte{42};
    ASSERT_EQ(writeSome(first.masterFd(), byte).status, IoStatus::kOk);
    EXPECT_EQ(readBytes(port.get(), 1), std::vector<std::uint8_t>({42}));
  }
  first.close();
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link)));

  PseudoTerminal second = makePty({link, true});
  EXPECT_EQ(std::filesystem::read_symlink(link), second.slavePath());
  PseudoTerminal moved = std::move(second);
  EXPECT_EQ(moved.linkPath(), link);
  EXPECT_EQ(second.masterFd(), -1);  // NOLINT(bugprone-use-after-move): moved-from is empty
  moved.close();
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link)));
}

TEST(PseudoTerminal, HeldSlaveKeepsTheMasterFromHangingUp) {
  PseudoTerminal pty = makePty();
  { sys::UniqueFd port = openPort(pty.slavePath()); }
  pollfd p{pty.masterFd(), POLLIN, 0};
  EXPECT_EQ(poll(&p, 1, 50), 0);  // no POLLHUP although the opener left
}

}  // namespace
}  // namespace hrvo::serial
