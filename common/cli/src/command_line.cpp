// SPDX-License-Identifier: Apache-2.0
#include "hrvo/cli/command_line.h"

#include <algorithm>
#include <vector>

namespace hrvo::cli {
namespace {

/// "run or soak".
std::string subcommandNames(const CLI::App& app) {
  const std::vector<const CLI::App*> subcommands = app.get_subcommands({});
  std::string names;
  for (std::size_t i = 0; i < subcommands.size(); ++i) {
    if (i > 0) names += i + 1 == subcommands.size() ? " or " : ", ";
    names += subcommands[i]->get_name();
  }
  return names;
}

/// One line, whatever the message holds: line breaks shown as spaces (as guardedMain does).
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

}  // namespace

void applyHouseConventions(CLI::App& app) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

std::string describeError(const CLI::ParseError& error, const CLI::App& app) {
  const bool wants_subcommand =
      app.get_require_subcommand_min() > 0 && app.get_subcommands().empty();
  if (wants_subcommand && (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr ||
                           dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr)) {
    const std::vector<std::string> left = app.remaining(true);
    if (left.empty()) return "missing command (" + subcommandNames(app) + ")";
    return "unknown command '" + left.front() + "' (" + subcommandNames(app) + ")";
  }
  // A word CLI11 could not place goes first (CLI11 checks required options before it): a typo
  // in an option's name is what to fix, not the option it then seems to lack.
  if (const std::vector<std::string> left = app.remaining(true); !left.empty()) {
    const std::string& word = left.front();
    return (word.rfind('-', 0) == 0 ? "unknown option '" : "unexpected argument '") + word + "'";
  }
  std::string what = error.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr) {
    // CLI11 says "--config: 1 required TEXT missing".
    const std::size_t colon = what.find(": ");
    const std::string_view tail = " missing";
    if (colon != std::string::npos && what.size() > tail.size() &&
        what.compare(what.size() - tail.size(), tail.size(), tail) == 0) {
      return what.substr(0, colon) + ": missing value";
    }
  }
  return what;
}

int reportBadArgument(const CLI::App& app, std::string_view what, std::ostream& err) {
  const std::string& program = app.get_name();
  err << program << ": " << oneLine(std::string(what)) << " (" << program << " --help)\n";
  return kExitBadArguments;
}

std::optional<int> parse(CLI::App& app, int argc, const char* const* argv, std::ostream& out,
                         std::ostream& err) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error, out, err);  // --help
    return reportBadArgument(app, describeError(error, app), err);
  }
  return std::nullopt;
}

}  // namespace hrvo::cli
