// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>

#include "hrvo/dds/participant_config.h"

namespace hrvo::ctl {

/// Where the systemd deployment installs hrvo-ctl's settings (config/ctl/ctl.yaml).
inline const std::filesystem::path kInstalledConfig = "/etc/hrvo/ctl/ctl.yaml";

/// hrvo-ctl's settings file: only its DDS participant (`dds`, as every service's; the shipped file
/// is secured under the `operator` identity, which may write Goal and EmergencyStop and read every
/// topic).
struct CtlConfig {
  dds::ParticipantConfig dds;
};

/// @throws config::ConfigError naming file, key and value
CtlConfig loadCtlConfig(const std::filesystem::path& file);

}  // namespace hrvo::ctl
