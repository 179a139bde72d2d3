// SPDX-License-Identifier: Apache-2.0
#include "hrvo/sys/output_file.h"

#include <fstream>
#include <system_error>

namespace hrvo::sys {

bool writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << content;
    if (!out.flush()) return false;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  return !error;
}

}  // namespace hrvo::sys
