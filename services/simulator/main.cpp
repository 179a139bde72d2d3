// SPDX-License-Identifier: Apache-2.0
// hrvo-simulator: the lab on one machine. Emulated Create robots on pseudo-terminals, the world,
// the simulated ceiling camera on DDS, ground-truth trace and metrics (README.md).
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/cli/validators.h"
#include "hrvo/config/scenario.h"
#include "hrvo/dds/error.h"
#include "hrvo/log/log.h"
#include "hrvo/world/metrics.h"
#include "hrvo/sys/install_layout.h"
#include "hrvo/sys/output_file.h"
#include "simulator_config.h"
#include "simulator_core.h"
#include "simulator_node.h"

namespace {

constexpr int kExitFailedRun = 1;

hrvo::simulator::SimulatorNode* g_node = nullptr;

void onSignal(int /*signal*/) {
  if (g_node != nullptr) g_node->stop();
}

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "hrvo-simulator: " << message << "\n";
  std::exit(hrvo::cli::kExitBadArguments);
}

int run(int argc, char** argv) {
  namespace sim = hrvo::simulator;
  CLI::App app{
      "The lab on one machine: emulated Create robots on pseudo-terminals, the world, "
      "the simulated ceiling camera on DDS, the ground-truth trace and metrics. Exit "
      "status: 0 all robots arrived without collision, 1 max_time passed or collisions, 2 "
      "bad arguments or settings.",
      "hrvo-simulator"};
  hrvo::cli::applyHouseConventions(app);
  app.footer(std::string("SPEC: ") + sim::kFaultSyntax + "; times in mission seconds.\n");
  std::string config_path;
  std::optional<std::filesystem::path> scenario_path, run_dir, trace, metrics;
  std::filesystem::path frame_truth;
  bool start_on_goals = false;
  bool endless = false;
  std::optional<double> latency, frame_rate, real_time_factor;
  std::vector<std::string> fault_specs;
  bool quiet = false;
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
  app.add_option("--config", config_path, "settings file (config/simulator/*.yaml)")->required();
  app.add_option("--scenario", scenario_path, "scenario file, over the settings' scenario");
  app.add_option("--run-dir", run_dir,
                 "directory of the ports and camera files, over the settings'");
  app.add_option("--trace", trace, "ground-truth trace CSV, over the settings'");
  app.add_option("--metrics", metrics, "metrics JSON, over the settings'");
  app.add_option("--frame-truth", frame_truth,
                 "CSV of the ground truth at every frame captured during the mission");
  app.add_option("--latency", latency,
                 "[s] serial link latency each way, over the settings' link.latency")
      ->check(hrvo::cli::numberIn(0.0, 5.0));
  app.add_option("--frame-rate", frame_rate, "[Hz] over the settings' camera.frame_rate")
      ->check(hrvo::cli::numberAboveAtMost(0.0, 100.0));
  app.add_option("--real-time-factor", real_time_factor,
                 "simulator seconds per wall second, over the settings'")
      ->check(hrvo::cli::numberAboveAtMost(0.0, 100.0));
  app.add_option("--fault", fault_specs, "a fault to inject (SPEC below), any number of times")
      ->check(CLI::Validator(
          [](const std::string& spec) {
            return sim::parseFault(spec)
                       ? std::string()
                       : std::string("expected ") + sim::kFaultSyntax + " (got '" + spec + "')";
          },
          "SPEC"));
  app.add_flag("--quiet", quiet, "no metrics on stdout, no progress lines in the log");
  CLI::Option* start_on_goals_flag = app.add_flag(
      "--start-on-goals", start_on_goals,
      "hold the world still until a Goal arrived over DDS for every robot; mission time, trace, "
      "metrics, faults and max_time count from then");
  app.add_flag("--endless", endless,
               "after the start, a Goal moves its robot's goal in the world too, and the run "
               "ends only on SIGINT/SIGTERM (max_time and arrivals do not end it)")
      ->needs(start_on_goals_flag);
  hrvo::cli::addLogLevelOption(app, log_level);
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return *exit_status;
  hrvo::log::configure("hrvo-simulator", log_level);
  std::vector<sim::FaultSpec> faults;
  faults.reserve(fault_specs.size());
  for (const std::string& spec : fault_specs) faults.push_back(*sim::parseFault(spec));

  sim::SimulatorConfig config;
  hrvo::config::Scenario scenario;
  hrvo::dds::ParticipantConfig participant;
  std::optional<sim::SimulatorCore> core;
  try {
    config = sim::loadSimulatorConfig(config_path);
    if (scenario_path) config.scenario = *scenario_path;
    if (run_dir) config.run_dir = *run_dir;
    if (trace) config.trace = *trace;
    if (metrics) config.metrics = *metrics;
    if (latency) config.link.latency = *latency;
    if (frame_rate) config.camera.frame_rate = *frame_rate;
    if (real_time_factor) config.real_time_factor = *real_time_factor;
    config.faults.insert(config.faults.end(), faults.begin(), faults.end());
    if (config.scenario.empty()) fail(config_path + ": scenario: missing required key (or --scenario)");
    scenario = hrvo::config::loadScenario(config.scenario);
    core.emplace(scenario, config,
                 start_on_goals ? sim::SimulatorCore::Start::kOnRequest
                                : sim::SimulatorCore::Start::kNow);
    // Without a dds section: the lab's profiles, installed or the source tree's.
    const auto installed = hrvo::sys::installedConfigDir(hrvo::sys::executableDirectory());
    participant = config.dds.value_or(hrvo::dds::ParticipantConfig{
        installed ? *installed / "dds" / "hrvo_qos.xml" : std::filesystem::path(HRVO_DDS_QOS_FILE),
        std::string(hrvo::dds::kDefaultParticipantProfile), 0});
    participant = hrvo::dds::applyEnvironment(participant);
  } catch (const hrvo::config::ConfigError& error) {  // the settings or the scenario file
    fail(error.what());
  } catch (const sim::ScenarioMismatchError& error) {
    fail(error.what());
  } catch (const hrvo::dds::DdsConfigError& error) {  // HRVO_DDS_* from the environment
    fail(error.what());
  }

  std::optional<sim::SimulatorNode> node;
  try {
    node.emplace(*core, config, participant, sim::NodeOptions{quiet, start_on_goals, endless, frame_truth});
  } catch (const std::exception& error) {
    fail(error.what());
  }
  g_node = &*node;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  node->run();
  g_node = nullptr;

  const hrvo::world::Metrics result = core->metrics();
  std::ostringstream json;
  hrvo::world::writeMetricsJson(result, json);
  if (!config.trace.empty() && !hrvo::sys::writeFileAtomically(config.trace, core->trace())) {
    fail(config.trace.string() + ": cannot write trace");
  }
  if (!config.metrics.empty() && !hrvo::sys::writeFileAtomically(config.metrics, json.str())) {
    fail(config.metrics.string() + ": cannot write metrics");
  }
  if (!quiet) std::cout << json.str();
  // Endless (a soak run): every goal is reached only for a moment; what must hold is safety.
  const bool success = result.collisions == 0 && (endless || result.all_reached);
  std::printf("hrvo-simulator: finished: %s\n",
              success ? (endless ? "no collision" : "all arrived")
                      : "not all arrived or collisions");
  std::fflush(stdout);
  return success ? 0 : kExitFailedRun;
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-simulator", [&] { return run(argc, argv); });
}
