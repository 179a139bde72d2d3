// SPDX-License-Identifier: Apache-2.0
// hrvo-agent: one robot's HRVO agent. Usage: hrvo-agent --help.
#include <atomic>
#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include "agent_config.h"
#include "agent_node.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/cli/validators.h"
#include "hrvo/log/log.h"

namespace {

std::atomic<bool> g_stop{false};

void requestStop(int /*signal*/) { g_stop.store(true); }

int run(int argc, char** argv) {
  CLI::App app{
      "One robot's HRVO agent: reads every RobotState, its own Goal and the "
      "EmergencyStop over DDS, writes its WheelCommand and Health. Exit status: 0 after "
      "SIGINT/SIGTERM, 1 DDS failed, 2 bad arguments or settings.",
      "hrvo-agent"};
  hrvo::cli::applyHouseConventions(app);
  int robot_id = 0;
  std::string config_path;
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
  app.add_option("--robot-id", robot_id, "the robot this agent drives")
      ->required()
      ->check(hrvo::cli::integerIn(0, 1000000));
  app.add_option("--config", config_path, "settings file (config/agent/agent.yaml)")->required();
  hrvo::cli::addLogLevelOption(app, log_level);
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return *exit_status;
  hrvo::log::configure("hrvo-agent", log_level);

  hrvo::agent::AgentSettings settings;
  try {
    settings = hrvo::agent::loadAgentSettings(config_path, robot_id);
    settings.dds = hrvo::dds::applyEnvironment(settings.dds);
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return hrvo::cli::kExitBadArguments;
  }

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  try {
    hrvo::agent::AgentNode node(settings);
    hrvo::log::info("robot " + std::to_string(robot_id) + " on DDS domain " +
                    std::to_string(settings.dds.domain_id) + " (" + settings.dds.profile + ")");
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
