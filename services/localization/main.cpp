// SPDX-License-Identifier: Apache-2.0
// hrvo-localization: camera frames -> AprilTags -> floor poses -> Kalman filters -> RobotState.
// Usage: hrvo-localization --config localization.yaml
#include <atomic>
#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "hrvo/base/guarded_main.h"
#include "localization_config.h"
#include "localization_node.h"

namespace {

std::atomic<bool> g_stop{false};

void requestStop(int /*signal*/) { g_stop.store(true); }

constexpr const char* kUsage = "usage: hrvo-localization --config localization.yaml\n";

int run(int argc, char** argv) {
  std::string config_path;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (flag == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else {
      std::cerr << "hrvo-localization: unknown option or missing value '" << flag << "'\n"
                << kUsage;
      return 2;
    }
  }
  if (config_path.empty()) {
    std::cerr << "hrvo-localization: --config is required\n" << kUsage;
    return 2;
  }

  hrvo::localization::LocalizationSettings settings;
  try {
    settings = hrvo::localization::loadLocalizationSettings(config_path);
    settings.dds = hrvo::dds::applyEnvironment(settings.dds);
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  try {
    hrvo::localization::LocalizationNode node(settings);
    std::cout << "hrvo-localization: " << settings.core.tags.size() << " tags on DDS domain "
              << settings.dds.domain_id << " (" << settings.dds.profile << ")" << std::endl;
    node.run(g_stop);
    std::cout << "hrvo-localization: " << node.summary() << std::endl;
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
