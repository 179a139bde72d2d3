#pragma once

#include <filesystem>
#include <string>

#include "hrvo/config/scenario.h"
#include "hrvo/dds/participant_config.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace hrvo::lab {

/// The settings files of one run, made from the services' templates (their own schemas, see each
/// service's README) and the scenario. Pure: YAML in, YAML text out; every path written is
/// absolute, so the files can live anywhere. The `dds` section of every file is `dds`.
struct RunPlan {
  const config::Scenario& scenario;
  std::filesystem::path scenario_file;
  std::filesystem::path run_dir;  ///< the simulator's ports and start-up files
  dds::ParticipantConfig dds;
};

/// The scenario's period drives every rate: camera frame rate 1 / time_step, the agents'
/// command period time_step, the bridge's staleness 3 x time_step.
/// @throws config::ConfigError if the scenario cannot run in the lab (holonomic robots).
std::string simulatorSettings(const RunPlan& plan, const YAML::Node& simulator_template);

/// `camera_view` is the simulator's run_dir/camera.yaml (its `camera` and `tags` replace the
/// template's); the source is the simulator's camera over DDS.
std::string localizationSettings(const RunPlan& plan, const YAML::Node& localization_template,
                                 const YAML::Node& camera_view, int camera_id);

/// One serial link per robot with a goal: run_dir/robot_<id>.tty, the simulator's link model.
std::string bridgeSettings(const RunPlan& plan, const YAML::Node& bridge_template,
                           const std::string& link_model);

/// The agent of `robot`: its wheel base, top speed, goal radius and neighbourhood from the
/// scenario; timing from the scenario's period.
std::string agentSettings(const RunPlan& plan, const YAML::Node& agent_template,
                          const config::RobotSpec& robot);

/// [m/s] a Create wheel cannot go faster (Open Interface Drive Direct limit).
inline constexpr double kCreateMaxWheelSpeed = 0.5;

}  // namespace hrvo::lab
