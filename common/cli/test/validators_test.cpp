// SPDX-License-Identifier: Apache-2.0
#include "hrvo/cli/validators.h"

#include <gtest/gtest.h>

namespace hrvo::cli {
namespace {

/// What the validator says of `text` ("" = accepted) and the text it leaves for CLI11.
std::pair<std::string, std::string> check(const CLI::Validator& validator, std::string text) {
  const std::string message = validator(text);
  return {message, text};
}

TEST(Validators, NumberAtLeastSaysItsBoundInWords) {
  const CLI::Validator at_least_zero = numberAtLeast(0.0);
  EXPECT_EQ(check(at_least_zero, "0").first, "");
  EXPECT_EQ(check(at_least_zero, "2.5").first, "");
  EXPECT_EQ(check(at_least_zero, "-1").first, "expected a number >= 0 (got '-1')");
  EXPECT_EQ(at_least_zero.get_description(), ">= 0");
}

TEST(Validators, NumberAboveExcludesItsBound) {
  EXPECT_EQ(check(numberAbove(0.0), "0").first, "expected a number > 0 (got '0')");
  EXPECT_EQ(check(numberAbove(0.0), "1e-9").first, "");
}

TEST(Validators, IntervalsUseTheConfigLoadersNotation) {
  EXPECT_EQ(check(numberIn(0.0, 5.0), "5").first, "");
  EXPECT_EQ(check(numberIn(0.0, 5.0), "5.5").first, "expected a number in [0, 5] (got '5.5')");
  EXPECT_EQ(check(numberAboveAtMost(0.0, 100.0), "0").first,
            "expected a number in (0, 100] (got '0')");
  EXPECT_EQ(check(numberAboveAtMost(0.0, 1e6), "2e6").first,
            "expected a number in (0, 1000000] (got '2e6')");
  EXPECT_EQ(check(numberAboveAtMost(0.5, 2.25), "3").first,
            "expected a number in (0.5, 2.25] (got '3')");
}

TEST(Validators, NumbersMustBeFiniteDecimals) {
  const CLI::Validator any = numberAtLeast(-1e300);
  for (const char* text : {"nan", "inf", "-inf", "abc", "1x", "", " 1", "+1", "0x10"}) {
    EXPECT_NE(check(any, text).first, "") << text;
  }
  EXPECT_EQ(check(any, "1e3").first, "");
  EXPECT_EQ(check(finiteNumber(), "-1e300").first, "");
  EXPECT_EQ(check(finiteNumber(), "nan").first, "expected a finite number (got 'nan')");
}

TEST(Validators, IntegersAreDecimalAndHandedOnAsRead) {
  const CLI::Validator domain = integerIn(0, 232);
  EXPECT_EQ(check(domain, "233").first, "expected an integer in [0, 232] (got '233')");
  EXPECT_EQ(check(domain, "1.5").first, "expected an integer in [0, 232] (got '1.5')");
  EXPECT_EQ(check(domain, "-1").first, "expected an integer in [0, 232] (got '-1')");
  // CLI11 alone would read a leading zero as octal (010 = 8).
  EXPECT_EQ(check(domain, "010"), std::make_pair(std::string(), std::string("10")));
  EXPECT_EQ(domain.get_description(), "[0, 232]");
}

TEST(Validators, NonNegativeIntegerRefusesAMinusSign) {
  EXPECT_EQ(check(nonNegativeInteger(), "-3").first, "expected a non-negative integer (got '-3')");
  EXPECT_EQ(check(nonNegativeInteger(), "18446744073709551615").first, "");
  EXPECT_EQ(check(nonNegativeInteger(), "18446744073709551616").first,
            "expected a non-negative integer (got '18446744073709551616')");
}

TEST(Validators, OneOfListsTheChoices) {
  const CLI::Validator mode = oneOf({"hrvo", "rvo", "vo"});
  EXPECT_EQ(check(mode, "rvo").first, "");
  EXPECT_EQ(check(mode, "orca").first, "expected hrvo, rvo or vo (got 'orca')");
  EXPECT_EQ(check(oneOf({"a", "b"}), "c").first, "expected a or b (got 'c')");
  EXPECT_EQ(mode.get_description(), "hrvo|rvo|vo");
}

}  // namespace
}  // namespace hrvo::cli
