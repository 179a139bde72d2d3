// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <system_error>

namespace hrvo::sys {

/// [bytes] Free space of `dir` for this process (statvfs f_bavail: what one without root's
/// reserve may fill), of /dev/shm as of an output directory; nothing if it cannot be told (no
/// such directory), and then why in `why` if given.
std::optional<std::uint64_t> freeBytes(const std::filesystem::path& dir,
                                       std::error_code* why = nullptr);

}  // namespace hrvo::sys
