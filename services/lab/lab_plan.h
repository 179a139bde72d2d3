// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/arena/static_map.h"
#include "hrvo/config/scenario.h"
#include "hrvo/dds/participant_config.h"
#include "hrvo/vision/camera_model.h"
#include "lab_config.h"
#include "simulator_config.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace hrvo::lab {

/// The settings files of one run, made from the services' templates (their own schemas, see each
/// service's README) and the scenario. Pure: YAML in, YAML text out; every path written is
/// absolute, so the files can live anywhere. The `dds` section of every file is `dds`; when
/// `dds.security.enabled`, with `dds.security.dir` and the service's own identity (simulator,
/// localization, bridge, agent-<id>; securedLauncher() gives the launcher's, lab).
struct RunPlan {
  const config::Scenario& scenario;
  std::filesystem::path scenario_file;
  std::filesystem::path run_dir;  ///< the simulator's ports and start-up files
  dds::ParticipantConfig dds;
  /// The agents' map file (kMapFile beside their settings, mapFileText()); empty: no map.
  std::filesystem::path map_file;
};

/// The map file a run writes in its config directory when its agents have a static map.
inline constexpr const char* kMapFile = "map.yaml";

/// A map file (config::loadMapFile reads it back exactly): the `arena` (if any) and `obstacles`
/// of `map`, a comment naming the scenario it is for.
std::string mapFileText(const arena::StaticMap& map, const std::string& scenario_name);

/// [s] the scenario periods (time_step) the lab's services can run at.
inline constexpr double kMinLabPeriod = 0.01;
inline constexpr double kMaxLabPeriod = 1.0;
/// [m] the widest wheel base the bridge takes (its robots[].wheel_base bound).
inline constexpr double kMaxLabWheelBase = 1.0;
/// The most robots and moving obstacles of one lab run. Every robot with a goal is an agent
/// process with its own DDS participant on this machine, every body a tag the simulator renders
/// and the localization tracks: a 32-robot run works on this 2-core machine, 200 robots made the
/// simulator abort in Fast DDS's shared memory (services/lab/README.md).
inline constexpr std::size_t kMaxLabRobots = 32;

/// @throws config::ConfigError naming `file` if the scenario cannot run in the lab (holonomic
/// robots, a time_step outside [kMinLabPeriod, kMaxLabPeriod], more than kMaxLabRobots robots
/// and moving obstacles, no robot with a goal, a robot with a goal whose wheel_base exceeds
/// kMaxLabWheelBase).
void requireLabScenario(const config::Scenario& scenario, const std::filesystem::path& file);

/// The lab's camera and tags as its templates make them: the simulator template read as the
/// simulator reads it, and the localization template's detector decimation.
struct LabScene {
  simulator::SimulatorConfig simulator;
  std::filesystem::path simulator_file;  ///< the simulator template, named in messages
  double quad_decimate = 2.0;            ///< the localization template's detector.quad_decimate
};

/// The scene of the lab file's templates. @throws config::ConfigError naming a template
LabScene loadLabScene(const LabConfig& lab);

/// Pixels per tag cell, in the decimated image the detector looks for quads in, below which tags
/// are missed: one is the least a quad can be found at, but on AprilTag's test photos the tags it
/// missed at the lab's decimation of 2 were those under ~20 px (1.25 per cell), and in the lab
/// circle_16 under the default 1024x768 camera (16 px tags) never saw 9 of its 16 robots, while
/// 24 px tags (circle_8, doorway) are always found.
inline constexpr double kTagPixelsPerCell = 1.25;

/// [px] The smallest tag the localization finds reliably: the detected square of tag36h11
/// (8 cells) at kTagPixelsPerCell in the image decimated by `quad_decimate` (20 px at the lab's
/// 2).
double minTagPixels(double quad_decimate);

/// A --fault spec as the simulator reads it (simulator::parseFault).
/// @throws config::ConfigError "--fault: expected <simulator::kFaultSyntax> (got '<spec>')"
simulator::FaultSpec parseLabFault(const std::string& spec);

/// Refuses, before anything starts, a scenario the lab's camera cannot tell apart or see, and
/// faults that name nothing of it: a robot without a tag36h11 tag of its own (its tag is its id
/// unless robots.tag_ids maps it; ids 0 to simulator::kMaxTagId), a robot too small to carry the
/// tag (radius below simulator::minRadiusForTag), a start or goal outside the camera's view or
/// where its tag is smaller than minTagPixels() (the default camera covers every start and goal,
/// so a scene too wide makes every tag too small: the farthest start or goal from the others is
/// named), a --fault spec that is malformed or names no robot the fault can act on
/// (simulator::faultActsOn). The camera's messages give the floor it covers.
/// @throws config::ConfigError "<file>: robots[<i>].<key>: <problem> (got '<value>')" or
/// "--fault: <problem> (got '<spec>')"
void requireLabScene(const config::Scenario& scenario, const std::filesystem::path& file,
                     const LabScene& scene, const std::vector<std::string>& faults);

/// The floor a camera sees on the horizontal plane z = plane_height [m]: the image's border (its
/// corners, the outer edges of the corner pixels; with lens distortion 8 points along each edge)
/// seen on the plane, a counter-clockwise polygon in W; nullopt if part of the image does not see
/// the plane.
std::optional<arena::Polygon> viewFootprint(const vision::CameraModel& camera, double plane_height);

/// The static map the agents of a run get: the scenario's, and when the scenario gives no
/// arena, the camera's view of the tags' plane (viewFootprint at `tag_height`) shrunk by the
/// largest robot radius as the arena, so that no robot drives out of view. No default arena
/// when the view does not see the whole plane or when a start or goal of a robot with a goal
/// is closer to its edge than that robot's radius (the agent would start against a wall).
arena::StaticMap agentMap(const config::Scenario& scenario, const vision::CameraModel& camera,
                          double tag_height);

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
/// scenario; timing from the scenario's period; `map: <plan.map_file>` when the plan has one.
std::string agentSettings(const RunPlan& plan, const YAML::Node& agent_template,
                          const config::RobotSpec& robot);

/// hrvo-ctl's settings for operating the run (OUT/config/ctl.yaml): the run's participant, under
/// the operator identity when secured.
std::string ctlSettings(const RunPlan& plan);

/// The security directory of a run: `security.dir`, or <out_dir>/security when none is given.
std::filesystem::path securityDir(const LabSecurity& security,
                                  const std::filesystem::path& out_dir);

/// argv of `hrvo-security init <dir> --robots <ids> --operator`: the identities of every service
/// of the run (the robots with a goal get an agent) and of hrvo-ctl. Idempotent: an existing directory keeps its CA and
/// identities and gains only what is missing.
std::vector<std::string> securityInitCommand(const LabSecurity& security,
                                             const std::filesystem::path& dir,
                                             const config::Scenario& scenario);

/// `dds` with security on in `dir` under `identity`; the launcher's own participant is
/// securedParticipant(lab.dds, dir, "lab"), and RunPlan::dds takes any identity (each
/// service's file gets its own).
dds::ParticipantConfig securedParticipant(dds::ParticipantConfig dds,
                                          const std::filesystem::path& dir, std::string identity);

/// Identity names of the lab's services in the security directory.
inline constexpr const char* kLauncherIdentity = "lab";
inline constexpr const char* kOperatorIdentity = "operator";
std::string agentIdentity(int robot_id);
/// The agent of a robot as a process of the run and as its Health.instance: agent_<id>.
std::string agentInstance(int robot_id);

}  // namespace hrvo::lab
