#include "simulator_fuzz_checks.h"

#include <optional>
#include <string_view>

#include "hrvo/dds/error.h"
#include "simulator_config.h"

namespace hrvo::simulator::fuzz {

hrvo::fuzz::Problem checkSimulatorConfigText(std::span<const std::uint8_t> input) {
  constexpr std::string_view kOrigin = "fuzz/simulator.yaml";
  return hrvo::fuzz::checkLoad<SimulatorConfigError, dds::DdsConfigError>(kOrigin, [&] {
    (void)parseSimulatorConfig({reinterpret_cast<const char*>(input.data()), input.size()},
                               std::string(kOrigin), HRVO_CONFIG_DIR "/simulator");
  });
}

std::vector<std::string> simulatorConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/simulator/four_corners.yaml"),
          hrvo::fuzz::readText(HRVO_CONFIG_DIR "/simulator/lab_hd.yaml")};
}

}  // namespace hrvo::simulator::fuzz
