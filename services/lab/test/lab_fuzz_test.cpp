// SPDX-License-Identifier: Apache-2.0
// Seeded mutations of the shipped lab file and scenarios through the lab's loader and run plan:
// the same checks as the libFuzzer targets (fuzz/), fixed seeds.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hrvo/config/yaml_map.h"
#include "lab_config.h"
#include "lab_fuzz_checks.h"

namespace hrvo::lab::fuzz {
namespace {

TEST(LabFuzz, MutatedLabConfigLoadsOrThrowsAConfigError) {
  const hrvo::fuzz::Problem problem =
      hrvo::fuzz::runMutatedYaml(checkLabConfigText, labConfigSeeds(), 51, 1000);
  EXPECT_FALSE(problem) << *problem;
}

TEST(LabFuzz, MutatedScenariosGiveSettingsTheServicesAccept) {
  const hrvo::fuzz::Problem problem =
      hrvo::fuzz::runMutatedYaml(checkLabScenarioText, labScenarioSeeds(), 52, 1000);
  EXPECT_FALSE(problem) << *problem;
}

// Found by the fuzzer: a template name longer than the OS takes (ENAMETOOLONG) escaped the
// loader as std::filesystem::filesystem_error instead of a config error.
TEST(LabFuzzFindings, ATemplateNameTooLongIsAConfigError) {
  hrvo::fuzz::ScratchConfig scratch(HRVO_CONFIG_DIR, "lab");
  std::string text = hrvo::fuzz::readText(HRVO_CONFIG_DIR "/lab/lab.yaml");
  const std::string shipped = "../simulator/four_corners.yaml";
  const std::string name(300, 'x');
  ASSERT_NE(text.find(shipped), std::string::npos);
  text.replace(text.find(shipped), shipped.size(), name);
  const std::filesystem::path& file = scratch.write(text);
  try {
    (void)loadLabConfig(file);
    FAIL() << "no error";
  } catch (const config::ConfigError& error) {
    std::string expected = file.string();
    expected += ": templates.simulator: no such file (got '";
    expected += name.substr(0, 77);
    expected += "...')";
    EXPECT_EQ(error.what(), expected);
  }
}

// The lab scenario check on the shipped four_corners.yaml with `shipped` replaced by `given`.
hrvo::fuzz::Problem checkFourCornersWith(const std::string& shipped, const std::string& given) {
  std::string text = hrvo::fuzz::readText(HRVO_CONFIG_DIR "/scenarios/four_corners.yaml");
  const std::size_t at = text.find(shipped);
  if (at == std::string::npos) return "four_corners.yaml has no '" + shipped + "'";
  text.replace(at, shipped.size(), given);
  return checkLabScenarioText({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

// Found by the fuzzer in CI: wheel_base 1.26 passed the lab's plan and gave a bridge.yaml the
// bridge refused (it drives wheel bases of at most 1 m); the plan now refuses the scenario.
TEST(LabFuzzFindings, AWheelBaseTheBridgeRefusesIsRefusedByThePlan) {
  const hrvo::fuzz::Problem problem = checkFourCornersWith("wheel_base: 0.26", "wheel_base: 1.26");
  EXPECT_FALSE(problem) << *problem;
}

// Found while reading the plan against the loaders: a scenario name with a line break ended
// the settings files' header comment and its second line was read as a key.
TEST(LabFuzzFindings, AScenarioNameWithALineBreakStaysInTheHeaderComment) {
  const hrvo::fuzz::Problem problem =
      checkFourCornersWith("name: four_corners", R"(name: "four\ncorners: 1\r")");
  EXPECT_FALSE(problem) << *problem;
}

}  // namespace
}  // namespace hrvo::lab::fuzz
