// SPDX-License-Identifier: Apache-2.0
#include "lab_config.h"

#include <optional>
#include <system_error>

#include "hrvo/config/yaml_map.h"

namespace hrvo::lab {
namespace {

std::filesystem::path existingFile(const config::YamlMap& map, std::string_view key) {
  const std::filesystem::path path = map.baseDirectory() / map.string(key);
  // The error_code overload: a name the OS refuses (too long, say) is "no such file", not a
  // std::filesystem::filesystem_error that escapes the config error.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) map.fail(key, "no such file");
  return std::filesystem::absolute(path);
}

}  // namespace

LabConfig loadLabConfig(const std::filesystem::path& file) {
  const config::YamlMap root = config::YamlMap::loadFile(file);
  LabConfig lab;
  lab.dds = dds::readParticipantConfig(root.map("dds"));
  lab.dds.profiles_file = std::filesystem::absolute(lab.dds.profiles_file);
  if (lab.dds.security.enabled) {
    root.map("dds").fail("security",
                         "the lab sets security at the top level (each service has its own "
                         "identity): use security: {enabled, dir, tool}");
  }
  if (const std::optional<config::YamlMap> security = root.optionalMap("security")) {
    lab.security.enabled = security->boolean("enabled", false);
    if (security->has("dir")) {
      lab.security.dir =
          std::filesystem::absolute(security->baseDirectory() / security->string("dir"));
    }
    // Off, the tool need not exist (installed configs, no source tree).
    if (lab.security.enabled) {
      lab.security.tool = existingFile(*security, "tool");
    } else if (security->has("tool")) {
      lab.security.tool =
          std::filesystem::absolute(security->baseDirectory() / security->string("tool"));
    }
  }
  const config::YamlMap templates = root.map("templates");
  lab.simulator_template = existingFile(templates, "simulator");
  lab.localization_template = existingFile(templates, "localization");
  lab.bridge_template = existingFile(templates, "bridge");
  lab.agent_template = existingFile(templates, "agent");
  lab.startup_timeout = root.positive("startup_timeout", lab.startup_timeout);
  lab.shutdown_timeout = root.positive("shutdown_timeout", lab.shutdown_timeout);
  lab.progress_period = root.positive("progress_period", lab.progress_period);
  lab.health_silence = root.positive("health_silence", lab.health_silence);
  lab.telemetry_stale = root.positive("telemetry_stale", lab.telemetry_stale);
  lab.figure_disc_period = root.positive("figure_disc_period", lab.figure_disc_period);
  root.finish();
  return lab;
}

}  // namespace hrvo::lab
