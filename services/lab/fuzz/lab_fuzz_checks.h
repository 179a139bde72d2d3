#pragma once

// Fuzz checks of hrvo-lab's settings, shared by the seeded random test (test/lab_fuzz_test.cpp)
// and the libFuzzer target (fuzz/lab_config_fuzz.cpp).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hrvo/fuzz/checks.h"

namespace hrvo::lab::fuzz {

/// The input is the text of a lab YAML: loadLabConfig() returns a config that keeps its rules
/// (finite positive timeouts, absolute template paths) or throws config::ConfigError /
/// dds::DdsConfigError naming the file.
hrvo::fuzz::Problem checkLabConfigText(std::span<const std::uint8_t> input);

/// config/lab/lab.yaml.
std::vector<std::string> labConfigSeeds();

}  // namespace hrvo::lab::fuzz
