// SPDX-License-Identifier: Apache-2.0
#include "hrvo/sys/free_space.h"

namespace hrvo::sys {

std::optional<std::uint64_t> freeBytes(const std::filesystem::path& dir, std::error_code* why) {
  std::error_code error;
  const std::filesystem::space_info space = std::filesystem::space(dir, error);  // statvfs
  if (error) {
    if (why != nullptr) *why = error;
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(space.available);
}

}  // namespace hrvo::sys
