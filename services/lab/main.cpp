// SPDX-License-Identifier: Apache-2.0
// hrvo-lab: runs a scenario through the whole simulated lab (services/lab/README.md).

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "hrvo/base/guarded_main.h"
#include "hrvo/config/yaml_map.h"
#include "lab_plan.h"
#include "lab_runner.h"

namespace {

constexpr const char* kUsage =
    "usage: hrvo-lab run SCENARIO.yaml --out DIR [--config LAB.yaml] [--bin-dir DIR]\n"
    "                [--fault SPEC]... [--kill-agent ROBOT:T]... [--prefix SERVICE='CMD ...']...\n"
    "                [--agent-prefix 'CMD ...'] [--domain N] [--secure] [--quiet]\n"
    "       hrvo-lab soak SCENARIO.yaml --out DIR [--duration S] [--sample-period S] [...]\n"
    "  Starts the simulator, localization, the bridge and one agent per robot, publishes the\n"
    "  goals once all are up, and writes DIR/trace.csv, DIR/metrics.json and DIR/trace.png.\n"
    "  --fault SPEC        passed to hrvo-simulator (link_drop:ROBOT:START:DURATION,\n"
    "                      camera_stall:START:DURATION, tag_hidden:ROBOT:START:DURATION,\n"
    "                      ...; times in mission seconds)\n"
    "  --kill-agent ROBOT:T  SIGKILL robot ROBOT's agent T s into the mission\n"
    "  --prefix SERVICE=CMD  run SERVICE's processes as CMD... hrvo-SERVICE ...; SERVICE is\n"
    "                      simulator, localization, bridge, agent or all; in CMD {id} = the\n"
    "                      robot id, {name} = the process name, {out} = the output directory\n"
    "  --agent-prefix CMD  the same as --prefix agent=CMD\n"
    "  --secure            DDS Security on (identities made under DIR/security unless the lab\n"
    "                      file's security.dir names a lab's own)\n"
    "  soak: the robots shuttle between start and goal for S s of mission time (default\n"
    "  1800); DIR/soak.json: memory of every process (every --sample-period s, default 10),\n"
    "  every service's Health counters, goals reached, collisions. Exit 0: no collision and\n"
    "  every process stopped cleanly.\n"
    "Exit status: 0 all robots arrived without collision and every process stopped cleanly,\n"
    "1 the run failed, 2 bad input (one line; nothing started), 130 interrupted.\n";

/// Bad input: one line, exit status 2 (`hrvo-lab --help` gives the usage).
[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "hrvo-lab: %s\n", message.c_str());
  std::exit(hrvo::lab::kExitBadInput);
}

int run(int argc, char** argv) {
  hrvo::lab::LabOptions options;
  options.config = HRVO_LAB_DEFAULT_CONFIG;
  if (argc < 2 || std::string_view(argv[1]) == "--help" || std::string_view(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? hrvo::lab::kExitBadInput : 0;
  }
  const std::string_view command = argv[1];
  if (command != "run" && command != "soak") {
    fail("unknown command '" + std::string(command) + "'");
  }
  if (command == "soak") options.soak_duration = 1800.0;
  for (int i = 2; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--quiet") {
      options.quiet = true;
      continue;
    }
    if (flag == "--secure") {
      options.secure = true;
      continue;
    }
    if (!flag.starts_with("--")) {
      if (!options.scenario.empty()) fail("one scenario only (got '" + std::string(flag) + "')");
      options.scenario = flag;
      continue;
    }
    if (i + 1 >= argc) fail(std::string(flag) + ": missing value");
    const std::string value = argv[++i];
    if (flag == "--out") {
      options.out_dir = value;
    } else if (flag == "--config") {
      options.config = value;
    } else if (flag == "--bin-dir") {
      options.bin_dir = value;
    } else if (flag == "--fault") {
      try {
        // Its form now; the robot it names once the scenario is read (requireLabScene).
        (void)hrvo::lab::parseLabFault(value);
      } catch (const hrvo::config::ConfigError& error) {
        fail(error.what());
      }
      options.simulator_faults.push_back(value);
    } else if (flag == "--kill-agent") {
      int robot = 0;
      double at = 0.0;
      char extra = 0;
      if (std::sscanf(value.c_str(), "%d:%lf%c", &robot, &at, &extra) != 2 || !(at >= 0.0) ||
          !std::isfinite(at)) {
        fail("--kill-agent: expected ROBOT:SECONDS (got '" + value + "')");
      }
      options.kill_agents.emplace_back(robot, at);
    } else if (flag == "--agent-prefix" || flag == "--prefix") {
      const std::size_t equals = value.find('=');
      const bool agent_only = flag == "--agent-prefix";
      const std::string service = agent_only ? "agent" : value.substr(0, equals);
      const std::string wrapper = agent_only ? value : value.substr(equals + 1);
      if (!agent_only && equals == std::string::npos) {
        fail("--prefix: expected SERVICE=CMD (got '" + value + "')");
      }
      std::vector<std::string> words;
      std::istringstream split(wrapper);
      for (std::string word; split >> word;) words.push_back(word);
      if (words.empty()) fail(std::string(flag) + ": empty command (got '" + value + "')");
      bool known = false;
      for (const char* name : hrvo::lab::kPrefixableServices) {
        if (service == name || service == "all") {
          options.prefixes[name] = words;
          known = true;
        }
      }
      if (!known) {
        fail("--prefix: unknown service '" + service +
             "' (simulator, localization, bridge, agent or all)");
      }
    } else if ((flag == "--duration" || flag == "--sample-period") && command == "soak") {
      char* end = nullptr;
      const double seconds = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !(seconds > 0.0) || seconds > 1e6) {
        fail(std::string(flag) + ": expected seconds in (0, 1e6] (got '" + value + "')");
      }
      (flag == "--duration" ? *options.soak_duration : options.soak_sample_period) = seconds;
    } else if (flag == "--domain") {
      char* end = nullptr;
      const long domain = std::strtol(value.c_str(), &end, 10);
      if (end == value.c_str() || *end != '\0' || domain < 0 || domain > 232) {
        fail("--domain: expected an integer in [0, 232] (got '" + value + "')");
      }
      options.domain_id = static_cast<int>(domain);
    } else {
      fail("unknown option '" + std::string(flag) + "'");
    }
  }
  if (options.scenario.empty()) fail("missing SCENARIO.yaml");
  if (options.out_dir.empty()) fail("missing --out DIR");

  // Signals go to the launcher's signalfd: block them before any thread (DDS) starts.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGCHLD);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return hrvo::lab::runLab(options);
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-lab", [&] { return run(argc, argv); });
}
