// SPDX-License-Identifier: Apache-2.0
#pragma once

// The conventions every hrvo executable's command line follows (CLI11; hrvo-ctl is the model):
// -h/--help prints the usage on stdout and exits 0; a bad argument is one line on stderr,
// "<program>: <what is wrong> (<program> --help)", and exit status kExitBadArguments.

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

namespace hrvo::cli {

/// Exit status after a bad argument or bad input it names (a settings or scenario file that does
/// not load): nothing was started. Every hrvo executable's one status for both.
inline constexpr int kExitBadArguments = 2;

/// Call on a new app before adding options: an option given twice counts once, the last time
/// (as the hand-written parsers before CLI11 did). Options that take many values keep them all.
void applyHouseConventions(CLI::App& app);

/// Parses the command line into `app`. Returns nullopt when the program is to go on, or the status
/// to exit with at once: 0 after --help (the usage on `out`), kExitBadArguments after a bad
/// argument (its one line on `err`).
std::optional<int> parse(CLI::App& app, int argc, const char* const* argv,
                         std::ostream& out = std::cout, std::ostream& err = std::cerr);

/// A bad argument the program found itself after parse() (a value only it can judge): the same one
/// line on `err`. Returns kExitBadArguments.
int reportBadArgument(const CLI::App& app, std::string_view what, std::ostream& err = std::cerr);

/// What a CLI11 parse error says, in the words of that one line: "unknown option '--x'",
/// "--config: missing value", "--config is required", a validator's "--rate: expected ...".
std::string describeError(const CLI::ParseError& error, const CLI::App& app);

}  // namespace hrvo::cli
