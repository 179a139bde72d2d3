// SPDX-License-Identifier: Apache-2.0
#include "hrvo/sys/install_layout.h"

#include <system_error>

namespace hrvo::sys {

namespace fs = std::filesystem;

fs::path executableDirectory() {
  std::error_code error;
  return fs::read_symlink("/proc/self/exe", error).parent_path();
}

std::optional<fs::path> installedConfigDir(const fs::path& executable_dir) {
  fs::path dir = executable_dir.lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // a trailing separator
  // The build tree keeps each executable in services/<service>; only an install puts it in bin.
  if (dir.filename() != "bin") return std::nullopt;
  const fs::path prefix = dir.parent_path();
  if (prefix == "/usr" || prefix == "/usr/local") return fs::path("/etc/hrvo");
  return prefix / "etc" / "hrvo";
}

}  // namespace hrvo::sys
