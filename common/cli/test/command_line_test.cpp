// SPDX-License-Identifier: Apache-2.0
#include "hrvo/cli/command_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "hrvo/cli/validators.h"

namespace hrvo::cli {
namespace {

/// A small tool's command line, parsed from `args` (without the program name).
struct Tool {
  CLI::App app{"A tool for the tests.", "hrvo-tool"};
  std::string config;
  double rate = 1.0;
  std::vector<std::string> faults;
  std::ostringstream out;
  std::ostringstream err;

  Tool() {
    applyHouseConventions(app);
    app.add_option("--config", config, "settings file")->required();
    app.add_option("--rate", rate, "[Hz] how often")->check(numberAtLeast(0.0));
    app.add_option("--fault", faults, "a fault, any number of times");
  }

  std::optional<int> parse(const std::vector<const char*>& args) {
    std::vector<const char*> argv(args.size() + 1, "hrvo-tool");
    std::copy(args.begin(), args.end(), argv.begin() + 1);
    return cli::parse(app, static_cast<int>(argv.size()), argv.data(), out, err);
  }
};

TEST(CommandLine, GoodArgumentsGoOn) {
  Tool tool;
  EXPECT_EQ(tool.parse({"--config", "a.yaml", "--rate", "2.5"}), std::nullopt);
  EXPECT_EQ(tool.config, "a.yaml");
  EXPECT_EQ(tool.rate, 2.5);
  EXPECT_EQ(tool.err.str(), "");
}

TEST(CommandLine, HelpGoesToStdoutWithExitZero) {
  Tool tool;
  EXPECT_EQ(tool.parse({"--help"}), 0);
  EXPECT_NE(tool.out.str().find("A tool for the tests."), std::string::npos) << tool.out.str();
  EXPECT_NE(tool.out.str().find("--rate FLOAT:>= 0"), std::string::npos) << tool.out.str();
  EXPECT_EQ(tool.err.str(), "");
}

TEST(CommandLine, BadArgumentsAreOneLineAndExitTwo) {
  const std::vector<std::pair<std::vector<const char*>, std::string>> cases = {
      {{"--config", "a.yaml", "--bogus"}, "unknown option '--bogus'"},
      {{"--config", "a.yaml", "extra"}, "unexpected argument 'extra'"},
      {{"--bogus", "1"}, "unknown option '--bogus'"},  // before the missing --config
      {{}, "--config is required"},
      {{"--config"}, "--config: missing value"},
      {{"--config", "a.yaml", "--rate", "-1"}, "--rate: expected a number >= 0 (got '-1')"},
      {{"--config", "a.yaml", "--rate", "fast"}, "--rate: expected a number >= 0 (got 'fast')"},
  };
  for (const auto& [args, what] : cases) {
    Tool tool;
    EXPECT_EQ(tool.parse(args), kExitBadArguments) << what;
    EXPECT_EQ(tool.err.str(), "hrvo-tool: " + what + " (hrvo-tool --help)\n");
    EXPECT_EQ(tool.out.str(), "");
  }
}

TEST(CommandLine, AnOptionGivenTwiceCountsTheLastTime) {
  Tool tool;
  EXPECT_EQ(
      tool.parse({"--config", "a.yaml", "--config", "b.yaml", "--fault", "x", "--fault", "y"}),
      std::nullopt);
  EXPECT_EQ(tool.config, "b.yaml");
  EXPECT_EQ(tool.faults, (std::vector<std::string>{"x", "y"}));
}

TEST(CommandLine, CommandsAreNamedWhenMissingOrUnknown) {
  for (const auto& [args, what] : std::vector<std::pair<std::vector<const char*>, std::string>>{
           {{"hrvo-tool"}, "missing command (run or soak)"},
           {{"hrvo-tool", "walk"}, "unknown command 'walk' (run or soak)"},
           {{"hrvo-tool", "run", "--bogus"}, "unknown option '--bogus'"}}) {
    CLI::App app{"Commands.", "hrvo-tool"};
    applyHouseConventions(app);
    app.require_subcommand(1);
    app.add_subcommand("run", "run once");
    app.add_subcommand("soak", "run long");
    std::ostringstream out;
    std::ostringstream err;
    EXPECT_EQ(parse(app, static_cast<int>(args.size()), args.data(), out, err), kExitBadArguments);
    EXPECT_EQ(err.str(), "hrvo-tool: " + what + " (hrvo-tool --help)\n");
  }
}

TEST(CommandLine, ReportBadArgumentKeepsToOneLine) {
  CLI::App app{"", "hrvo-tool"};
  std::ostringstream err;
  EXPECT_EQ(reportBadArgument(app, "--fault: expected A\nor B (got 'x')", err), kExitBadArguments);
  EXPECT_EQ(err.str(), "hrvo-tool: --fault: expected A or B (got 'x') (hrvo-tool --help)\n");
}

}  // namespace
}  // namespace hrvo::cli
