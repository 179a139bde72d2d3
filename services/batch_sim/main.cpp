// SPDX-License-Identifier: Apache-2.0
// hrvo-sim: runs a scenario in one process as fast as it can and writes trace and metrics.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "batch_sim_core.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/log_level_option.h"
#include "hrvo/cli/validators.h"
#include "hrvo/config/scenario.h"
#include "hrvo/log/log.h"
#include "hrvo/sys/output_file.h"

namespace {

constexpr int kExitFailedRun = 1;

struct Arguments {
  std::string scenario;
  std::string trace;
  std::string metrics;
  hrvo::batch_sim::BatchOptions options;
  std::optional<double> time_step;  // [s] over the scenario's
  bool quiet = false;
  hrvo::log::Level log_level = hrvo::log::Level::kInfo;
};

/// Parses the command line into `args`; returns the exit status when the program is to end now
/// (--help, bad arguments).
std::optional<int> parseArguments(int argc, char** argv, Arguments& args) {
  CLI::App app{
      "Runs a scenario in one process as fast as it can and writes its trace and metrics. "
      "Exit status: 0 all robots arrived without collision, 1 the run failed, 2 bad "
      "arguments or scenario (nothing written).",
      "hrvo-sim"};
  hrvo::cli::applyHouseConventions(app);
  std::string mode(hrvo::avoidanceModeName(args.options.mode));
  std::string kinematics;
  app.add_option("--scenario", args.scenario, "scenario file (config/scenarios/*.yaml)")
      ->required();
  app.add_option("--trace", args.trace, "ground-truth trace CSV t,id,x,y,theta,vx,vy");
  app.add_option("--metrics", args.metrics, "metrics JSON (also on stdout unless --quiet)");
  app.add_option("--mode", mode, "obstacle for cooperative neighbours (default hrvo)")
      ->check(
          hrvo::cli::oneOf({hrvo::kAvoidanceModeNames.begin(), hrvo::kAvoidanceModeNames.end()}));
  app.add_option("--seed", args.options.seed, "sensing noise and dropouts (default 1)")
      ->check(hrvo::cli::nonNegativeInteger());
  app.add_option("--kinematics", kinematics, "over the scenario's kinematics")
      ->check(hrvo::cli::oneOf({"holonomic", "differential_drive"}));
  app.add_option("--safety-margin", args.options.obstacle.safety_margin,
                 "[m] added to every combined radius (default 0.08)")
      ->check(hrvo::cli::numberAtLeast(0.0));
  app.add_option("--fallback-horizon", args.options.fallback_time_horizon,
                 "[s] collisions the fallback avoids when no velocity avoids all (default 10)")
      ->check(hrvo::cli::numberAtLeast(0.0));
  app.add_option("--time-step", args.time_step,
                 "[s] over the scenario's time_step (a sensing model keeps its rate)")
      ->check(hrvo::cli::numberIn(0.001, 1.0));
  app.add_flag("--quiet", args.quiet, "no metrics on stdout, no progress");
  hrvo::cli::addLogLevelOption(app, args.log_level);
  if (const auto exit_status = hrvo::cli::parse(app, argc, argv)) return exit_status;
  args.options.mode = *hrvo::parseAvoidanceMode(mode);
  if (kinematics == "holonomic") args.options.kinematics = hrvo::config::Kinematics::kHolonomic;
  if (kinematics == "differential_drive") {
    args.options.kinematics = hrvo::config::Kinematics::kDifferentialDrive;
  }
  return std::nullopt;
}

int run(int argc, char** argv) {
  Arguments args;
  if (const auto exit_status = parseArguments(argc, argv, args)) return *exit_status;
  hrvo::log::configure("hrvo-sim", args.log_level);
  hrvo::config::Scenario scenario;
  try {
    scenario = hrvo::config::loadScenario(args.scenario);
    if (args.time_step) scenario.time_step = *args.time_step;
  } catch (const hrvo::config::ScenarioError& error) {
    std::cerr << error.what() << "\n";
    return hrvo::cli::kExitBadArguments;
  }

  hrvo::batch_sim::BatchSimulation simulation(scenario, args.options);
  std::ostringstream trace;
  const bool tracing = !args.trace.empty();
  if (tracing) {
    hrvo::world::writeTraceHeader(trace);
    hrvo::world::writeTraceRows(simulation.world(), trace);
  }
  const bool show_progress = !args.quiet && isatty(STDERR_FILENO) != 0;
  double next_report = 0.1 * scenario.max_time;
  while (simulation.step()) {
    if (tracing) hrvo::world::writeTraceRows(simulation.world(), trace);
    if (show_progress && simulation.world().time() >= next_report) {
      std::fprintf(stderr, "\rhrvo-sim: %s t = %.1f / %.1f s", scenario.name.c_str(),
                   simulation.world().time(), scenario.max_time);
      next_report += 0.1 * scenario.max_time;
    }
  }
  if (show_progress) std::fprintf(stderr, "\n");

  const hrvo::world::Metrics metrics = simulation.metrics();
  std::ostringstream json;
  hrvo::world::writeMetricsJson(metrics, json);
  if (tracing && !hrvo::sys::writeFileAtomically(args.trace, trace.str())) {
    std::cerr << "hrvo-sim: " << args.trace << ": cannot write trace\n";
    return hrvo::cli::kExitBadArguments;
  }
  if (!args.metrics.empty() && !hrvo::sys::writeFileAtomically(args.metrics, json.str())) {
    std::cerr << "hrvo-sim: " << args.metrics << ": cannot write metrics\n";
    return hrvo::cli::kExitBadArguments;
  }
  if (!args.quiet) std::cout << json.str();
  return metrics.all_reached && metrics.collisions == 0 ? 0 : kExitFailedRun;
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-sim", [&] { return run(argc, argv); });
}
