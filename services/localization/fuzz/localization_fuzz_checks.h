#pragma once

// Fuzz checks of hrvo-localization, shared by the seeded random test (test/localization_fuzz_test.cpp)
// and the libFuzzer target (fuzz/localization_config_fuzz.cpp).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hrvo/fuzz/checks.h"

namespace hrvo::localization::fuzz {

/// The input is the text of a localization YAML: parseLocalizationSettings() returns or throws
/// config::ConfigError / dds::DdsConfigError naming the file; nothing else.
hrvo::fuzz::Problem checkLocalizationConfigText(std::span<const std::uint8_t> input);

/// config/localization/four_corners.yaml.
std::vector<std::string> localizationConfigSeeds();

}  // namespace hrvo::localization::fuzz
