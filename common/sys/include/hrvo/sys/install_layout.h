// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <optional>

namespace hrvo::sys {

/// The directory of the running executable (/proc/self/exe); empty if it cannot be read.
std::filesystem::path executableDirectory();

/// The installed configs of an executable in `executable_dir`: installed means in `<prefix>/bin`,
/// and the configs are in /etc/hrvo for the prefixes /usr and /usr/local, else in
/// `<prefix>/etc/hrvo` (deploy/systemd/install_configs.cmake puts them there). Nothing for any
/// other directory: an executable in the build tree (build/services/<service>) reads the source
/// tree's config/.
std::optional<std::filesystem::path> installedConfigDir(
    const std::filesystem::path& executable_dir);

}  // namespace hrvo::sys
