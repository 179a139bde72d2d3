// SPDX-License-Identifier: Apache-2.0
// hrvo-simulator: the lab on one machine. Emulated Create robots on pseudo-terminals, the world,
// the simulated ceiling camera on DDS, ground-truth trace and metrics (README.md).
#include <csignal>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include "hrvo/base/guarded_main.h"
#include "hrvo/config/scenario.h"
#include "hrvo/dds/error.h"
#include "hrvo/world/metrics.h"
#include "hrvo/world/output_file.h"
#include "simulator_config.h"
#include "simulator_core.h"
#include "simulator_node.h"

namespace {

constexpr int kExitFailedRun = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kUsage =
    "usage: hrvo-simulator --config SIM.yaml [--scenario FILE.yaml] [--run-dir DIR]\n"
    "                      [--trace OUT.csv] [--metrics OUT.json] [--latency S]\n"
    "                      [--frame-rate HZ] [--real-time-factor X] [--fault SPEC]... [--quiet]\n"
    "                      [--start-on-goals [--endless]] [--frame-truth OUT.csv]\n"
    "  --start-on-goals: hold the world still until a Goal arrived over DDS for every robot;\n"
    "                    mission time, trace, metrics, faults and max_time count from then.\n"
    "  --endless: after the start, a Goal moves its robot's goal in the world too, and the\n"
    "             run ends only on SIGINT/SIGTERM (max_time and arrivals do not end it).\n"
    "  SPEC: link_drop:ROBOT:START:DURATION | camera_stall:START:DURATION |\n"
    "        latency:ROBOT:START:DURATION:LATENCY | wheel_drop:ROBOT:START:DURATION\n"
    "Exit status: 0 all robots arrived without collision, 1 max_time passed or collisions,\n"
    "2 bad input.\n";

hrvo::simulator::SimulatorNode* g_node = nullptr;

void onSignal(int /*signal*/) {
  if (g_node != nullptr) g_node->stop();
}

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "hrvo-simulator: " << message << "\n";
  std::exit(kExitBadInput);
}

double parseNumber(std::string_view flag, const std::string& value, double min, double max) {
  double number = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number) ||
      number <= min || number > max) {
    fail(std::string(flag) + ": expected a number in (" + std::to_string(min) + ", " +
         std::to_string(max) + "] (got '" + value + "')");
  }
  return number;
}

int run(int argc, char** argv) {
  namespace sim = hrvo::simulator;
  std::string config_path;
  std::optional<std::filesystem::path> scenario_path, run_dir, trace, metrics;
  std::filesystem::path frame_truth;
  bool start_on_goals = false;
  bool endless = false;
  std::optional<double> latency, frame_rate, real_time_factor;
  std::vector<sim::FaultSpec> faults;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (flag == "--quiet") {
      quiet = true;
      continue;
    }
    if (flag == "--start-on-goals") {
      start_on_goals = true;
      continue;
    }
    if (flag == "--endless") {
      endless = true;
      continue;
    }
    if (i + 1 >= argc) fail(std::string(flag) + ": missing value\n" + kUsage);
    const std::string value = argv[++i];
    if (flag == "--config") {
      config_path = value;
    } else if (flag == "--scenario") {
      scenario_path = value;
    } else if (flag == "--run-dir") {
      run_dir = value;
    } else if (flag == "--trace") {
      trace = value;
    } else if (flag == "--metrics") {
      metrics = value;
    } else if (flag == "--frame-truth") {
      frame_truth = value;
    } else if (flag == "--latency") {
      latency = parseNumber(flag, value, -1e-300, 5.0);
    } else if (flag == "--frame-rate") {
      frame_rate = parseNumber(flag, value, 0.0, 100.0);
    } else if (flag == "--real-time-factor") {
      real_time_factor = parseNumber(flag, value, 0.0, 100.0);
    } else if (flag == "--fault") {
      const auto fault = sim::parseFault(value);
      if (!fault) fail(std::string("--fault: expected ") + sim::kFaultSyntax + " (got '" + value + "')");
      faults.push_back(*fault);
    } else {
      fail("unknown option '" + std::string(flag) + "'\n" + kUsage);
    }
  }
  if (config_path.empty()) fail(std::string("--config is required\n") + kUsage);
  if (endless && !start_on_goals) fail("--endless needs --start-on-goals");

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
    participant = config.dds.value_or(
        hrvo::dds::ParticipantConfig{HRVO_DDS_QOS_FILE, std::string(hrvo::dds::kDefaultParticipantProfile), 0});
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
  if (!config.trace.empty() && !hrvo::world::writeFileAtomically(config.trace, core->trace())) {
    fail(config.trace.string() + ": cannot write trace");
  }
  if (!config.metrics.empty() && !hrvo::world::writeFileAtomically(config.metrics, json.str())) {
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
