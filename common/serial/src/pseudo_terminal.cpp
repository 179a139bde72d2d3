// SPDX-License-Identifier: Apache-2.0
#include "hrvo/serial/pseudo_terminal.h"

#include <fcntl.h>
// NOLINTNEXTLINE(modernize-deprecated-headers): POSIX declares these here, not in <cstdlib>.
#include <stdlib.h>  // posix_openpt, grantpt, unlockpt, ptsname_r
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace hrvo::serial {
namespace {

IoError makeError(const std::string& what, int error_number) {
  return IoError{error_number, "pseudo-terminal: " + what + ": " + errorText(error_number)};
}

}  // namespace

std::variant<PseudoTerminal, IoError> PseudoTerminal::create(const Options& options) {
  PseudoTerminal pty;
  pty.master_.reset(posix_openpt(O_RDWR | O_NOCTTY));
  if (!pty.master_) {
    return makeError("posix_openpt", errno);
  }
  const int flags = fcntl(pty.master_.get(), F_GETFL);
  if (flags < 0 || fcntl(pty.master_.get(), F_SETFL, flags | O_NONBLOCK) != 0 ||
      fcntl(pty.master_.get(), F_SETFD, FD_CLOEXEC) != 0) {
    return makeError("fcntl", errno);
  }
  if (grantpt(pty.master_.get()) != 0) {
    return makeError("grantpt", errno);
  }
  if (unlockpt(pty.master_.get()) != 0) {
    return makeError("unlockpt", errno);
  }
  char name[128];
  if (const int result = ptsname_r(pty.master_.get(), name, sizeof name); result != 0) {
    return makeError("ptsname_r", result);
  }
  pty.slave_path_ = name;

  if (options.keep_slave_open) {
    pty.held_slave_.reset(::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
    if (!pty.held_slave_) {
      return makeError(std::string("open ") + name, errno);
    }
    termios tio{};
    if (tcgetattr(pty.held_slave_.get(), &tio) != 0) {
      return makeError("tcgetattr", errno);
    }
    cfmakeraw(&tio);
    if (tcsetattr(pty.held_slave_.get(), TCSANOW, &tio) != 0) {
      return makeError("tcsetattr", errno);
    }
  }

  if (!options.link_path.empty()) {
    // symlink to a temporary name, then rename over the link: openers never see it missing
    // while it is being replaced.
    std::filesystem::path temporary = options.link_path;
    temporary += ".tmp" + std::to_string(::getpid());
    std::error_code error;
    std::filesystem::remove(temporary, error);
    std::filesystem::create_symlink(pty.slave_path_, temporary, error);
    if (error) {
      return makeError("symlink " + temporary.string(), error.value());
    }
    std::filesystem::rename(temporary, options.link_path, error);
    if (error) {
      std::filesystem::remove(temporary, error);
      return makeError("rename to " + options.link_path.string(), error.value());
    }
    pty.link_path_ = options.link_path;
  }
  return pty;
}

PseudoTerminal& PseudoTerminal::operator=(PseudoTerminal&& other) noexcept {
  if (this != &other) {
    close();
    master_ = std::move(other.master_);
    held_slave_ = std::move(other.held_slave_);
    slave_path_ = std::move(other.slave_path_);
    link_path_ = std::move(other.link_path_);
    other.slave_path_.clear();
    other.link_path_.clear();
  }
  return *this;
}

void PseudoTerminal::close() {
  if (!link_path_.empty()) {
    std::error_code error;
    if (std::filesystem::read_symlink(link_path_, error) == slave_path_ && !error) {
      std::filesystem::remove(link_path_, error);
    }
    link_path_.clear();
  }
  held_slave_.reset();
  master_.reset();
}

}  // namespace hrvo::serial
