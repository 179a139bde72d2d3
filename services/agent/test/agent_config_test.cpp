// SPDX-License-Identifier: Apache-2.0
#include "agent_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hrvo/config/yaml_map.h"

namespace hrvo::agent {
namespace {

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a name, then what the file holds.
std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

const std::string kDds = "dds: {profiles_file: " + std::string(HRVO_DDS_QOS_FILE) + "}\n";

TEST(AgentConfig, ShippedFileLoads) {
  const auto file = std::filesystem::path(HRVO_DDS_QOS_FILE).parent_path().parent_path() /
                    "agent" / "agent.yaml";
  const AgentSettings settings = loadAgentSettings(file, 3);
  EXPECT_EQ(settings.core.robot_id, 3);
  EXPECT_DOUBLE_EQ(settings.core.planner.obstacle.safety_margin, 0.08);
  EXPECT_DOUBLE_EQ(settings.core.stale_after, 0.5);
  EXPECT_EQ(settings.ownership_strength, 10u);
  EXPECT_TRUE(std::filesystem::exists(settings.dds.profiles_file));
}

TEST(AgentConfig, DefaultsWhenOnlyDdsIsGiven) {
  const AgentSettings settings = loadAgentSettings(writeFile("agent_min.yaml", kDds), 1);
  EXPECT_EQ(settings.core.max_neighbors, 10);
  EXPECT_EQ(settings.core.planner.mode, AvoidanceMode::kHrvo);
}

TEST(AgentConfig, BadValuesNameFileKeyAndValue) {
  const auto mode = writeFile("agent_mode.yaml", kDds + "avoidance: {mode: orca}\n");
  EXPECT_THROW(
      {
        try {
          loadAgentSettings(mode, 1);
        } catch (const config::ConfigError& error) {
          EXPECT_EQ(std::string(error.what()),
                    mode.string() + ": avoidance.mode: must be one of hrvo, rvo, vo (got 'orca')");
          throw;
        }
      },
      config::ConfigError);
  const auto unknown = writeFile("agent_unknown.yaml", kDds + "timing: {stale: 1.0}\n");
  EXPECT_THROW(
      {
        try {
          loadAgentSettings(unknown, 1);
        } catch (const config::ConfigError& error) {
          EXPECT_EQ(std::string(error.what()),
                    unknown.string() + ": timing.stale: unknown key (got '1.0')");
          throw;
        }
      },
      config::ConfigError);
  const auto negative = writeFile("agent_negative.yaml", kDds + "robot: {wheel_base: -0.2}\n");
  EXPECT_THROW(
      {
        try {
          loadAgentSettings(negative, 1);
        } catch (const config::ConfigError& error) {
          EXPECT_EQ(std::string(error.what()),
                    negative.string() + ": robot.wheel_base: must be > 0 (got '-0.2')");
          throw;
        }
      },
      config::ConfigError);
}

// The map file is read relative to the settings; a missing or bad one is named from the
// settings' `map` key, with the map file's own message after it.
TEST(AgentConfig, MapIsLoadedBesideTheSettingsAndABadOneNamesTheKey) {
  writeFile("agent_map_room.yaml", "arena: [[-2, -2], [2, -2], [2, 2], [-2, 2]]\n");
  const AgentSettings settings =
      loadAgentSettings(writeFile("agent_map.yaml", kDds + "map: agent_map_room.yaml\n"), 1);
  ASSERT_NE(settings.core.map, nullptr);
  ASSERT_TRUE(settings.core.map->arena.has_value());
  EXPECT_EQ(settings.core.map->arena->size(), 4U);
  const auto missing = writeFile("agent_map_missing.yaml", kDds + "map: no_such_map.yaml\n");
  try {
    loadAgentSettings(missing, 1);
    ADD_FAILURE() << "no error for a missing map";
  } catch (const config::ConfigError& error) {
    const std::string expected_start = missing.string() + ": map: bad map file: ";
    EXPECT_EQ(std::string(error.what()).substr(0, expected_start.size()), expected_start)
        << error.what();
  }
}

}  // namespace
}  // namespace hrvo::agent
