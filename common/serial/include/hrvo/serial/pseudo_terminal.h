// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <utility>
#include <variant>

#include "hrvo/serial/serial_port.h"
#include "hrvo/sys/unique_fd.h"

namespace hrvo::serial {

/// A pseudo-terminal pair standing in for a robot's serial port (tests, the simulator's
/// emulated robots): the emulator reads and writes the master; the bridge opens the slave path
/// (or the stable symlink) like any serial device. Closing the master (close() or destruction)
/// hangs the slave side up exactly like a lost RFCOMM link: POLLHUP|POLLERR, reads 0 / EIO,
/// writes EIO.
class PseudoTerminal {
 public:
  struct Options {
    /// If not empty, a symlink at this path points to the slave (created atomically, replacing
    /// an older link), so the opener keeps one path across emulator restarts; removed by
    /// close() if it still points to this slave.
    std::filesystem::path link_path;
    /// Hold one slave descriptor open (raw mode) for the life of the pair, so that the master
    /// does not see a hang-up while the opener is away and the raw settings persist.
    bool keep_slave_open = true;
  };

  /// posix_openpt + grantpt + unlockpt + ptsname; the master is non-blocking and close-on-exec.
  static std::variant<PseudoTerminal, IoError> create(const Options& options);
  static std::variant<PseudoTerminal, IoError> create() { return create(Options{}); }

  ~PseudoTerminal() { close(); }
  PseudoTerminal(PseudoTerminal&& other) noexcept { *this = std::move(other); }
  PseudoTerminal& operator=(PseudoTerminal&& other) noexcept;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// The master descriptor (-1 after close()).
  [[nodiscard]] int masterFd() const { return master_.get(); }
  /// The slave device, e.g. /dev/pts/7.
  [[nodiscard]] const std::filesystem::path& slavePath() const { return slave_path_; }
  /// The symlink (empty if none was asked for).
  [[nodiscard]] const std::filesystem::path& linkPath() const { return link_path_; }
  /// The path an opener should use: the symlink if any, else the slave.
  [[nodiscard]] const std::filesystem::path& devicePath() const {
    return link_path_.empty() ? slave_path_ : link_path_;
  }

  /// Closes the master and the held slave (the opener sees a hang-up) and removes the symlink
  /// if it still points to this slave. Idempotent.
  void close();

 private:
  PseudoTerminal() = default;

  sys::UniqueFd master_;
  sys::UniqueFd held_slave_;
  std::filesystem::path slave_path_;
  std::filesystem::path link_path_;
};

}  // namespace hrvo::serial
