// SPDX-License-Identifier: Apache-2.0
#include "lab_fuzz_checks.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>

#include "agent_config.h"
#include "bridge_config.h"
#include "hrvo/config/scenario.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/error.h"
#include "lab_config.h"
#include "lab_plan.h"
#include "lab_staging.h"
#include "simulator_config.h"

namespace hrvo::lab::fuzz {
namespace {

using hrvo::fuzz::Problem;

Problem problem(std::string_view what, const std::string& detail) {
  std::string text(what);
  text += ": ";
  text += detail;
  return text;
}

/// The shipped lab and its templates, loaded once.
struct ShippedLab {
  LabConfig lab = loadLabConfig(HRVO_CONFIG_DIR "/lab/lab.yaml");
  YAML::Node simulator = YAML::LoadFile(lab.simulator_template.string());
  YAML::Node bridge = YAML::LoadFile(lab.bridge_template.string());
  YAML::Node agent = YAML::LoadFile(lab.agent_template.string());
};

const ShippedLab& shippedLab() {
  static const ShippedLab lab;
  return lab;
}

/// Runs `load` on settings the lab wrote: anything it throws is a problem.
Problem accepted(std::string_view service, const std::function<void()>& load) {
  try {
    load();
    return std::nullopt;
  } catch (const std::exception& error) {
    std::string what(service);
    what += " settings from the lab rejected by the service's loader";
    return problem(what, error.what());
  }
}

}  // namespace

Problem checkLabConfigText(std::span<const std::uint8_t> input) {
  static hrvo::fuzz::ScratchConfig scratch(HRVO_CONFIG_DIR, "lab");
  const std::filesystem::path& file =
      scratch.write({reinterpret_cast<const char*>(input.data()), input.size()});
  std::optional<LabConfig> lab;
  if (Problem p = hrvo::fuzz::checkLoad<config::ConfigError, dds::DdsConfigError>(
          file.string(), [&] { lab = loadLabConfig(file); })) {
    return p;
  }
  if (!lab) return std::nullopt;
  for (const double positive : {lab->startup_timeout, lab->shutdown_timeout,
                                lab->progress_period, lab->figure_disc_period}) {
    if (!(std::isfinite(positive) && positive > 0.0)) {
      return problem("loaded a period or timeout that is not > 0", std::to_string(positive));
    }
  }
  for (const std::filesystem::path& path : {lab->simulator_template, lab->localization_template,
                                            lab->bridge_template, lab->agent_template}) {
    if (!path.empty() && !path.is_absolute()) {
      return problem("loaded a template path that is not absolute", path.string());
    }
  }
  return std::nullopt;
}

Problem checkLabScenarioText(std::span<const std::uint8_t> input) {
  static hrvo::fuzz::ScratchConfig scratch(HRVO_CONFIG_DIR, "agent");
  const std::string origin = "/fuzz/scenario.yaml";
  std::optional<config::Scenario> scenario;
  if (Problem p = hrvo::fuzz::checkLoad<config::ConfigError>(origin, [&] {
        scenario = config::parseScenario(
            {reinterpret_cast<const char*>(input.data()), input.size()}, origin);
      })) {
    return p;
  }
  if (!scenario) return std::nullopt;
  const ShippedLab& shipped = shippedLab();
  // The agents' map beside their settings, as a run stages it (the agent reads it back).
  const RunPlan plan{*scenario, origin, "/tmp/hrvo-lab-fuzz", shipped.lab.dds,
                     stageAgentMap(scratch.file().parent_path(), scenario->map, scenario->name)};

  std::string simulator;
  if (Problem p = hrvo::fuzz::checkLoad<config::ConfigError>(
          origin, [&] { simulator = simulatorSettings(plan, shipped.simulator); })) {
    return p;
  }
  if (simulator.empty()) return std::nullopt;  // not a lab scenario, and said so
  std::string link_model = "create1";
  if (Problem p = accepted("simulator", [&] {
        const simulator::SimulatorConfig config = simulator::parseSimulatorConfig(
            simulator, "simulator.yaml", HRVO_CONFIG_DIR "/simulator");
        link_model = config.link.model == oi::Model::kCreate1 ? "create1" : "create2";
      })) {
    return p;
  }
  if (Problem p = accepted("bridge", [&] {
        (void)bridge::parseBridgeConfig(bridgeSettings(plan, shipped.bridge, link_model),
                                        "bridge.yaml");
      })) {
    return p;
  }
  for (const config::RobotSpec& robot : scenario->robots) {
    if (!robot.goal_W) continue;
    if (Problem p = accepted("agent", [&] {
          const std::filesystem::path& file =
              scratch.write(agentSettings(plan, shipped.agent, robot));
          (void)agent::loadAgentSettings(file, robot.id);
        })) {
      return p;
    }
  }
  return std::nullopt;
}

std::vector<std::string> labConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/lab/lab.yaml")};
}

std::vector<std::string> labScenarioSeeds() {
  std::vector<std::string> seeds;
  for (const char* name : {"four_corners", "headon", "moving_obstacle", "circle_8"}) {
    std::string path = HRVO_CONFIG_DIR "/scenarios/";
    path += name;
    path += ".yaml";
    seeds.push_back(hrvo::fuzz::readText(path));
  }
  return seeds;
}

}  // namespace hrvo::lab::fuzz
