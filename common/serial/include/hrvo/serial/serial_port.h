// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <variant>

#include "hrvo/sys/unique_fd.h"

namespace hrvo::serial {

/// Why an operation on a link failed: errno and one line of text naming the device.
struct IoError {
  int error_number = 0;  ///< errno
  std::string message;   ///< e.g. "/dev/rfcomm0: open: No such file or directory"
};

/// Opens `device` as a raw 8N1 serial port at `baud` [bit/s], no flow control, non-blocking
/// (O_NONBLOCK, so a Bluetooth RFCOMM connect does not block the caller), O_NOCTTY, O_CLOEXEC;
/// VMIN = 1, VTIME = 0 (an empty read is EAGAIN, never a 0 that looks like end of file); then
/// discards whatever is queued in both directions (tcflush), so stale bytes written to a
/// pseudo-terminal while nobody had it open are not taken as fresh.
/// Supported rates: 9600, 19200, 38400, 57600, 115200 (a pseudo-terminal accepts any of them and
/// ignores it). Returns the descriptor or the error.
std::variant<sys::UniqueFd, IoError> openSerialPort(const std::filesystem::path& device,
                                               std::uint32_t baud);

/// The termios speed constant for `baud` [bit/s], or nullopt if it is not supported.
std::optional<unsigned> termiosSpeed(std::uint32_t baud);

/// Outcome of one non-blocking read or write.
enum class IoStatus {
  kOk,          ///< `bytes` were transferred (> 0)
  kWouldBlock,  ///< nothing to read / no room to write now (EAGAIN, EINTR)
  kHangUp,      ///< the other end went away: read returned 0, or EIO / ENXIO / EPIPE
  kError,       ///< any other errno (see `error_number`)
};

struct IoResult {
  IoStatus status = IoStatus::kOk;
  std::size_t bytes = 0;  ///< transferred, when status is kOk
  int error_number = 0;   ///< errno, when status is kHangUp from an error or kError
};

/// One read() of up to `buffer.size()` bytes from a non-blocking descriptor. A tty that hung up
/// (an RFCOMM link lost, a pseudo-terminal whose master closed) reads 0 or fails with EIO; both
/// are kHangUp.
IoResult readSome(int fd, std::span<std::uint8_t> buffer);

/// One write() of up to `bytes.size()` bytes to a non-blocking descriptor (may be partial).
/// EIO, ENXIO and EPIPE are kHangUp.
IoResult writeSome(int fd, std::span<const std::uint8_t> bytes);

/// [bytes] written to a tty but not yet sent (TIOCOUTQ), or nullopt if the driver cannot tell.
std::optional<std::size_t> outputQueueBytes(int fd);

/// Text of errno `error_number` (strerror), for messages.
std::string errorText(int error_number);

}  // namespace hrvo::serial
