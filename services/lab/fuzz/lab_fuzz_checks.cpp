#include "lab_fuzz_checks.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>

#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/error.h"
#include "lab_config.h"

namespace hrvo::lab::fuzz {
namespace {

using hrvo::fuzz::Problem;

Problem problem(std::string_view what, const std::string& detail) {
  std::string text(what);
  text += ": ";
  text += detail;
  return text;
}

}  // namespace

Problem checkLabConfigText(std::span<const std::uint8_t> input) {
  static hrvo::fuzz::ScratchConfig scratch(HRVO_CONFIG_DIR, "lab");
  const std::filesystem::path& file =
      scratch.write({reinterpret_cast<const char*>(input.data()), input.size()});
  std::optional<LabConfig> lab;
  if (Problem p = hrvo::fuzz::checkLoad<config::ConfigError, dds::DdsConfigError>(
          file.string(), [&] { lab = loadLabConfig(file); })) {
    return p;
  }
  if (!lab) return std::nullopt;
  for (const double positive : {lab->startup_timeout, lab->shutdown_timeout,
                                lab->progress_period, lab->figure_disc_period}) {
    if (!(std::isfinite(positive) && positive > 0.0)) {
      return problem("loaded a period or timeout that is not > 0", std::to_string(positive));
    }
  }
  for (const std::filesystem::path& path : {lab->simulator_template, lab->localization_template,
                                            lab->bridge_template, lab->agent_template}) {
    if (!path.empty() && !path.is_absolute()) {
      return problem("loaded a template path that is not absolute", path.string());
    }
  }
  return std::nullopt;
}

std::vector<std::string> labConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/lab/lab.yaml")};
}

}  // namespace hrvo::lab::fuzz
