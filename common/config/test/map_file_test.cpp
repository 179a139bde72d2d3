// SPDX-License-Identifier: Apache-2.0
#include "hrvo/config/map_file.h"

#include <gtest/gtest.h>

#include <string>

namespace hrvo::config {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseMapFile(yaml, "lab_map.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(MapFile, ParsesArenaAndObstacles) {
  const arena::StaticMap map = parseMapFile(
      "arena: [[-2, -2], [2, -2], [2, 2], [-2, 2]]\nobstacles:\n  - [[0, 0], [1, 0], [0, 1]]\n",
      "lab_map.yaml");
  ASSERT_TRUE(map.arena.has_value());
  ASSERT_EQ(map.obstacles.size(), 1U);
  EXPECT_EQ(map.obstacles[0][2], Vector2(0, 1));
  EXPECT_TRUE(parseMapFile("obstacles: []\n", "lab_map.yaml").empty());
}

TEST(MapFile, BadInputNamesFileKeyAndValue) {
  EXPECT_EQ(errorOf("robots: []\n"),
            "lab_map.yaml: robots: unknown key (a map file has arena and obstacles) (got '[]')");
  EXPECT_EQ(errorOf("arena: [[0, 0], [0, 1], [1, 0]]\n"),
            "lab_map.yaml: arena: is clockwise (got '[[0, 0], [0, 1], [1, 0]]')");
  EXPECT_EQ(errorOf(""), "lab_map.yaml: (document): empty document");
}

// 334 triangles (1002 vertices) are more than a roadmap is built for at start-up.
TEST(MapFile, AMapOfMoreThanAThousandVerticesIsRefused) {
  std::string yaml = "obstacles:\n";
  for (int k = 0; k < 334; ++k) {
    const std::string x = std::to_string(2 * k);
    yaml.append("  - [[").append(x).append(", 0], [").append(x).append(".5, 0], [");
    yaml.append(x).append(", 0.5]]\n");
  }
  EXPECT_EQ(errorOf(yaml),
            "lab_map.yaml: obstacles[333]: the map has more than 1000 vertices (arena and obstacles "
            "together) (got '1002 vertices so far')");
}

TEST(MapFile, MissingFileIsAnError) {
  EXPECT_THROW(loadMapFile("no_such_dir/lab_map.yaml"), ConfigError);
}

}  // namespace
}  // namespace hrvo::config
