// SPDX-License-Identifier: Apache-2.0
#include "hrvo/cli/log_level_option.h"

#include <string>
#include <vector>

#include "hrvo/cli/validators.h"

namespace hrvo::cli {

CLI::Option* addLogLevelOption(CLI::App& app, log::Level& level) {
  std::vector<std::string> names(log::kLevelNames.begin(), log::kLevelNames.end());
  return app
      .add_option_function<std::string>(
          "--log-level", [&level](const std::string& name) { level = *log::parseLevel(name); },
          "events at this level and above go to stderr; off: none (default " +
              std::string(log::levelName(level)) + ")")
      ->check(oneOf(std::move(names)));
}

}  // namespace hrvo::cli
