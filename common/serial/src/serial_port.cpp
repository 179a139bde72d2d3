// SPDX-License-Identifier: Apache-2.0
#include "hrvo/serial/serial_port.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hrvo::serial {
namespace {

IoError makeError(const std::filesystem::path& device, const char* what, int error_number) {
  return IoError{error_number,
                 device.string() + ": " + what + ": " + errorText(error_number)};
}

}  // namespace

std::string errorText(int error_number) {
  char buffer[128];
  // GNU strerror_r returns the text, which may or may not be in `buffer`.
  const char* text = strerror_r(error_number, buffer, sizeof buffer);
  return text;
}

std::optional<unsigned> termiosSpeed(std::uint32_t baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: return std::nullopt;
  }
}

std::variant<sys::UniqueFd, IoError> openSerialPort(const std::filesystem::path& device,
                                               std::uint32_t baud) {
  const std::optional<unsigned> speed = termiosSpeed(baud);
  if (!speed) {
    return IoError{EINVAL, device.string() + ": unsupported baud rate " + std::to_string(baud)};
  }
  sys::UniqueFd fd(::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd) {
    return makeError(device, "open", errno);
  }
  termios tio{};
  if (tcgetattr(fd.get(), &tio) != 0) {
    return makeError(device, "tcgetattr", errno);
  }
  cfmakeraw(&tio);  // no echo, no line editing, no CR/LF translation, 8 data bits, no parity
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);  // 1 stop bit, no flow control
  tio.c_cflag |= CLOCAL | CREAD | CS8;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, static_cast<speed_t>(*speed)) != 0 ||
      cfsetospeed(&tio, static_cast<speed_t>(*speed)) != 0) {
    return makeError(device, "cfsetspeed", errno);
  }
  if (tcsetattr(fd.get(), TCSANOW, &tio) != 0) {
    return makeError(device, "tcsetattr", errno);
  }
  if (tcflush(fd.get(), TCIOFLUSH) != 0) {
    return makeError(device, "tcflush", errno);
  }
  return fd;
}

IoResult readSome(int fd, std::span<std::uint8_t> buffer) {
  const ssize_t n = ::read(fd, buffer.data(), buffer.size());
  if (n > 0) {
    return IoResult{IoStatus::kOk, static_cast<std::size_t>(n), 0};
  }
  if (n == 0) {
    return IoResult{IoStatus::kHangUp, 0, 0};
  }
  const int error_number = errno;
  if (error_number == EAGAIN || error_number == EWOULDBLOCK || error_number == EINTR) {
    return IoResult{IoStatus::kWouldBlock, 0, 0};
  }
  if (error_number == EIO || error_number == ENXIO) {
    return IoResult{IoStatus::kHangUp, 0, error_number};
  }
  return IoResult{IoStatus::kError, 0, error_number};
}

IoResult writeSome(int fd, std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) {
    return IoResult{IoStatus::kOk, 0, 0};
  }
  const ssize_t n = ::write(fd, bytes.data(), bytes.size());
  if (n >= 0) {
    return n == 0 ? IoResult{IoStatus::kWouldBlock, 0, 0}
                  : IoResult{IoStatus::kOk, static_cast<std::size_t>(n), 0};
  }
  const int error_number = errno;
  if (error_number == EAGAIN || error_number == EWOULDBLOCK || error_number == EINTR) {
    return IoResult{IoStatus::kWouldBlock, 0, 0};
  }
  if (error_number == EIO || error_number == ENXIO || error_number == EPIPE) {
    return IoResult{IoStatus::kHangUp, 0, error_number};
  }
  return IoResult{IoStatus::kError, 0, error_number};
}

std::optional<std::size_t> outputQueueBytes(int fd) {
  int queued = 0;
  if (ioctl(fd, TIOCOUTQ, &queued) != 0 || queued < 0) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(queued);
}

}  // namespace hrvo::serial
