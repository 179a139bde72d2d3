// SPDX-License-Identifier: Apache-2.0
// What a run checks and stages before it starts a process.
#include "lab_staging.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "hrvo/config/map_file.h"
#include "hrvo/config/scenario.h"
#include "lab_plan.h"

namespace hrvo::lab {
namespace {

namespace fs = std::filesystem;

class StagingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hrvo_lab_staging_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(WrapCommand, FillsThePlaceholdersOfEveryWordOfThePrefix) {
  const std::vector<std::string> prefix = {"hrvo-netns",  "exec",    "--host", "{id}", "--name",
                                           "{name}-{id}", "--mount", "{out}",  "--"};
  EXPECT_EQ(
      wrapCommand(&prefix, "7", "agent_7", "/tmp/out", {"hrvo-agent", "--robot-id", "7"}),
      (std::vector<std::string>{"hrvo-netns", "exec", "--host", "7", "--name", "agent_7-7",
                                "--mount", "/tmp/out", "--", "hrvo-agent", "--robot-id", "7"}));
  EXPECT_EQ(wrapCommand(nullptr, "7", "agent_7", "/tmp/out", {"hrvo-agent"}),
            std::vector<std::string>{"hrvo-agent"});
  // A value holding a placeholder's text is not expanded again.
  const std::vector<std::string> twice = {"{name}"};
  EXPECT_EQ(wrapCommand(&twice, "", "{name}", "/o", {}), std::vector<std::string>{"{name}"});
}

TEST(SharedMemoryNeed, CountsEveryParticipantNotBehindAPrefix) {
  const SharedMemoryNeed all = sharedMemoryNeed(512, 8192, {}, 4);
  EXPECT_EQ(all.participants, 1 + 1 + 1 + 1 + 4);
  EXPECT_EQ(all.bytes, 512u * 7 + 8192u);
  // Agents in network namespaces have their own /dev/shm.
  const SharedMemoryNeed netns = sharedMemoryNeed(512, 8192, {{"agent", {"wrap"}}}, 4);
  EXPECT_EQ(netns.participants, 4);
  EXPECT_EQ(netns.bytes, 512u * 3 + 8192u);
}

TEST_F(StagingTest, NotEnoughRoomForTheResultsIsRefusedUpFront) {
  config::Scenario scenario;
  scenario.max_time = 60.0;
  scenario.robots.resize(4);
  EXPECT_GT(resultBytes(scenario, 3600.0), resultBytes(scenario, std::nullopt));
  EXPECT_NO_THROW(requireFreeSpace(dir_ / "not" / "yet", 1));
  try {
    requireFreeSpace(dir_ / "out", std::numeric_limits<std::uintmax_t>::max() / 2);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    const std::string text = error.what();
    EXPECT_EQ(text.rfind((dir_ / "out").string() + ": ", 0), 0u) << text;
    EXPECT_NE(text.find(" MiB free, the run's results need up to "), std::string::npos) << text;
    EXPECT_NE(text.find("choose another --out"), std::string::npos) << text;
  }
}

TEST(ClaimDomain, ASecondClaimOfTheSameDomainNamesTheHolder) {
  const int domain = 229;  // a domain no test uses
  sys::UniqueFd first = claimDomain(domain);
  ASSERT_TRUE(first);
  try {
    claimDomain(domain);
    FAIL() << "claimed twice";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "domain 229 is in use by another hrvo-lab on this machine (pid " +
                  std::to_string(::getpid()) + "): choose another --domain");
  }
  first.reset();
  EXPECT_TRUE(claimDomain(domain)) << "free again once released";
}

TEST_F(StagingTest, AMissingBinaryNamesWhereItLookedAndTheFlag) {
  try {
    findBinary("hrvo-nothing", dir_);
    FAIL() << "found";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), "hrvo-nothing: not found (looked at " +
                                             (dir_ / "hrvo-nothing").string() +
                                             "; --bin-dir DIR names the services' directory)");
  }
  const fs::path tool = dir_ / "hrvo-tool";
  std::ofstream(tool) << "#!/bin/sh\n";
  fs::permissions(tool, fs::perms::owner_all);
  EXPECT_EQ(findBinary("hrvo-tool", dir_), tool);
}

TEST(DefaultLabConfig, InstalledReadsTheInstalledConfigsAndTheBuildTreeTheSourceTree) {
  const fs::path source = "/src/hrvo/config/lab/lab.yaml";
  EXPECT_EQ(defaultLabConfig("/usr/local/bin", source), "/etc/hrvo/lab/lab.yaml");
  EXPECT_EQ(defaultLabConfig("/opt/hrvo/bin", source), "/opt/hrvo/etc/hrvo/lab/lab.yaml");
  EXPECT_EQ(defaultLabConfig("/src/hrvo/build/services/lab", source), source);
}

TEST_F(StagingTest, FilesAreCopiedBesideTheRunAndEarlierOutputsNamed) {
  const fs::path original = dir_ / "scenario_source.yaml";
  std::ofstream(original) << "name: x\n";
  fs::create_directories(dir_ / "config");
  const fs::path copy = copyInto(dir_ / "config", original, "scenario.yaml");
  EXPECT_EQ(readFile(copy), "name: x\n");
  EXPECT_EQ(copyInto(dir_ / "config", copy, "scenario.yaml"), copy) << "already there";
  writeFile(dir_ / "config" / "a.yaml", "a: 1\n");
  EXPECT_EQ(loadYaml(dir_ / "config" / "a.yaml")["a"].as<int>(), 1);
  EXPECT_THROW(readFile(dir_ / "missing"), std::runtime_error);
  std::ofstream(dir_ / "bad.yaml") << "a: [1\n";
  EXPECT_THROW(loadYaml(dir_ / "bad.yaml"), config::ConfigError);
  const auto outputs = earlierOutputs(dir_, dir_ / "run");
  for (const char* name : {"trace.csv", "metrics.json", "trace.png", "soak.json"}) {
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), dir_ / name), outputs.end()) << name;
  }
}

const char* const kRoom = R"(
name: room
time_step: 0.1
max_time: 30
kinematics: differential_drive
arena: [[-2, -2], [2, -2], [2, 2], [-2, 2]]
obstacles:
  - [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
  - [[1.1, 1.2], [1.5, 1.25], [1.3, 1.7]]
robots:
  - {id: 1, start: [-1.5, 0, 0], goal: [1.5, 0]}
  - {id: 2, start: [1.5, -1, 0], goal: [-1.5, 1]}
)";

TEST_F(StagingTest, TheAgentsGetTheScenariosMapInOneFileBesideTheirSettings) {
  const config::Scenario scenario = config::parseScenario(kRoom, "room.yaml");
  const RunPlan plan{scenario, dir_ / "scenario.yaml", dir_ / "run",
                     dds::ParticipantConfig{"/lab/qos.xml", "hrvo_default", 7},
                     stageAgentMap(dir_, scenario.map, scenario.name)};
  EXPECT_EQ(plan.map_file, "map.yaml");
  // Read back as the agent reads it: relative to its settings file, with the strict loader.
  for (const config::RobotSpec& robot : scenario.robots) {
    const fs::path settings = dir_ / ("agent_" + std::to_string(robot.id) + ".yaml");
    writeFile(settings, agentSettings(plan, YAML::Load("{}"), robot));
    const YAML::Node agent = loadYaml(settings);
    ASSERT_TRUE(agent["map"]) << robot.id;
    const arena::StaticMap map =
        config::loadMapFile(settings.parent_path() / agent["map"].as<std::string>());
    ASSERT_TRUE(map.arena);
    EXPECT_EQ(*map.arena, *scenario.map.arena);
    EXPECT_EQ(map.obstacles, scenario.map.obstacles);  // 0.6, 1.1, ... exactly
  }
}

TEST_F(StagingTest, AScenarioWithoutAMapGivesTheAgentsNone) {
  config::Scenario scenario = config::parseScenario(kRoom, "room.yaml");
  EXPECT_EQ(stageAgentMap(dir_, scenario.map, scenario.name), "map.yaml");
  // Obstacles only: the map file has no arena, and the agents' room is the open plane.
  config::Scenario obstacles_only = scenario;
  obstacles_only.map.arena.reset();
  ASSERT_EQ(stageAgentMap(dir_, obstacles_only.map, scenario.name), "map.yaml");
  const arena::StaticMap read = config::loadMapFile(dir_ / "map.yaml");
  EXPECT_FALSE(read.arena);
  EXPECT_EQ(read.obstacles.size(), 2U);
  // No map: no file (an earlier run's is gone) and no `map` in the agents' settings.
  scenario.map = {};
  const RunPlan plan{scenario, dir_ / "scenario.yaml", dir_ / "run",
                     dds::ParticipantConfig{"/lab/qos.xml", "hrvo_default", 7},
                     stageAgentMap(dir_, scenario.map, scenario.name)};
  EXPECT_TRUE(plan.map_file.empty());
  EXPECT_FALSE(fs::exists(dir_ / "map.yaml"));
  EXPECT_FALSE(YAML::Load(agentSettings(plan, YAML::Load("{}"), scenario.robots[0]))["map"]);
}

}  // namespace
}  // namespace hrvo::lab
