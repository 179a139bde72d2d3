// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hrvo/fuzz/checks.h"
#include "hrvo/fuzz/fuzz_input.h"
#include "hrvo/fuzz/yaml_mutator.h"

namespace hrvo::fuzz {
namespace {

TEST(FuzzInput, ExhaustedInputReadsZero) {
  const std::vector<std::uint8_t> bytes = {7};
  FuzzInput in(bytes);
  EXPECT_EQ(in.byte(), 7);
  EXPECT_TRUE(in.empty());
  EXPECT_EQ(in.u64(), 0U);
  EXPECT_EQ(in.index(5), 0U);
}

TEST(FuzzInput, NumbersAreOftenHostile) {
  const std::vector<std::uint8_t> bytes = {128, 129, 130, 0, 0, 0};
  FuzzInput in(bytes);
  EXPECT_TRUE(std::isnan(in.number(0.0, 1.0)));
  EXPECT_EQ(in.number(0.0, 1.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(in.number(0.0, 1.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(in.number(2.0, 3.0), 2.0);  // typical: low + (high - low) * 0
}

TEST(ConfigMessage, OneLineNamingTheFile) {
  EXPECT_EQ(checkConfigMessage("a.yaml: x: must be > 0 (got '-1')", "a.yaml"), std::nullopt);
  EXPECT_TRUE(checkConfigMessage("x: must be > 0", "a.yaml"));
  EXPECT_TRUE(checkConfigMessage("a.yaml: ", "a.yaml"));
  EXPECT_TRUE(checkConfigMessage("a.yaml: x\ny", "a.yaml"));
}

TEST(CheckLoad, OnlyTheAcceptedTypeIsFine) {
  const auto throws_range = [] { throw std::range_error("a.yaml: x: bad"); };
  EXPECT_EQ(checkLoad<std::range_error>("a.yaml", throws_range), std::nullopt);
  EXPECT_TRUE(checkLoad<std::logic_error>("a.yaml", throws_range));
  EXPECT_TRUE(checkLoad<std::range_error>("a.yaml", [] { throw 3; }));
  EXPECT_EQ(checkLoad<std::range_error>("a.yaml", [] {}), std::nullopt);
}

TEST(MutateYaml, SameBytesSameText) {
  const std::vector<std::uint8_t> bytes = {3, 1, 0, 2, 9, 200, 5, 7, 1, 1, 4};
  FuzzInput a(bytes);
  FuzzInput b(bytes);
  const std::string seed = "a: 1\nb:\n  - c: 2\n";
  EXPECT_EQ(mutateYaml(seed, a), mutateYaml(seed, b));
}

TEST(RunRandomInputs, ReportsTheFirstProblem) {
  const Check fails_on_long = [](std::span<const std::uint8_t> input) -> Problem {
    if (input.size() > 3) return std::string("long");
    return std::nullopt;
  };
  const Problem problem = runRandomInputs(fails_on_long, 1, 100, 10);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find(": long"), std::string::npos);
}

}  // namespace
}  // namespace hrvo::fuzz
