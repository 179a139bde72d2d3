// SPDX-License-Identifier: Apache-2.0
// hrvo-localization: camera frames -> AprilTags -> floor poses -> Kalman filters -> RobotState.
// Usage: hrvo-localization --help.
#include <atomic>
#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/log/log.h"
#include "localization_config.h"
#include "localization_node.h"

namespace {

std::atomic<bool> g_stop{false};

void requestStop(int /*signal*/) { g_stop.store(true); }

int run(int argc, char** argv) {
  CLI::App app{
      "The lab's ceiling camera to RobotState: AprilTags, a floor pose per tag, a Kalman "
      "filter per robot, Health. Exit status: 0 after SIGINT/SIGTERM or at the end of a "
      "replayed file, 1 DDS or the frame source failed, 2 bad arguments or settings.",
      "hrvo-localization"};
  hrvo::cli::applyHouseConventions(app);
  std::string config_path;
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
  app.add_option("--config", config_path, "settings file (config/localization/*.yaml)")->required();
  hrvo::cli::addLogLevelOption(app, log_level);
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return *exit_status;
  hrvo::log::configure("hrvo-localization", log_level);

  hrvo::localization::LocalizationSettings settings;
  try {
    settings = hrvo::localization::loadLocalizationSettings(config_path);
    settings.dds = hrvo::dds::applyEnvironment(settings.dds);
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return hrvo::cli::kExitBadArguments;
  }

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  try {
    hrvo::localization::LocalizationNode node(settings);
    hrvo::log::info(std::to_string(settings.core.tags.size()) + " tags on DDS domain " +
                    std::to_string(settings.dds.domain_id) + " (" + settings.dds.profile + ")");
    node.run(g_stop);
    hrvo::log::info(node.summary());
  } catch (const std::exception& error) {
    std::cerr << "hrvo-localization: " << error.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-localization", [&] { return run(argc, argv); });
}
