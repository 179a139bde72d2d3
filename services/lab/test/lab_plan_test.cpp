// SPDX-License-Identifier: Apache-2.0
#include "lab_plan.h"

#include <sstream>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "hrvo/config/yaml_map.h"
#include "lab_config.h"
#include "simulator_core.h"

namespace hrvo::lab {
namespace {

const char* const kScenario = R"(
name: two
time_step: 0.2
max_time: 30
kinematics: differential_drive
robots:
  - {id: 1, start: [0, 0, 0], goal: [2, 0], max_speed: 0.7, wheel_base: 0.3, goal_radius: 0.04}
  - {id: 7, start: [0, 1, 0], goal: [2, 1], neighbor_dist: 3.0, max_neighbors: 4}
  - {id: 9, start: [1, -2, 1.57], velocity: [0, 0.3], cooperative: false}
)";

class LabPlanTest : public ::testing::Test {
 protected:
  LabPlanTest()
      : scenario_(config::parseScenario(kScenario, "two.yaml")),
        plan_{scenario_,
              "/lab/scenarios/two.yaml",
              "/lab/out/run",
              dds::ParticipantConfig{"/lab/qos.xml", "hrvo_default", 7},
              {}} {}
  config::Scenario scenario_;
  RunPlan plan_;
};

TEST_F(LabPlanTest, SimulatorRunsTheScenarioAtItsRateInTheRunDirectory) {
  const YAML::Node settings = YAML::Load(simulatorSettings(
      plan_, YAML::Load("scenario: other.yaml\ncamera: {id: 3, frame_rate: 15}\nrun_dir: /tmp/x\n")));
  EXPECT_EQ(settings["scenario"].as<std::string>(), "/lab/scenarios/two.yaml");
  EXPECT_EQ(settings["run_dir"].as<std::string>(), "/lab/out/run");
  EXPECT_DOUBLE_EQ(settings["camera"]["frame_rate"].as<double>(), 5.0);  // 1 / time_step
  EXPECT_EQ(settings["camera"]["id"].as<int>(), 3);                      // template kept
  EXPECT_EQ(settings["dds"]["domain_id"].as<int>(), 7);
  EXPECT_EQ(settings["dds"]["profiles_file"].as<std::string>(), "/lab/qos.xml");
}

TEST_F(LabPlanTest, HolonomicScenariosAreRefused) {
  scenario_.kinematics = config::Kinematics::kHolonomic;
  try {
    simulatorSettings(plan_, YAML::Load("{}"));
    FAIL() << "no error";
  } catch (const config::ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "/lab/scenarios/two.yaml: kinematics: the lab drives Create robots and needs "
                 "differential_drive (got 'holonomic')");
  }
}

TEST_F(LabPlanTest, PeriodsTheServicesCannotRunAreRefused) {
  // Found by the lab scenario fuzzer: time_step 1e308 gave a bridge.yaml the bridge refused.
  for (const double time_step : {1e308, 2.0, 0.005}) {
    scenario_.time_step = time_step;
    try {
      requireLabScenario(scenario_, "/lab/scenarios/two.yaml");
      FAIL() << "no error for " << time_step;
    } catch (const config::ConfigError& error) {
      std::ostringstream expected;
      expected << "/lab/scenarios/two.yaml: time_step: the lab runs its camera and commands at "
                  "1 / time_step and needs it in [0.01, 1] s (got '"
               << time_step << "')";
      EXPECT_EQ(error.what(), expected.str());
    }
  }
  scenario_.time_step = 0.01;
  EXPECT_NO_THROW(requireLabScenario(scenario_, "/lab/scenarios/two.yaml"));
}

TEST_F(LabPlanTest, WheelBasesTheBridgeCannotDriveAreRefused) {
  ASSERT_TRUE(scenario_.robots[0].goal_W);
  scenario_.robots[0].wheel_base = 1.26;
  try {
    requireLabScenario(scenario_, "/lab/scenarios/two.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/lab/scenarios/two.yaml: robots[0].wheel_base: the lab's bridge drives robots "
              "with a wheel base of at most 1 m (got '1.26', robot 1)");
  }
  scenario_.robots[0].wheel_base = 1.0;
  EXPECT_NO_THROW(requireLabScenario(scenario_, "/lab/scenarios/two.yaml"));
}

TEST_F(LabPlanTest, BridgeHasOneLinkPerRobotWithAGoalAndTheScenarioPeriod) {
  const YAML::Node settings = YAML::Load(bridgeSettings(
      plan_, YAML::Load("instance: bridge\ncommand_period: 0.0667\nstale_after: 0.2\n"
                        "robots: [{id: 99, device: /dev/rfcomm0, model: create2}]\n"),
      "create1"));
  EXPECT_DOUBLE_EQ(settings["command_period"].as<double>(), 0.2);
  EXPECT_DOUBLE_EQ(settings["stale_after"].as<double>(), 0.6);
  ASSERT_EQ(settings["robots"].size(), 2u);  // the obstacle has no link; id 99 replaced
  EXPECT_EQ(settings["robots"][0]["id"].as<int>(), 1);
  EXPECT_EQ(settings["robots"][0]["device"].as<std::string>(), "/lab/out/run/robot_1.tty");
  EXPECT_EQ(settings["robots"][0]["model"].as<std::string>(), "create1");
  EXPECT_DOUBLE_EQ(settings["robots"][0]["max_wheel_speed"].as<double>(), 0.5);  // 0.7 clamped
  EXPECT_DOUBLE_EQ(settings["robots"][0]["wheel_base"].as<double>(), 0.3);
  EXPECT_EQ(settings["robots"][1]["id"].as<int>(), 7);
  EXPECT_EQ(settings["instance"].as<std::string>(), "bridge");
}

TEST_F(LabPlanTest, AgentTakesItsRobotFromTheScenario) {
  const YAML::Node agent_template = YAML::Load(
      "robot: {wheel_base: 0.26}\navoidance: {mode: rvo, neighbor_dist: 5.0}\n"
      "timing: {command_period: 0.0667, stale_after: 0.5}\nownership_strength: 10\n");
  const YAML::Node one = YAML::Load(agentSettings(plan_, agent_template, scenario_.robots[0]));
  EXPECT_DOUBLE_EQ(one["robot"]["wheel_base"].as<double>(), 0.3);
  EXPECT_DOUBLE_EQ(one["robot"]["max_wheel_speed"].as<double>(), 0.5);
  EXPECT_DOUBLE_EQ(one["robot"]["goal_radius"].as<double>(), 0.04);
  EXPECT_EQ(one["avoidance"]["mode"].as<std::string>(), "rvo");
  EXPECT_DOUBLE_EQ(one["timing"]["command_period"].as<double>(), 0.2);
  EXPECT_DOUBLE_EQ(one["timing"]["stale_after"].as<double>(), 0.6);  // 3 periods > 0.5
  const YAML::Node seven = YAML::Load(agentSettings(plan_, agent_template, scenario_.robots[1]));
  EXPECT_DOUBLE_EQ(seven["avoidance"]["neighbor_dist"].as<double>(), 3.0);
  EXPECT_EQ(seven["avoidance"]["max_neighbors"].as<int>(), 2);  // 4 given, 2 other robots
  EXPECT_EQ(seven["ownership_strength"].as<int>(), 10);
}

TEST_F(LabPlanTest, LocalizationSeesWhatTheSimulatorCameraSees) {
  const YAML::Node view = YAML::Load(
      "camera: {width: 640, height: 480, position: [1, 2, 3.5]}\n"
      "tags: [{tag_id: 1, robot_id: 1}, {tag_id: 7, robot_id: 7}, {tag_id: 9, robot_id: 9}]\n");
  const YAML::Node settings = YAML::Load(localizationSettings(
      plan_, YAML::Load("source: {kind: camera, device: 0}\ncamera: {width: 1}\ntags: []\n"
                        "filter: {lost_after: 0.5}\n"),
      view, 3));
  EXPECT_EQ(settings["source"]["kind"].as<std::string>(), "dds");
  EXPECT_EQ(settings["source"]["camera_id"].as<int>(), 3);
  EXPECT_FALSE(settings["source"]["device"]);
  EXPECT_EQ(settings["camera"]["width"].as<int>(), 640);
  EXPECT_EQ(settings["tags"].size(), 3u);
  EXPECT_DOUBLE_EQ(settings["filter"]["lost_after"].as<double>(), 0.5);
}

TEST_F(LabPlanTest, SecurityGivesEachServiceItsOwnIdentity) {
  plan_.dds = securedParticipant(plan_.dds, "/lab/out/security", kLauncherIdentity);
  const auto security = [](const std::string& text) {
    return YAML::Load(text)["dds"]["security"];
  };
  const YAML::Node agent =
      security(agentSettings(plan_, YAML::Load("{}"), scenario_.robots[1]));
  EXPECT_TRUE(agent["enabled"].as<bool>());
  EXPECT_EQ(agent["dir"].as<std::string>(), "/lab/out/security");
  EXPECT_EQ(agent["identity"].as<std::string>(), "agent-7");
  EXPECT_EQ(security(bridgeSettings(plan_, YAML::Load("{}"), "create2"))["identity"].as<std::string>(),
            "bridge");
  EXPECT_EQ(security(simulatorSettings(plan_, YAML::Load("{}")))["identity"].as<std::string>(),
            "simulator");
  const YAML::Node view = YAML::Load("camera: {width: 640}\ntags: []\n");
  EXPECT_EQ(security(localizationSettings(plan_, YAML::Load("{}"), view, 0))["identity"]
                .as<std::string>(),
            "localization");
}

TEST_F(LabPlanTest, SecurityOffWritesNoSecuritySection) {
  EXPECT_FALSE(YAML::Load(bridgeSettings(plan_, YAML::Load("{}"), "create2"))["dds"]["security"]);
}

TEST_F(LabPlanTest, SecurityInitMakesAnIdentityPerRobotWithAGoal) {
  const LabSecurity security{true, {}, "/src/deploy/security/hrvo-security"};
  const std::filesystem::path dir = securityDir(security, "/lab/out");
  EXPECT_EQ(dir, "/lab/out/security");
  EXPECT_EQ(securityInitCommand(security, dir, scenario_),
            (std::vector<std::string>{"/src/deploy/security/hrvo-security", "init",
                                      "/lab/out/security", "--robots", "1,7", "--operator"}));
  EXPECT_EQ(securityDir(LabSecurity{true, "/etc/hrvo/security", {}}, "/lab/out"),
            "/etc/hrvo/security");
}

TEST_F(LabPlanTest, MoreRobotsThanTheLabRunsAreRefused) {
  const config::RobotSpec robot = scenario_.robots[0];
  while (scenario_.robots.size() <= kMaxLabRobots) {
    scenario_.robots.push_back(robot);
    scenario_.robots.back().id = static_cast<int>(scenario_.robots.size()) + 100;
  }
  try {
    requireLabScenario(scenario_, "/lab/scenarios/two.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "/lab/scenarios/two.yaml: robots: the lab runs at most 32 robots and moving "
                 "obstacles (got '33')");
  }
  scenario_.robots.pop_back();
  EXPECT_NO_THROW(requireLabScenario(scenario_, "/lab/scenarios/two.yaml"));
}

TEST_F(LabPlanTest, AScenarioWithoutARobotToNavigateIsRefused) {
  scenario_.robots.erase(scenario_.robots.begin(), scenario_.robots.begin() + 2);  // obstacle 9
  try {
    requireLabScenario(scenario_, "/lab/scenarios/two.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "/lab/scenarios/two.yaml: robots: the lab needs a robot with a goal to navigate "
                 "(got only moving obstacles)");
  }
}

TEST(LabScene, TheSmallestTagIsEightCellsAtTheDecimatedResolution) {
  // tag36h11's detected square is 8 cells, at 1.25 decimated pixels per cell.
  EXPECT_DOUBLE_EQ(minTagPixels(2.0), 20.0);
  EXPECT_DOUBLE_EQ(minTagPixels(1.0), 10.0);
  EXPECT_DOUBLE_EQ(loadLabScene(loadLabConfig(HRVO_LAB_CONFIG)).quad_decimate, 2.0);
}

TEST_F(LabPlanTest, FaultsMustNameWhatTheyActOn) {
  const LabScene scene = loadLabScene(loadLabConfig(HRVO_LAB_CONFIG));
  const std::filesystem::path file = "/lab/scenarios/two.yaml";
  // A hidden tag on the moving obstacle, a link fault on a robot, a camera stall: all act.
  EXPECT_NO_THROW(requireLabScene(scenario_, file, scene,
                                  {"tag_hidden:9:1:2", "link_drop:7:0:1", "camera_stall:3:1"}));
  const auto error = [&](const std::string& spec) -> std::string {
    try {
      requireLabScene(scenario_, file, scene, {spec});
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error("link_drop:9:1:2"),
            "--fault: /lab/scenarios/two.yaml has no robot 9 with a serial link (got "
            "'link_drop:9:1:2')");
  EXPECT_EQ(error("tag_hidden:3:1:2"),
            "--fault: /lab/scenarios/two.yaml has no robot or moving obstacle 3 (got "
            "'tag_hidden:3:1:2')");
  EXPECT_EQ(error("link_drop:1:-1:2"),
            "--fault: expected link_drop:ROBOT:START:DURATION, camera_stall:START:DURATION, "
            "latency:ROBOT:START:DURATION:LATENCY, wheel_drop:ROBOT:START:DURATION or "
            "tag_hidden:ROBOT:START:DURATION (got 'link_drop:1:-1:2')");
}

TEST(LabScene, ShippedLabScenariosFitTheCameraTheyRunWith) {
  // The lab's own scenarios (tests/integration/lab) and the larger ones with the 2048x1536 camera.
  const LabScene scene = loadLabScene(loadLabConfig(HRVO_LAB_CONFIG));
  const LabScene hd = loadLabScene(loadLabConfig(HRVO_LAB_HD_CONFIG));
  const std::pair<const char*, const LabScene*> cases[] = {
      {"four_corners", &scene},     {"moving_obstacle", &scene},
      {"four_corners_5hz", &scene}, {"four_corners_dropouts", &scene},
      {"headon", &scene},           {"circle_8", &scene},
      {"circle_16", &hd},           {"circle_16_dropouts", &hd},
      {"parked_in_the_way", &hd},   {"random_room_20", &hd},
      {"random_room_32", &hd},      {"grid_goals_16", &hd}};
  for (const auto& [name, lab_scene] : cases) {
    const std::filesystem::path file =
        std::filesystem::path(HRVO_SCENARIO_DIR) / (std::string(name) + ".yaml");
    const config::Scenario scenario = config::loadScenario(file);
    EXPECT_NO_THROW(requireLabScenario(scenario, file)) << name;
    EXPECT_NO_THROW(requireLabScene(scenario, file, *lab_scene, {})) << name;
    // None has an arena: the agents get the camera's view, and every start and goal is in it.
    EXPECT_TRUE(agentMap(scenario, simulator::makeCamera(scenario, lab_scene->simulator.camera),
                         lab_scene->simulator.appearance.robot_height)
                    .arena)
        << name;
  }
}

// A camera 4 m above the origin seeing exactly x in [-2, 2], y in [-1, 1] of the floor:
// f = min(1000 / 4, 500 / 2) * 4 = 1000 px, the image's outer edges at u = -0.5, 999.5 are
// (u - 499.5) / 1000 * 4 = -+2 m, v = -0.5, 499.5 are y = +-1 m.
vision::CameraModel wideCamera() {
  return vision::CameraModel::overhead(1000, 500, Eigen::Vector2d(-2.0, -1.0),
                                       Eigen::Vector2d(2.0, 1.0), 4.0);
}

void expectPolygon(const arena::Polygon& actual, const arena::Polygon& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  // Same vertices counter-clockwise, from any start.
  const auto first = std::find_if(actual.begin(), actual.end(), [&](const Eigen::Vector2d& p) {
    return (p - expected[0]).norm() < 1e-9;
  });
  ASSERT_NE(first, actual.end());
  const std::size_t offset = static_cast<std::size_t>(first - actual.begin());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_LT((actual[(i + offset) % actual.size()] - expected[i]).norm(), 1e-9) << i;
  }
}

TEST(LabView, TheFootprintIsTheImageCornersSeenOnThePlane) {
  const std::optional<arena::Polygon> floor = viewFootprint(wideCamera(), 0.0);
  ASSERT_TRUE(floor);
  expectPolygon(*floor, {{-2.0, -1.0}, {2.0, -1.0}, {2.0, 1.0}, {-2.0, 1.0}});
  // 0.08 m up the view is 3.92 / 4 of the floor's.
  const std::optional<arena::Polygon> tags = viewFootprint(wideCamera(), 0.08);
  ASSERT_TRUE(tags);
  expectPolygon(*tags, {{-1.96, -0.98}, {1.96, -0.98}, {1.96, 0.98}, {-1.96, 0.98}});
  // A plane above the camera is not seen.
  EXPECT_FALSE(viewFootprint(wideCamera(), 5.0));
}

TEST(LabView, ThroughADistortingLensTheFootprintFollowsTheImageEdges) {
  const vision::CameraModel straight = wideCamera();
  vision::Distortion barrel;
  barrel.k1 = -0.1;
  const vision::CameraModel lens(straight.width(), straight.height(), straight.intrinsics(), barrel,
                                 straight.X_FloorCamera());
  const std::optional<arena::Polygon> floor = viewFootprint(lens, 0.0);
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->size(), 32U);
  EXPECT_GT(arena::signedArea(*floor), 0.0);
  for (const Eigen::Vector2d& p_W : *floor) {
    const std::optional<Eigen::Vector2d> pixel = lens.project({p_W.x(), p_W.y(), 0.0});
    ASSERT_TRUE(pixel);
    // On the image's border.
    const bool on_border = std::abs(pixel->x() + 0.5) < 1e-6 ||
                           std::abs(pixel->x() - 999.5) < 1e-6 ||
                           std::abs(pixel->y() + 0.5) < 1e-6 || std::abs(pixel->y() - 499.5) < 1e-6;
    EXPECT_TRUE(on_border) << pixel->transpose();
  }
}

const char* const kOpenFloor = R"(
name: open
time_step: 0.1
max_time: 30
kinematics: differential_drive
robots:
  - {id: 1, start: [-1, 0, 0], goal: [1, 0], radius: 0.2}
  - {id: 2, start: [0, 0.3, 0], goal: [0, -0.3], radius: 0.17}
obstacles:
  - [[0.5, 0.5], [0.7, 0.5], [0.7, 0.7]]
)";

TEST(LabView, WithoutAnArenaTheAgentsStayInTheCamerasView) {
  const config::Scenario scenario = config::parseScenario(kOpenFloor, "open.yaml");
  const arena::StaticMap map = agentMap(scenario, wideCamera(), 0.08);
  // The tags' view (x +-1.96, y +-0.98) shrunk by the largest radius, 0.2; the obstacle kept.
  ASSERT_TRUE(map.arena);
  expectPolygon(*map.arena, {{-1.76, -0.78}, {1.76, -0.78}, {1.76, 0.78}, {-1.76, 0.78}});
  EXPECT_EQ(map.obstacles, scenario.map.obstacles);

  // The scenario's own arena is kept.
  config::Scenario walled = scenario;
  walled.map.arena = arena::Polygon{{-1.5, -0.6}, {1.5, -0.6}, {1.5, 0.6}, {-1.5, 0.6}};
  EXPECT_EQ(*agentMap(walled, wideCamera(), 0.08).arena, *walled.map.arena);

  // A goal within its radius of the view's edge: no default arena (the agent would start or
  // end against a wall); so too a camera that does not see the plane.
  config::Scenario edge = scenario;
  edge.robots[0].goal_W = Eigen::Vector2d(1.6, 0.0);  // 0.16 m from x = 1.76
  EXPECT_FALSE(agentMap(edge, wideCamera(), 0.08).arena);
  EXPECT_FALSE(agentMap(scenario, wideCamera(), 5.0).arena);
}

TEST(LabScene, ARobotTooSmallForItsTagIsRefused) {
  const LabScene scene = loadLabScene(loadLabConfig(HRVO_LAB_CONFIG));
  config::Scenario scenario = config::parseScenario(kScenario, "two.yaml");
  // The printed square of the 0.15 m tag is 0.1875 m: radius >= 0.1875 / sqrt(2) = 0.132583 m.
  scenario.robots[1].radius = 0.1325;
  try {
    requireLabScene(scenario, "/lab/two.yaml", scene, {});
    FAIL() << "no error";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.what(),
              "/lab/two.yaml: robots[1].radius: robot 7 is too small to carry the "
              "lab's tag: the printed square of a 0.15 m tag (" +
                  scene.simulator_file.string() +
                  ": robots.tag_size) needs a radius >= 0.132583 m (got '0.1325')");
  }
  scenario.robots[1].radius = 0.1326;
  EXPECT_NO_THROW(requireLabScene(scenario, "/lab/two.yaml", scene, {}));
}

TEST(LabConfig, ShippedFileLoadsAndErrorsNameTheKey) {
  const LabConfig lab = loadLabConfig(HRVO_LAB_CONFIG);
  EXPECT_TRUE(std::filesystem::is_regular_file(lab.agent_template));
  EXPECT_TRUE(std::filesystem::is_regular_file(lab.dds.profiles_file));
  EXPECT_DOUBLE_EQ(lab.figure_disc_period, 1.25);
  EXPECT_FALSE(lab.security.enabled);
  EXPECT_TRUE(std::filesystem::is_regular_file(lab.security.tool));
}

/// A lab file beside the shipped one's templates, with `extra` appended.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a name, then what is appended.
std::filesystem::path labFile(const std::string& name, const std::string& extra,
                              const std::string& dds_extra = "") {
  const std::filesystem::path shipped = std::filesystem::absolute(HRVO_LAB_CONFIG).parent_path();
  std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << "dds: {" << dds_extra << "profiles_file: " << (shipped / "../dds/hrvo_qos.xml").string()
                      << "}\ntemplates: {simulator: " << (shipped / "../simulator/four_corners.yaml").string()
                      << ", localization: " << (shipped / "../localization/four_corners.yaml").string()
                      << ", bridge: " << (shipped / "../bridge/bridge.yaml").string()
                      << ", agent: " << (shipped / "../agent/agent.yaml").string() << "}\n"
                      << extra;
  return file;
}

std::string labError(const std::filesystem::path& file) {
  try {
    loadLabConfig(file);
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(LabConfig, ReadsTheSecuritySwitch) {
  const std::filesystem::path shipped = std::filesystem::absolute(HRVO_LAB_CONFIG).parent_path();
  const std::string tool = (shipped / "../../deploy/security/hrvo-security").string();
  const LabConfig lab = loadLabConfig(
      labFile("lab_security_on.yaml", "security: {enabled: true, dir: sec, tool: " + tool + "}\n"));
  EXPECT_TRUE(lab.security.enabled);
  EXPECT_EQ(lab.security.dir, std::filesystem::temp_directory_path() / "sec");
  EXPECT_TRUE(std::filesystem::is_regular_file(lab.security.tool));
  EXPECT_FALSE(lab.dds.security.enabled);  // the runner gives each process its identity
}

TEST(LabConfig, SecurityErrorsNameTheKey) {
  const auto file = labFile("lab_security_bad.yaml", "security: {enabled: true, tool: /no/tool}\n");
  EXPECT_EQ(labError(file), file.string() + ": security.tool: no such file (got '/no/tool')");
  // dds.security in a lab file: each service has its own identity, so it is refused.
  const auto in_dds = labFile("lab_security_dds.yaml", "",
                              "security: {enabled: true, dir: s, identity: lab}, ");
  EXPECT_EQ(labError(in_dds),
            in_dds.string() +
                ": dds.security: the lab sets security at the top level (each service has its own "
                "identity): use security: {enabled, dir, tool} (got '{enabled: true, dir: s, "
                "identity: lab}')");
}

}  // namespace
}  // namespace hrvo::lab
