// SPDX-License-Identifier: Apache-2.0
#include "ctl_config.h"

#include "hrvo/config/yaml_map.h"

namespace hrvo::ctl {

CtlConfig loadCtlConfig(const std::filesystem::path& file) {
  const config::YamlMap root = config::YamlMap::loadFile(file);
  CtlConfig config;
  config.dds = dds::readParticipantConfig(root.map("dds"));
  root.finish();
  return config;
}

}  // namespace hrvo::ctl
