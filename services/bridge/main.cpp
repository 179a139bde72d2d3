// SPDX-License-Identifier: Apache-2.0
// hrvo-bridge: owns the robots' serial links and speaks the iRobot Open Interface.
// Usage: hrvo-bridge --config <bridge.yaml> [--command-log OUT.csv]

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "bridge_config.h"
#include "bridge_node.h"
#include "hrvo/base/guarded_main.h"

namespace {

int run(int argc, char** argv) {
  std::string config_path;
  std::string command_log;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--config" || arg == "-c") && i + 1 < argc) {
      config_path = argv[++i];
    } else if (arg == "--command-log" && i + 1 < argc) {
      command_log = argv[++i];
    } else if (arg == "--help" || arg == "-h") {
      std::cout << "usage: hrvo-bridge --config <bridge.yaml> [--command-log OUT.csv]\n";
      return 0;
    } else {
      std::cerr << "hrvo-bridge: unknown argument '" << arg
                << "' (usage: hrvo-bridge --config <bridge.yaml>)\n";
      return 2;
    }
  }
  if (config_path.empty()) {
    std::cerr << "hrvo-bridge: missing --config <bridge.yaml>\n";
    return 2;
  }

  hrvo::bridge::BridgeConfig config;
  try {
    config = hrvo::bridge::loadBridgeConfig(config_path);
    config.dds = hrvo::dds::applyEnvironment(config.dds);
  } catch (const std::exception& e) {
    std::cerr << "hrvo-bridge: " << e.what() << '\n';
    return 2;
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
