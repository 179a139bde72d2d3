// SPDX-License-Identifier: Apache-2.0
#include "pty_port.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <system_error>
#include <utility>

namespace hrvo::simulator {
namespace {

[[noreturn]] void throwErrno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

}  // namespace

PtyPort::PtyPort(std::filesystem::path link_path) : link_path_(std::move(link_path)) {}

PtyPort::~PtyPort() { close(); }

PtyPort::PtyPort(PtyPort&& other) noexcept
    : link_path_(std::move(other.link_path_)),
      slave_path_(std::exchange(other.slave_path_, {})),
      master_(std::exchange(other.master_, -1)),
      slave_(std::exchange(other.slave_, -1)) {}

void PtyPort::open() {
  if (isOpen()) return;
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master < 0) throwErrno("posix_openpt");
  if (grantpt(master) != 0 || unlockpt(master) != 0) {
    const int saved = errno;
    ::close(master);
    errno = saved;
    throwErrno("grantpt/unlockpt");
  }
  std::array<char, 128> name{};
  if (ptsname_r(master, name.data(), name.size()) != 0) {
    const int saved = errno;
    ::close(master);
    errno = saved;
    throwErrno("ptsname_r");
  }
  const int slave = ::open(name.data(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave < 0) {
    const int saved = errno;
    ::close(master);
    errno = saved;
    throwErrno(std::string("open ") + name.data());
  }
  termios tio{};
  if (tcgetattr(slave, &tio) == 0) {
    cfmakeraw(&tio);
    cfsetispeed(&tio, B57600);
    cfsetospeed(&tio, B57600);
    tcsetattr(slave, TCSANOW, &tio);
  }
  master_ = master;
  slave_ = slave;
  slave_path_ = name.data();

  // Repoint the stable link atomically: a new symlink renamed over the old one.
  const std::filesystem::path temporary = link_path_.string() + ".new";
  std::error_code error;
  std::filesystem::remove(temporary, error);
  std::filesystem::create_symlink(slave_path_, temporary);
  std::filesystem::rename(temporary, link_path_);
}

void PtyPort::close() {
  // The link goes before the pty: once the master is closed its /dev/pts/N may be reused at
  // once by another pty. A link repointed by someone else (a newer simulator on the same
  // run_dir) is left alone.
  if (!slave_path_.empty()) {
    std::error_code error;
    const std::filesystem::path target = std::filesystem::read_symlink(link_path_, error);
    if (!error && target == slave_path_) std::filesystem::remove(link_path_, error);
  }
  if (slave_ >= 0) ::close(std::exchange(slave_, -1));
  if (master_ >= 0) ::close(std::exchange(master_, -1));
  slave_path_.clear();
}

// NOLINTNEXTLINE(readability-make-member-function-const): it drains the pty; not const.
std::vector<std::uint8_t> PtyPort::read() {
  std::vector<std::uint8_t> bytes;
  if (!isOpen()) return bytes;
  std::array<std::uint8_t, 4096> buffer{};
  while (true) {
    const ssize_t n = ::read(master_, buffer.data(), buffer.size());
    if (n <= 0) break;
    bytes.insert(bytes.end(), buffer.begin(), buffer.begin() + n);
  }
  return bytes;
}

// NOLINTNEXTLINE(readability-make-member-function-const): it writes to the pty; not const.
std::size_t PtyPort::write(std::span<const std::uint8_t> bytes) {
  if (!isOpen() || bytes.empty()) return 0;
  const ssize_t n = ::write(master_, bytes.data(), bytes.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

}  // namespace hrvo::simulator
