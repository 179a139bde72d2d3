// SPDX-License-Identifier: Apache-2.0
// hrvo-sim: runs a scenario in one process as fast as it can and writes trace and metrics.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>

#include "batch_sim_core.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/config/scenario.h"
#include "hrvo/world/output_file.h"

namespace {

constexpr int kExitFailedRun = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kUsage =
    "usage: hrvo-sim --scenario FILE.yaml [--trace OUT.csv] [--metrics OUT.json]\n"
    "                [--mode hrvo|rvo|vo] [--seed N] [--kinematics holonomic|differential_drive]\n"
    "                [--safety-margin M] [--fallback-horizon S] [--quiet]\n"
    "Exit status: 0 all robots arrived without collision, 1 the run failed, 2 bad input.\n";

struct Arguments {
  std::string scenario;
  std::string trace;
  std::string metrics;
  hrvo::batch_sim::BatchOptions options;
  bool quiet = false;
};

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "hrvo-sim: " << message << "\n";
  std::exit(kExitBadInput);
}

double parseNonNegative(std::string_view flag, const std::string& value) {
  double number = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (error != std::errc() || end != value.data() + value.size() || !(number >= 0.0) ||
      !std::isfinite(number)) {
    fail(std::string(flag) + ": expected a non-negative number (got '" + value + "')");
  }
  return number;
}

Arguments parseArguments(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (flag == "--quiet") {
      args.quiet = true;
      continue;
    }
    if (i + 1 >= argc) fail(std::string(flag) + ": missing value\n" + kUsage);
    const std::string value = argv[++i];
    if (flag == "--scenario") {
      args.scenario = value;
    } else if (flag == "--trace") {
      args.trace = value;
    } else if (flag == "--metrics") {
      args.metrics = value;
    } else if (flag == "--mode") {
      const auto mode = hrvo::batch_sim::parseMode(value);
      if (!mode) fail("--mode: expected hrvo, rvo or vo (got '" + value + "')");
      args.options.mode = *mode;
    } else if (flag == "--seed") {
      std::uint64_t seed = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), seed);
      if (error != std::errc() || end != value.data() + value.size()) {
        fail("--seed: expected a non-negative integer (got '" + value + "')");
      }
      args.options.seed = seed;
    } else if (flag == "--safety-margin") {
      args.options.obstacle.safety_margin = parseNonNegative(flag, value);
    } else if (flag == "--fallback-horizon") {
      args.options.fallback_time_horizon = parseNonNegative(flag, value);
    } else if (flag == "--kinematics") {
      if (value == "holonomic") {
        args.options.kinematics = hrvo::config::Kinematics::kHolonomic;
      } else if (value == "differential_drive") {
        args.options.kinematics = hrvo::config::Kinematics::kDifferentialDrive;
      } else {
        fail("--kinematics: expected holonomic or differential_drive (got '" + value + "')");
      }
    } else {
      fail("unknown option '" + std::string(flag) + "'\n" + kUsage);
    }
  }
  if (args.scenario.empty()) fail(std::string("--scenario is required\n") + kUsage);
  return args;
}

int run(int argc, char** argv) {
  const Arguments args = parseArguments(argc, argv);
  hrvo::config::Scenario scenario;
  try {
    scenario = hrvo::config::loadScenario(args.scenario);
  } catch (const hrvo::config::ScenarioError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  }

  hrvo::batch_sim::BatchSimulation simulation(scenario, args.options);
  std::ostringstream trace;
  const bool tracing = !args.trace.empty();
  if (tracing) {
    hrvo::world::writeTraceHeader(trace);
    hrvo::world::writeTraceRows(simulation.world(), trace);
  }
  const bool show_progress = !args.quiet && isatty(STDERR_FILENO);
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
  if (tracing && !hrvo::world::writeFileAtomically(args.trace, trace.str())) {
    std::cerr << "hrvo-sim: " << args.trace << ": cannot write trace\n";
    return kExitBadInput;
  }
  if (!args.metrics.empty() && !hrvo::world::writeFileAtomically(args.metrics, json.str())) {
    std::cerr << "hrvo-sim: " << args.metrics << ": cannot write metrics\n";
    return kExitBadInput;
  }
  if (!args.quiet) std::cout << json.str();
  return metrics.all_reached && metrics.collisions == 0 ? 0 : kExitFailedRun;
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-sim", [&] { return run(argc, argv); });
}
