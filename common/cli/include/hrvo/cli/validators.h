// SPDX-License-Identifier: Apache-2.0
#pragma once

// Checks of option values that say their rule in words: "expected a number >= 0 (got '-1')",
// which CLI11 reports after the option's name ("--latency: expected ..."). Numbers are read as
// std::from_chars reads them: decimal, no leading '+' or blanks, finite.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace hrvo::cli {

/// Any finite number (a coordinate).
CLI::Validator finiteNumber();
/// A number >= min.
CLI::Validator numberAtLeast(double min);
/// A number > min.
CLI::Validator numberAbove(double min);
/// A number in [min, max].
CLI::Validator numberIn(double min, double max);
/// A number in (min, max].
CLI::Validator numberAboveAtMost(double min, double max);
/// An integer in [min, max].
CLI::Validator integerIn(long long min, long long max);
/// An integer from 0 to the largest std::uint64_t.
CLI::Validator nonNegativeInteger();
/// One of `names`, said as "expected hrvo, rvo or vo".
CLI::Validator oneOf(std::vector<std::string> names);

}  // namespace hrvo::cli
