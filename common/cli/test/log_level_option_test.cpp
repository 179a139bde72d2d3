// SPDX-License-Identifier: Apache-2.0
#include "hrvo/cli/log_level_option.h"

#include <gtest/gtest.h>

#include <sstream>

#include "hrvo/cli/command_line.h"

namespace hrvo::cli {
namespace {

/// The exit status of parsing `hrvo-tool --log-level <name>` (nullopt: go on), into `level`.
std::optional<int> parseLevel(const char* name, log::Level& level, std::string& said) {
  CLI::App app{"", "hrvo-tool"};
  addLogLevelOption(app, level);
  const char* argv[] = {"hrvo-tool", "--log-level", name};
  std::ostringstream out;
  std::ostringstream err;
  const std::optional<int> status = parse(app, 3, argv, out, err);
  said = err.str();
  return status;
}

TEST(LogLevelOption, SetsTheLevelByName) {
  log::Level level = log::Level::kInfo;
  std::string said;
  EXPECT_EQ(parseLevel("debug", level, said), std::nullopt);
  EXPECT_EQ(level, log::Level::kDebug);
  EXPECT_EQ(parseLevel("off", level, said), std::nullopt);
  EXPECT_EQ(level, log::Level::kOff);
  EXPECT_EQ(said, "");
}

TEST(LogLevelOption, ABadLevelNamesTheChoices) {
  log::Level level = log::Level::kInfo;
  std::string said;
  EXPECT_EQ(parseLevel("verbose", level, said), kExitBadArguments);
  EXPECT_EQ(said,
            "hrvo-tool: --log-level: expected trace, debug, info, warn, error or off (got "
            "'verbose') (hrvo-tool --help)\n");
  EXPECT_EQ(level, log::Level::kInfo);
}

TEST(LogLevelOption, TheHelpGivesTheDefault) {
  CLI::App app{"", "hrvo-tool"};
  log::Level level = log::Level::kInfo;
  addLogLevelOption(app, level);
  EXPECT_NE(app.help().find("--log-level TEXT:trace|debug|info|warn|error|off"), std::string::npos)
      << app.help();
  EXPECT_NE(app.help().find("(default info)"), std::string::npos) << app.help();
}

}  // namespace
}  // namespace hrvo::cli
