// SPDX-License-Identifier: Apache-2.0
// hrvo-lab: runs a scenario through the whole simulated lab (services/lab/README.md).

#include <charconv>
#include <cmath>
#include <csignal>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/cli/validators.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/log/log.h"
#include "hrvo/sys/install_layout.h"
#include "lab_plan.h"
#include "lab_runner.h"
#include "lab_staging.h"

namespace {

namespace lab = hrvo::lab;
using Prefixes = std::map<std::string, std::vector<std::string>>;

/// --kill-agent ROBOT:SECONDS: a robot id and a mission time >= 0.
std::optional<std::pair<int, double>> parseKillAgent(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) return std::nullopt;
  int robot = 0;
  double at = 0.0;
  const char* end = text.data() + text.size();
  const auto robot_read = std::from_chars(text.data(), text.data() + colon, robot);
  const auto at_read = std::from_chars(text.data() + colon + 1, end, at);
  if (robot_read.ec != std::errc() || robot_read.ptr != text.data() + colon ||
      at_read.ec != std::errc() || at_read.ptr != end || !std::isfinite(at) || !(at >= 0.0)) {
    return std::nullopt;
  }
  return std::make_pair(robot, at);
}

/// Applies one --prefix SERVICE=CMD (`agent_only`: one --agent-prefix CMD) to `prefixes`, or says
/// what is wrong with it.
std::optional<std::string> applyPrefix(const std::string& value, bool agent_only,
                                       Prefixes& prefixes) {
  const std::size_t equals = value.find('=');
  if (!agent_only && equals == std::string::npos) {
    return "expected SERVICE=CMD (got '" + value + "')";
  }
  const std::string service = agent_only ? "agent" : value.substr(0, equals);
  std::vector<std::string> words;
  std::istringstream split(agent_only ? value : value.substr(equals + 1));
  for (std::string word; split >> word;) words.push_back(word);
  if (words.empty()) return "empty command (got '" + value + "')";
  bool known = false;
  for (const char* name : lab::kPrefixableServices) {
    if (service == name || service == "all") {
      prefixes[name] = words;
      known = true;
    }
  }
  if (!known) {
    return "unknown service '" + service + "' (simulator, localization, bridge, agent or all)";
  }
  return std::nullopt;
}

CLI::Validator prefixCheck(bool agent_only) {
  return CLI::Validator(
      [agent_only](const std::string& value) {
        Prefixes scratch;
        return applyPrefix(value, agent_only, scratch).value_or("");
      },
      agent_only ? "CMD" : "SERVICE=CMD");
}

int run(int argc, char** argv) {
  CLI::App app{
      "Runs a scenario through the whole simulated lab: the simulator, the localization, "
      "the bridge and one agent per robot; publishes the goals once all are up and "
      "writes DIR/trace.csv, DIR/metrics.json and DIR/trace.png (services/lab/README.md). "
      "Exit status: 0 all robots arrived without collision and every process stopped "
      "cleanly, 1 the run failed, 2 bad input (one line; nothing started), 130 "
      "interrupted.",
      "hrvo-lab"};
  hrvo::cli::applyHouseConventions(app);
  app.require_subcommand(1);
  app.fallthrough();  // the options may follow the command
  lab::LabOptions options;
  options.config = lab::defaultLabConfig(hrvo::sys::executableDirectory(), HRVO_LAB_DEFAULT_CONFIG);
  std::vector<std::string> kill_agents;
  std::vector<std::string> prefixes;
  std::vector<std::string> agent_prefixes;
  std::optional<int> domain;
  app.add_option("--out", options.out_dir, "output directory of the run")->required();
  app.add_option("--config", options.config,
                 "lab file (default " + options.config.string() + ")");
  app.add_option("--bin-dir", options.bin_dir,
                 "directory of the service binaries (default: next to hrvo-lab)");
  app.add_option("--fault", options.simulator_faults,
                 "passed to hrvo-simulator (link_drop:ROBOT:START:DURATION, "
                 "camera_stall:START:DURATION, tag_hidden:ROBOT:START:DURATION, ...; times in "
                 "mission seconds), any number of times");
  app.add_option("--kill-agent", kill_agents,
                 "SIGKILL robot ROBOT's agent T s into the mission, any number of times")
      ->check(CLI::Validator(
          [](const std::string& value) {
            return parseKillAgent(value) ? std::string()
                                         : "expected ROBOT:SECONDS (got '" + value + "')";
          },
          "ROBOT:T"));
  CLI::Option* prefix_option =
      app.add_option("--prefix", prefixes,
                     "run SERVICE's processes as CMD... hrvo-SERVICE ...; SERVICE is simulator, "
                     "localization, bridge, agent or all; in CMD {id} = the robot id, {name} = "
                     "the process name, {out} = the output directory")
          ->check(prefixCheck(false));
  CLI::Option* agent_prefix_option =
      app.add_option("--agent-prefix", agent_prefixes, "the same as --prefix agent=CMD")
          ->check(prefixCheck(true));
  app.add_option("--domain", domain, "DDS domain id, over the lab file's")
      ->check(hrvo::cli::integerIn(0, 232));
  app.add_flag("--secure", options.secure,
               "DDS Security on (identities made under DIR/security unless the lab file's "
               "security.dir names a lab's own)");
  app.add_flag("--quiet", options.quiet, "no progress lines");
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
  CLI::Option* log_level_option = hrvo::cli::addLogLevelOption(app, log_level);
  log_level_option->description(
      "events at this level and above go to stderr, the launcher's "
      "and every service's it starts; off: none (default info)");

  CLI::App* run_command = app.add_subcommand("run", "run the scenario once");
  run_command->add_option("SCENARIO", options.scenario, "scenario file")->required();
  CLI::App* soak = app.add_subcommand(
      "soak",
      "the robots shuttle between start and goal for --duration s of mission time; "
      "DIR/soak.json: memory of every process, every service's Health counters, goals reached, "
      "collisions. Exit 0: no collision and every process stopped cleanly");
  soak->add_option("SCENARIO", options.scenario, "scenario file")->required();
  double soak_duration = 1800.0;
  soak->add_option("--duration", soak_duration, "[s] mission time of the soak (default 1800)")
      ->check(hrvo::cli::numberAboveAtMost(0.0, 1e6));
  soak->add_option("--sample-period", options.soak_sample_period,
                   "[s] between memory samples of every process (default 10)")
      ->check(hrvo::cli::numberAboveAtMost(0.0, 1e6));
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return *exit_status;
  hrvo::log::configure("hrvo-lab", log_level);
  // Only when given: the services keep their own default otherwise.
  if (log_level_option->count() > 0) options.log_level = log_level;

  for (const std::string& fault : options.simulator_faults) {
    try {
      // Its form now; the robot it names once the scenario is read (requireLabScene).
      (void)lab::parseLabFault(fault);
    } catch (const hrvo::config::ConfigError& error) {
      return hrvo::cli::reportBadArgument(app, error.what());
    }
  }
  for (const std::string& kill : kill_agents) options.kill_agents.push_back(*parseKillAgent(kill));
  // In command-line order: a later --prefix all=... replaces an earlier --agent-prefix.
  std::size_t next_prefix = 0;
  std::size_t next_agent_prefix = 0;
  for (const CLI::Option* option : app.parse_order()) {
    if (option == prefix_option) {
      applyPrefix(prefixes[next_prefix++], false, options.prefixes);
    } else if (option == agent_prefix_option) {
      applyPrefix(agent_prefixes[next_agent_prefix++], true, options.prefixes);
    }
  }
  options.domain_id = domain;
  if (soak->parsed()) options.soak_duration = soak_duration;

  // Signals go to the launcher's signalfd: block them before any thread (DDS) starts.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGCHLD);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return lab::runLab(options);
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-lab", [&] { return run(argc, argv); });
}
