// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

namespace hrvo::sys {

/// Writes `content` to `path` through a temporary file renamed into place, so that a failed or
/// interrupted run never leaves a partial trace or metrics file. Returns false on any I/O error.
bool writeFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace hrvo::sys
