// Seeded mutations of the shipped localization file through its loader: the same check as the
// libFuzzer target (fuzz/), fixed seed.
#include <gtest/gtest.h>

#include "localization_fuzz_checks.h"

namespace hrvo::localization::fuzz {
namespace {

TEST(LocalizationFuzz, MutatedConfigLoadsOrThrowsAConfigError) {
  const hrvo::fuzz::Problem problem =
      hrvo::fuzz::runMutatedYaml(checkLocalizationConfigText, localizationConfigSeeds(), 41, 2000);
  EXPECT_FALSE(problem) << *problem;
}

}  // namespace
}  // namespace hrvo::localization::fuzz
