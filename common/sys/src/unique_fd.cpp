// SPDX-License-Identifier: Apache-2.0
#include "hrvo/sys/unique_fd.h"

#include <unistd.h>

namespace hrvo::sys {

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    reset(other.release());
  }
  return *this;
}

int UniqueFd::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void UniqueFd::reset(int fd) {
  if (fd_ >= 0 && fd_ != fd) {
    // A close() error (EINTR, EIO on a hung-up tty) leaves nothing to retry on Linux.
    ::close(fd_);
  }
  fd_ = fd;
}

}  // namespace hrvo::sys
