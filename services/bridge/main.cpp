// SPDX-License-Identifier: Apache-2.0
// hrvo-bridge: owns the robots' serial links and speaks the iRobot Open Interface.
// Usage: hrvo-bridge --help.

#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include "bridge_config.h"
#include "bridge_node.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/log/log.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "Owns the robots' serial links and speaks the iRobot Open Interface: WheelCommand "
      "and EmergencyStop in, RobotTelemetry and Health out. Exit status: 0 after "
      "SIGINT/SIGTERM (every robot stopped), 1 DDS or the event loop failed, 2 bad "
      "arguments or settings.",
      "hrvo-bridge"};
  hrvo::cli::applyHouseConventions(app);
  std::string config_path;
  std::string command_log;
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
  app.add_option("-c,--config", config_path, "settings file (config/bridge/bridge.yaml)")
      ->required();
  app.add_option("--command-log", command_log,
                 "CSV of every accepted WheelCommand, written at exit (latency end to end)");
  hrvo::cli::addLogLevelOption(app, log_level);
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return *exit_status;
  hrvo::log::configure("hrvo-bridge", log_level);

  hrvo::bridge::BridgeConfig config;
  try {
    config = hrvo::bridge::loadBridgeConfig(config_path);
    config.dds = hrvo::dds::applyEnvironment(config.dds);
  } catch (const std::exception& e) {
    std::cerr << "hrvo-bridge: " << e.what() << '\n';
    return hrvo::cli::kExitBadArguments;
  }

  // SIGTERM/SIGINT go to the loop's signalfd: block them before any thread (DDS) starts.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  try {
    hrvo::bridge::BridgeNode node(std::move(config), command_log);
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "hrvo-bridge: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-bridge", [&] { return run(argc, argv); });
}
