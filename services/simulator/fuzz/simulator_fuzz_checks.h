#pragma once

// Fuzz checks of hrvo-simulator, shared by the seeded random test (test/simulator_fuzz_test.cpp)
// and the libFuzzer target (fuzz/simulator_config_fuzz.cpp).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hrvo/fuzz/checks.h"

namespace hrvo::simulator::fuzz {

/// The input is the text of a simulator YAML: parseSimulatorConfig() returns or throws
/// SimulatorConfigError / dds::DdsConfigError naming the file; nothing else.
hrvo::fuzz::Problem checkSimulatorConfigText(std::span<const std::uint8_t> input);

/// config/simulator/*.yaml.
std::vector<std::string> simulatorConfigSeeds();

}  // namespace hrvo::simulator::fuzz
