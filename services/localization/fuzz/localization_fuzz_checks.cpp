#include "localization_fuzz_checks.h"

#include <string_view>

#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/error.h"
#include "localization_config.h"

namespace hrvo::localization::fuzz {

hrvo::fuzz::Problem checkLocalizationConfigText(std::span<const std::uint8_t> input) {
  constexpr std::string_view kOrigin = "fuzz/localization.yaml";
  return hrvo::fuzz::checkLoad<config::ConfigError, dds::DdsConfigError>(kOrigin, [&] {
    (void)parseLocalizationSettings({reinterpret_cast<const char*>(input.data()), input.size()},
                                    std::string(kOrigin));
  });
}

std::vector<std::string> localizationConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/localization/four_corners.yaml")};
}

}  // namespace hrvo::localization::fuzz
