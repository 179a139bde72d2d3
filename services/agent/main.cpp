// SPDX-License-Identifier: Apache-2.0
// hrvo-agent: one robot's HRVO agent. Usage: hrvo-agent --robot-id N --config agent.yaml
#include <atomic>
#include <csignal>
#include <optional>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "agent_config.h"
#include "agent_node.h"
#include "hrvo/base/guarded_main.h"

namespace {

std::atomic<bool> g_stop{false};

void requestStop(int /*signal*/) { g_stop.store(true); }

constexpr const char* kUsage = "usage: hrvo-agent --robot-id N --config agent.yaml\n";

int run(int argc, char** argv) {
  std::string config_path;
  std::optional<int> robot_id;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "hrvo-agent: " << flag << ": missing value\n" << kUsage;
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--config") {
      config_path = value;
    } else if (flag == "--robot-id") {
      char* end = nullptr;
      const long id = std::strtol(value.c_str(), &end, 10);
      if (end == value.c_str() || *end != '\0' || id < 0 || id > 1000000) {
        std::cerr << "hrvo-agent: --robot-id: expected a non-negative integer (got '" << value
                  << "')\n";
        return 2;
      }
      robot_id = static_cast<int>(id);
    } else {
      std::cerr << "hrvo-agent: unknown option '" << flag << "'\n" << kUsage;
      return 2;
    }
  }
  if (!robot_id || config_path.empty()) {
    std::cerr << "hrvo-agent: --robot-id and --config are required\n" << kUsage;
    return 2;
  }

  hrvo::agent::AgentSettings settings;
  try {
    settings = hrvo::agent::loadAgentSettings(config_path, *robot_id);
    settings.dds = hrvo::dds::applyEnvironment(settings.dds);
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  try {
    hrvo::agent::AgentNode node(settings);
    std::cout << "hrvo-agent: robot " << *robot_id << " on DDS domain " << settings.dds.domain_id
              << " (" << settings.dds.profile << ")" << std::endl;
    node.run(g_stop);
  } catch (const std::exception& error) {
    std::cerr << "hrvo-agent: " << error.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-agent", [&] { return run(argc, argv); });
}
