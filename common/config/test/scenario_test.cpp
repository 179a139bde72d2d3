// SPDX-License-Identifier: Apache-2.0
#include "hrvo/config/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace hrvo::config {
namespace {

const std::string kOrigin = "four.yaml";

/// The message of the ScenarioError that parsing `yaml` throws, or "<no error>".
std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, kOrigin);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "<no error>";
}

/// A valid scenario header; tests append `robots:` and optional sections.
const std::string kHeader = R"(name: four_corners
time_step: 0.0667
max_time: 60.0
kinematics: differential_drive
)";

/// Two valid robots that do not overlap.
const std::string kTwoRobots = R"(robots:
  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [-1.5, 1.5]}
)";

std::string withHeader(const std::string& rest) { return kHeader + rest; }

// ---------------------------------------------------------------------------------------------
// Valid scenarios.

TEST(ParseScenario, FullScenarioParsesToTheFileValues) {
  const Scenario scenario = parseScenario(R"(name: four_corners
time_step: 0.0667
max_time: 60.0
kinematics: differential_drive
defaults:
  radius: 0.2
  pref_speed: 0.3
  max_speed: 0.6
  wheel_base: 0.25
  goal_radius: 0.1
  neighbor_dist: 4.0
  max_neighbors: 6
  cooperative: true
robots:
  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 9, start: [-3.0, 0.0, 0.0], velocity: [0.3, 0.0], cooperative: false}
sensing: {position_sigma: 0.002, velocity_sigma: 0.05, latency: 0.05, rate_hz: 15}
)",
                                          kOrigin);
  EXPECT_EQ(scenario.name, "four_corners");
  EXPECT_DOUBLE_EQ(scenario.time_step, 0.0667);
  EXPECT_DOUBLE_EQ(scenario.max_time, 60.0);
  EXPECT_EQ(scenario.kinematics, Kinematics::kDifferentialDrive);
  ASSERT_EQ(scenario.robots.size(), 2U);

  const RobotSpec& robot = scenario.robots[0];
  EXPECT_EQ(robot.id, 1);
  EXPECT_DOUBLE_EQ(robot.start_W.x(), -1.5);
  EXPECT_DOUBLE_EQ(robot.start_W.y(), -1.5);
  EXPECT_DOUBLE_EQ(robot.start_heading, 0.785);
  ASSERT_TRUE(robot.goal_W.has_value());
  EXPECT_DOUBLE_EQ(robot.goal_W->x(), 1.5);
  EXPECT_DOUBLE_EQ(robot.goal_W->y(), 1.5);
  EXPECT_FALSE(robot.velocity_W.has_value());
  EXPECT_TRUE(robot.cooperative);
  EXPECT_DOUBLE_EQ(robot.radius, 0.2);
  EXPECT_DOUBLE_EQ(robot.pref_speed, 0.3);
  EXPECT_DOUBLE_EQ(robot.max_speed, 0.6);
  EXPECT_DOUBLE_EQ(robot.wheel_base, 0.25);
  EXPECT_DOUBLE_EQ(robot.goal_radius, 0.1);
  EXPECT_DOUBLE_EQ(robot.neighbor_dist, 4.0);
  EXPECT_EQ(robot.max_neighbors, 6);

  ASSERT_TRUE(scenario.sensing.has_value());
  EXPECT_DOUBLE_EQ(scenario.sensing->position_sigma, 0.002);
  EXPECT_DOUBLE_EQ(scenario.sensing->velocity_sigma, 0.05);
  EXPECT_DOUBLE_EQ(scenario.sensing->latency, 0.05);
  EXPECT_DOUBLE_EQ(scenario.sensing->rate_hz, 15.0);
}

TEST(ParseScenario, MovingObstacleParses) {
  const Scenario scenario = parseScenario(withHeader(R"(robots:
  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 9, start: [-3.0, 0.0, 0.0], velocity: [0.3, -0.1], cooperative: false}
)"),
                                          kOrigin);
  ASSERT_EQ(scenario.robots.size(), 2U);
  const RobotSpec& obstacle = scenario.robots[1];
  EXPECT_EQ(obstacle.id, 9);
  EXPECT_FALSE(obstacle.cooperative);
  EXPECT_FALSE(obstacle.goal_W.has_value());
  ASSERT_TRUE(obstacle.velocity_W.has_value());
  EXPECT_DOUBLE_EQ(obstacle.velocity_W->x(), 0.3);
  EXPECT_DOUBLE_EQ(obstacle.velocity_W->y(), -0.1);
  EXPECT_DOUBLE_EQ(obstacle.start_W.x(), -3.0);
}

TEST(ParseScenario, StructDefaultsApplyWhenNothingIsGiven) {
  const Scenario scenario = parseScenario(withHeader(kTwoRobots), kOrigin);
  const RobotSpec expected;
  for (const RobotSpec& robot : scenario.robots) {
    EXPECT_TRUE(robot.cooperative);
    EXPECT_DOUBLE_EQ(robot.radius, expected.radius);
    EXPECT_DOUBLE_EQ(robot.pref_speed, expected.pref_speed);
    EXPECT_DOUBLE_EQ(robot.max_speed, expected.max_speed);
    EXPECT_DOUBLE_EQ(robot.wheel_base, expected.wheel_base);
    EXPECT_DOUBLE_EQ(robot.goal_radius, expected.goal_radius);
    EXPECT_DOUBLE_EQ(robot.neighbor_dist, expected.neighbor_dist);
    EXPECT_EQ(robot.max_neighbors, expected.max_neighbors);
  }
  EXPECT_FALSE(scenario.sensing.has_value());
}

TEST(ParseScenario, DefaultsApplyAndPerRobotOverridesWin) {
  const Scenario scenario =
      parseScenario(withHeader(R"(defaults: {radius: 0.3, pref_speed: 0.2, max_neighbors: 3}
robots:
  - {id: 1, start: [-1.5, -1.5, 0.0], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 0.0], goal: [-1.5, 1.5], radius: 0.1, max_neighbors: 0,
     goal_radius: 0.2}
)"),
                    kOrigin);
  ASSERT_EQ(scenario.robots.size(), 2U);
  const RobotSpec& first = scenario.robots[0];
  EXPECT_DOUBLE_EQ(first.radius, 0.3);
  EXPECT_DOUBLE_EQ(first.pref_speed, 0.2);
  EXPECT_EQ(first.max_neighbors, 3);
  EXPECT_DOUBLE_EQ(first.goal_radius, RobotSpec{}.goal_radius);

  const RobotSpec& second = scenario.robots[1];
  EXPECT_DOUBLE_EQ(second.radius, 0.1);
  EXPECT_DOUBLE_EQ(second.pref_speed, 0.2);
  EXPECT_EQ(second.max_neighbors, 0);
  EXPECT_DOUBLE_EQ(second.goal_radius, 0.2);
}

TEST(ParseScenario, SensingRateDefaultsToOneOverTimeStep) {
  const Scenario scenario = parseScenario(R"(name: s
time_step: 0.05
max_time: 10
kinematics: holonomic
robots: [{id: 0, start: [0, 0, 0], goal: [1, 0]}]
sensing: {position_sigma: 0.01}
)",
                                          kOrigin);
  EXPECT_EQ(scenario.kinematics, Kinematics::kHolonomic);
  ASSERT_TRUE(scenario.sensing.has_value());
  EXPECT_DOUBLE_EQ(scenario.sensing->rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(scenario.sensing->position_sigma, 0.01);
  EXPECT_DOUBLE_EQ(scenario.sensing->velocity_sigma, 0.0);
  EXPECT_DOUBLE_EQ(scenario.sensing->latency, 0.0);
}

TEST(ParseScenario, SensingDropoutsParse) {
  const Scenario scenario = parseScenario(
      withHeader(kTwoRobots + "sensing: {dropout_rate: 0.05, dropout_duration: 1.5}\n"), kOrigin);
  ASSERT_TRUE(scenario.sensing.has_value());
  EXPECT_DOUBLE_EQ(scenario.sensing->dropout_rate, 0.05);
  EXPECT_DOUBLE_EQ(scenario.sensing->dropout_duration, 1.5);
}

TEST(ParseScenario, SensingWithoutDropoutKeysHasNoDropouts) {
  const Scenario scenario =
      parseScenario(withHeader(kTwoRobots + "sensing: {position_sigma: 0.01}\n"), kOrigin);
  ASSERT_TRUE(scenario.sensing.has_value());
  EXPECT_DOUBLE_EQ(scenario.sensing->dropout_rate, 0.0);
  EXPECT_DOUBLE_EQ(scenario.sensing->dropout_duration, 1.0);
}

TEST(ParseScenario, EmptySensingMappingUsesZeroNoiseAndTheStepRate) {
  const Scenario scenario = parseScenario(withHeader(kTwoRobots + "sensing: {}\n"), kOrigin);
  ASSERT_TRUE(scenario.sensing.has_value());
  EXPECT_DOUBLE_EQ(scenario.sensing->rate_hz, 1.0 / 0.0667);
}

TEST(ParseScenario, RobotsTouchingExactlyDoNotOverlap) {
  // Centres 0.5 m apart, radii 0.25 + 0.25 = 0.5 m (exact in binary): touching is allowed.
  EXPECT_EQ(errorOf(withHeader(R"(defaults: {radius: 0.25}
robots:
  - {id: 1, start: [0, 0, 0], goal: [1, 0]}
  - {id: 2, start: [0.5, 0, 0], goal: [1, 1]}
)")),
            "<no error>");
}

TEST(ParseScenario, GoalsOnAHalfMetreGridAreReachable) {
  // Goals 0.5 m apart (grid_goals_16): 0.5 >= radii sum 0.34 m.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-3, 0, 0], goal: [0, 0]}
  - {id: 2, start: [3, 0, 0], goal: [0.5, 0]}
  - {id: 3, start: [0, 3, 0], goal: [0, 0.5]}
  - {id: 4, start: [0, -3, 0], goal: [0.5, 0.5]}
)")),
            "<no error>");
}

TEST(ParseScenario, GoalsAsCloseAsTheGoalRadiiAllowAreReachable) {
  // Goals 0.25 m apart, radii 0.25 + 0.25 = 0.5 m, goal radii 0.125 + 0.125 = 0.25 m (all exact
  // in binary): each robot stops 0.125 m short of its goal and they touch.
  EXPECT_EQ(errorOf(withHeader(R"(defaults: {radius: 0.25, goal_radius: 0.125}
robots:
  - {id: 1, start: [-2, 0, 0], goal: [0, 0]}
  - {id: 2, start: [2, 0, 0], goal: [0.25, 0]}
)")),
            "<no error>");
}

TEST(ParseScenario, AGoalOnAMovingObstaclesStartIsReachable) {
  // The obstacle leaves its start: only one that stands still keeps a goal out.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-2, 0, 0], goal: [0, 0]}
  - {id: 9, start: [0, 0, 0], velocity: [0, 0.3], cooperative: false}
)")),
            "<no error>");
}

TEST(ParseScenario, NonCooperativeRobotWithGoalIsAllowed) {
  const Scenario scenario = parseScenario(withHeader(R"(robots:
  - {id: 1, start: [0, 0, 0], goal: [1, 0], cooperative: false}
)"),
                                          kOrigin);
  EXPECT_FALSE(scenario.robots[0].cooperative);
}

// ---------------------------------------------------------------------------------------------
// Unknown and duplicate keys.

TEST(ScenarioErrors, UnknownTopLevelKey) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "colour: red\n")),
            "four.yaml: colour: unknown key (got 'red')");
}

TEST(ScenarioErrors, UnknownDefaultsKey) {
  EXPECT_EQ(errorOf(withHeader(std::string("defaults: {radius: 0.2, colour: red}\n") + kTwoRobots)),
            "four.yaml: defaults.colour: unknown key (got 'red')");
}

TEST(ScenarioErrors, PerRobotKeyInDefaults) {
  EXPECT_EQ(errorOf(withHeader(std::string("defaults: {goal: [1, 1]}\n") + kTwoRobots)),
            "four.yaml: defaults.goal: only allowed per robot, not in defaults (got '[1, 1]')");
}

TEST(ScenarioErrors, UnknownRobotKey) {
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [0, 0, 0], goal: [1, 1], colour: red}
)")),
            "four.yaml: robots[0].colour: unknown key (got 'red')");
}

TEST(ScenarioErrors, UnknownSensingKey) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {rate: 15}\n")),
            "four.yaml: sensing.rate: unknown key (got '15')");
}

TEST(ScenarioErrors, UnknownKeyWithStructuredValueIsRenderedInFlowStyle) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "extra:\n  a: [1, 'x']\n  b: ~\n")),
            "four.yaml: extra: unknown key (got '{a: [1, \"x\"], b: null}')");
}

TEST(ScenarioErrors, DuplicateKey) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "max_time: 30\n")),
            "four.yaml: max_time: duplicate key (got '30')");
}

// ---------------------------------------------------------------------------------------------
// Wrong types.

TEST(ScenarioErrors, WordWhereANumberIsExpected) {
  EXPECT_EQ(errorOf(R"(name: four_corners
time_step: 0.0667
max_time: abc
kinematics: differential_drive
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: max_time: expected a number (got 'abc')");
}

TEST(ScenarioErrors, QuotedNumberIsAString) {
  EXPECT_EQ(errorOf(R"(name: four_corners
time_step: "0.1"
max_time: 60
kinematics: differential_drive
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: time_step: expected a number (got '\"0.1\"')");
}

TEST(ScenarioErrors, EmptyValueWhereANumberIsExpected) {
  EXPECT_EQ(errorOf(R"(name: four_corners
time_step:
max_time: 60
kinematics: differential_drive
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: time_step: expected a number (got 'null')");
}

TEST(ScenarioErrors, FractionalId) {
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1.5, start: [0, 0, 0], goal: [1, 1]}]\n")),
            "four.yaml: robots[0].id: expected an integer (got '1.5')");
}

TEST(ScenarioErrors, YesIsNotABoolean) {
  EXPECT_EQ(
      errorOf(withHeader("robots: [{id: 1, start: [0, 0, 0], goal: [1, 1], cooperative: yes}]\n")),
      "four.yaml: robots[0].cooperative: expected true or false (got 'yes')");
}

TEST(ScenarioErrors, DefaultsMustBeAMapping) {
  EXPECT_EQ(errorOf(withHeader(std::string("defaults: [1, 2]\n") + kTwoRobots)),
            "four.yaml: defaults: expected a mapping (got '[1, 2]')");
}

TEST(ScenarioErrors, RobotMustBeAMapping) {
  EXPECT_EQ(errorOf(withHeader("robots: [7]\n")),
            "four.yaml: robots[0]: expected a mapping (got '7')");
}

TEST(ScenarioErrors, RobotsMustBeANonEmptySequence) {
  EXPECT_EQ(errorOf(withHeader("robots: []\n")),
            "four.yaml: robots: expected a non-empty sequence of robots (got '[]')");
  EXPECT_EQ(errorOf(withHeader("robots: {id: 1}\n")),
            "four.yaml: robots: expected a non-empty sequence of robots (got '{id: 1}')");
}

TEST(ScenarioErrors, NameMustBeAString) {
  EXPECT_EQ(errorOf(R"(name: [a, b]
time_step: 0.0667
max_time: 60
kinematics: holonomic
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: name: expected a string (got '[a, b]')");
}

TEST(ScenarioErrors, DocumentMustBeAMapping) {
  EXPECT_EQ(errorOf("[1, 2]\n"), "four.yaml: (document): expected a mapping (got '[1, 2]')");
  EXPECT_EQ(errorOf("# nothing here\n"), "four.yaml: (document): empty document");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots) + "---\nname: other\n"),
            "four.yaml: (document): expected one YAML document, found 2");
}

// ---------------------------------------------------------------------------------------------
// Missing keys.

TEST(ScenarioErrors, MissingTopLevelKey) {
  EXPECT_EQ(errorOf(R"(name: four_corners
max_time: 60
kinematics: differential_drive
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: time_step: missing required key");
}

TEST(ScenarioErrors, MissingRobotsKey) {
  EXPECT_EQ(errorOf(kHeader), "four.yaml: robots: missing required key");
}

TEST(ScenarioErrors, MissingRobotKeys) {
  EXPECT_EQ(errorOf(withHeader("robots: [{start: [0, 0, 0], goal: [1, 1]}]\n")),
            "four.yaml: robots[0].id: missing required key");
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, goal: [1, 1]}]\n")),
            "four.yaml: robots[0].start: missing required key");
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, start: [0, 0, 0]}]\n")),
            "four.yaml: robots[0].goal: missing required key (a robot without velocity needs a "
            "goal)");
}

// ---------------------------------------------------------------------------------------------
// Out-of-range values.

TEST(ScenarioErrors, NegativeRadius) {
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [-1.5, 1.5], radius: -0.1}
)")),
            "four.yaml: robots[1].radius: must be > 0 (got '-0.1')");
}

TEST(ScenarioErrors, ZeroTimeStep) {
  EXPECT_EQ(errorOf(R"(name: four_corners
time_step: 0
max_time: 60
kinematics: differential_drive
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: time_step: must be > 0 (got '0')");
}

TEST(ScenarioErrors, NegativeIdAndNeighbourCount) {
  EXPECT_EQ(errorOf(withHeader("robots: [{id: -1, start: [0, 0, 0], goal: [1, 1]}]\n")),
            "four.yaml: robots[0].id: must be >= 0 (got '-1')");
  EXPECT_EQ(errorOf(withHeader(std::string("defaults: {max_neighbors: -2}\n") + kTwoRobots)),
            "four.yaml: defaults.max_neighbors: must be >= 0 (got '-2')");
}

TEST(ScenarioErrors, BadKinematics) {
  EXPECT_EQ(errorOf(R"(name: four_corners
time_step: 0.0667
max_time: 60
kinematics: ackermann
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: kinematics: must be differential_drive or holonomic (got 'ackermann')");
}

TEST(ScenarioErrors, StartWithWrongLength) {
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, start: [1, 2], goal: [1, 1]}]\n")),
            "four.yaml: robots[0].start: expected a sequence of 3 numbers [x, y, heading] "
            "(got '[1, 2]')");
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, start: 3, goal: [1, 1]}]\n")),
            "four.yaml: robots[0].start: expected a sequence of 3 numbers [x, y, heading] "
            "(got '3')");
}

TEST(ScenarioErrors, GoalWithWrongLength) {
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, start: [0, 0, 0], goal: [1, 1, 0]}]\n")),
            "four.yaml: robots[0].goal: expected a sequence of 2 numbers [x, y] "
            "(got '[1, 1, 0]')");
}

TEST(ScenarioErrors, NonFiniteValues) {
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, start: [0, .nan, 0], goal: [1, 1]}]\n")),
            "four.yaml: robots[0].start[1]: must be finite (got '.nan')");
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 1, start: [0, 0, 0], goal: [-.inf, 1]}]\n")),
            "four.yaml: robots[0].goal[0]: must be finite (got '-.inf')");
  EXPECT_EQ(errorOf(R"(name: four_corners
time_step: 0.0667
max_time: .inf
kinematics: differential_drive
robots: [{id: 1, start: [0, 0, 0], goal: [1, 1]}]
)"),
            "four.yaml: max_time: must be finite (got '.inf')");
}

TEST(ScenarioErrors, MaxSpeedBelowPrefSpeedInDefaults) {
  EXPECT_EQ(errorOf(withHeader(std::string("defaults: {pref_speed: 0.3, max_speed: 0.2}\n") +
                               kTwoRobots)),
            "four.yaml: defaults.max_speed: must be >= pref_speed (0.3) (got '0.2')");
  // pref_speed alone above the built-in max_speed of 0.5 m/s.
  EXPECT_EQ(errorOf(withHeader(std::string("defaults: {pref_speed: 0.6}\n") + kTwoRobots)),
            "four.yaml: defaults.pref_speed: must be <= max_speed (0.5) (got '0.6')");
}

TEST(ScenarioErrors, MaxSpeedBelowPrefSpeedForOneRobot) {
  EXPECT_EQ(errorOf(withHeader(R"(defaults: {pref_speed: 0.3}
robots:
  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [-1.5, 1.5], max_speed: 0.25}
)")),
            "four.yaml: robots[1].max_speed: must be >= pref_speed (0.3) (got '0.25')");
  EXPECT_EQ(errorOf(withHeader(R"(defaults: {max_speed: 0.4}
robots:
  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5], pref_speed: 0.45}
)")),
            "four.yaml: robots[0].pref_speed: must be <= max_speed (0.4) (got '0.45')");
}

TEST(ScenarioErrors, SensingOutOfRange) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {latency: -0.01}\n")),
            "four.yaml: sensing.latency: must be >= 0 (got '-0.01')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {rate_hz: 0}\n")),
            "four.yaml: sensing.rate_hz: must be > 0 (got '0')");
}

TEST(ScenarioErrors, SensingDropoutsOutOfRange) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_rate: -0.1}\n")),
            "four.yaml: sensing.dropout_rate: must be >= 0 (got '-0.1')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_rate: 101}\n")),
            "four.yaml: sensing.dropout_rate: must be <= 100 (got '101')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_rate: 0.1, dropout_duration: 0}\n")),
            "four.yaml: sensing.dropout_duration: must be > 0 (got '0')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_duration: -1}\n")),
            "four.yaml: sensing.dropout_duration: must be > 0 (got '-1')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_duration: 60.5}\n")),
            "four.yaml: sensing.dropout_duration: must be <= 60 (got '60.5')");
}

TEST(ScenarioErrors, SensingDropoutsMustBeNumbers) {
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_rate: often}\n")),
            "four.yaml: sensing.dropout_rate: expected a number (got 'often')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_duration: '1.0'}\n")),
            "four.yaml: sensing.dropout_duration: expected a number (got '\"1.0\"')");
  EXPECT_EQ(errorOf(withHeader(kTwoRobots + "sensing: {dropout_rate: .nan}\n")),
            "four.yaml: sensing.dropout_rate: must be finite (got '.nan')");
}

// ---------------------------------------------------------------------------------------------
// Cross-robot rules.

TEST(ScenarioErrors, DuplicateId) {
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-1.5, -1.5, 0], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 0], goal: [-1.5, 1.5]}
  - {id: 3, start: [1.5, 1.5, 0], goal: [-1.5, -1.5]}
  - {id: 1, start: [-1.5, 1.5, 0], goal: [1.5, -1.5]}
)")),
            "four.yaml: robots[3].id: duplicate id, first used by robots[0] (got '1')");
}

TEST(ScenarioErrors, StartInsideAnotherRobot) {
  // Centres 0.1 m apart, radii 0.17 + 0.17 = 0.34 m.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [0.0, 0.0, 0.0], goal: [1.5, 1.5]}
  - {id: 2, start: [0.1, 0.0, 0.0], goal: [-1.5, 1.5]}
)")),
            "four.yaml: robots[1].start: robot 2 starts overlapping robot 1: centres 0.1 m apart, "
            "radii sum to 0.34 m (got '[0.1, 0, 0]')");
}

TEST(ScenarioErrors, TwoRobotsWithTheSameGoal) {
  // Goals 0 m apart: 0 + goal radii 0.05 + 0.05 = 0.1 m < radii sum 0.34 m.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-1.5, -1.5, 0], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 0], goal: [-1.5, 1.5]}
  - {id: 3, start: [1.5, 1.5, 0], goal: [-1.5, -1.5]}
  - {id: 4, start: [-1.5, 1.5, 0], goal: [1.5, 1.5]}
)")),
            "four.yaml: robots[3].goal: robot 4 and robot 1 cannot both arrive: goals 0 m apart, "
            "radii sum to 0.34 m, goal radii to 0.1 m (got '[1.5, 1.5]')");
}

TEST(ScenarioErrors, GoalsCloserThanTheRadiiLessTheGoalRadii) {
  // Goals 0.2 m apart: 0.2 + 0.05 + 0.05 = 0.3 m < radii sum 0.34 m.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-1.5, 0, 0], goal: [1.0, 0]}
  - {id: 2, start: [1.5, 0, 3.14], goal: [1.2, 0]}
)")),
            "four.yaml: robots[1].goal: robot 2 and robot 1 cannot both arrive: goals 0.2 m apart, "
            "radii sum to 0.34 m, goal radii to 0.1 m (got '[1.2, 0]')");
}

TEST(ScenarioErrors, GoalWhereARobotIsParked) {
  // Robot 3 parks at its start (goal = start): robot 1's goal 0.1 m from it cannot be reached.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 1, start: [-1.5, 0, 0], goal: [0.1, 0]}
  - {id: 3, start: [0, 0, 1.57], goal: [0, 0]}
)")),
            "four.yaml: robots[1].goal: robot 3 and robot 1 cannot both arrive: goals 0.1 m apart, "
            "radii sum to 0.34 m, goal radii to 0.1 m (got '[0, 0]')");
}

TEST(ScenarioErrors, GoalInsideARobotThatStandsStill) {
  // Goal 0.1 m from the centre of obstacle 9, which never moves: 0.1 + 0.05 < 0.34 m.
  EXPECT_EQ(errorOf(withHeader(R"(robots:
  - {id: 9, start: [0, 0, 0], velocity: [0, 0], cooperative: false}
  - {id: 1, start: [-1.5, 0, 0], goal: [0.1, 0]}
)")),
            "four.yaml: robots[1].goal: robot 1 cannot arrive beside robot 9, which stands still "
            "(velocity [0, 0]): goal 0.1 m from its centre, radii sum to 0.34 m, goal radius "
            "0.05 m (got '[0.1, 0]')");
}

TEST(ScenarioErrors, MovingObstacleRules) {
  EXPECT_EQ(errorOf(withHeader(
                "robots: [{id: 9, start: [0, 0, 0], velocity: [0.3, 0], cooperative: false, "
                "goal: [1, 1]}]\n")),
            "four.yaml: robots[0].goal: a moving obstacle (with velocity) must not have a goal "
            "(got '[1, 1]')");
  EXPECT_EQ(errorOf(withHeader("robots: [{id: 9, start: [0, 0, 0], velocity: [0.3, 0]}]\n")),
            "four.yaml: robots[0].cooperative: a moving obstacle (with velocity) must have "
            "cooperative: false (got 'true')");
}

// ---------------------------------------------------------------------------------------------
// Syntax errors and files.

TEST(ScenarioErrors, SyntaxErrorNamesOriginAndLine) {
  const std::string message = errorOf(withHeader("robots: [{id: 1, start: [0, 0, 0]\n"));
  EXPECT_EQ(message.rfind("four.yaml: line ", 0), 0U) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

/// A fresh directory for one test's files, removed afterwards.
class LoadScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        std::filesystem::temp_directory_path() / (std::string("hrvo_config_test_") + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a name, then what the file holds.
  [[nodiscard]] std::filesystem::path write(const std::string& file_name,
                                            const std::string& text) const {
    std::filesystem::path path = dir_ / file_name;
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(LoadScenarioTest, LoadsAFile) {
  const Scenario scenario = loadScenario(write("four.yaml", withHeader(kTwoRobots)));
  EXPECT_EQ(scenario.name, "four_corners");
  EXPECT_EQ(scenario.robots.size(), 2U);
}

TEST_F(LoadScenarioTest, ErrorsNameTheFilePath) {
  const std::filesystem::path path = write("bad.yaml", withHeader("robots: []\n"));
  try {
    loadScenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": robots: expected a non-empty sequence of robots (got '[]')");
  }
}

TEST_F(LoadScenarioTest, MissingFile) {
  const std::filesystem::path path = dir_ / "does_not_exist.yaml";
  try {
    loadScenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot open file");
  }
}

TEST_F(LoadScenarioTest, AFileLargerThanTheCapIsRefused) {
  // A valid scenario padded with a comment to one byte more than kMaxConfigFileBytes. (A file
  // without end, /dev/zero, is tests/cli's: there a memory limit keeps a reader without the cap
  // from filling the machine.)
  std::string text = withHeader(kTwoRobots) + "#";
  text.append(kMaxConfigFileBytes + 1 - text.size() - 1, 'x');
  text += '\n';
  const std::filesystem::path path = write("huge.yaml", text);
  try {
    loadScenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() +
                  ": larger than 4194304 bytes, the most a settings or scenario file may hold");
  }
}

TEST_F(LoadScenarioTest, DirectoryIsNotAFile) {
  try {
    loadScenario(dir_);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": cannot open file");
  }
}

// ---------------------------------------------------------------------------------------------
// The static map: arena and obstacles.

const std::string kRoom = R"(arena: [[-3, -3], [3, -3], [3, 3], [-3, 3]]
obstacles:
  - [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
  - [[1, 1], [2, 1], [2, 2], [1.5, 1.2], [1, 2]]
)";

TEST(ParseScenario, ArenaAndObstaclesParseInFileOrder) {
  const Scenario scenario = parseScenario(withHeader(kRoom + kTwoRobots), kOrigin);
  ASSERT_TRUE(scenario.map.arena.has_value());
  EXPECT_EQ(scenario.map.arena->size(), 4U);
  EXPECT_EQ((*scenario.map.arena)[1], Eigen::Vector2d(3, -3));
  ASSERT_EQ(scenario.map.obstacles.size(), 2U);
  EXPECT_EQ(scenario.map.obstacles[1].size(), 5U);  // non-convex is fine
  EXPECT_EQ(scenario.map.obstacles[1][3], Eigen::Vector2d(1.5, 1.2));
  EXPECT_TRUE(parseScenario(withHeader(kTwoRobots), kOrigin).map.empty());
}

TEST(ParseScenarioErrors, PolygonsMustBeSimpleAndCounterClockwise) {
  EXPECT_EQ(errorOf(withHeader("obstacles:\n  - [[0, 0], [1, 1], [1, 0], [0, 1]]\n" + kTwoRobots)),
            "four.yaml: obstacles[0]: edges 0 and 2 cross (got '[[0, 0], [1, 1], [1, 0], [0, 1]]')");
  EXPECT_EQ(errorOf(withHeader("arena: [[0, 0], [1, 0]]\n" + kTwoRobots)),
            "four.yaml: arena: has 2 vertices, needs at least 3 (got '[[0, 0], [1, 0]]')");
  EXPECT_EQ(errorOf(withHeader("arena: [[-3, -3], [-3, 3], [3, 3], [3, -3]]\n" + kTwoRobots)),
            "four.yaml: arena: is clockwise (got '[[-3, -3], [-3, 3], [3, 3], [3, -3]]')");
  EXPECT_EQ(errorOf(withHeader("obstacles:\n  - [[0, 0], [1, 0], [1]]\n" + kTwoRobots)),
            "four.yaml: obstacles[0][2]: expected a sequence of 2 numbers [x, y] (got '[1]')");
  EXPECT_EQ(errorOf(withHeader("obstacles: {a: 1}\n" + kTwoRobots)),
            "four.yaml: obstacles: expected a sequence of polygons (got '{a: 1}')");
}

TEST(ParseScenarioErrors, RobotsMustStartAndArriveClearOfWalls) {
  // Robot 1 starts at (-1.5, -1.5), 1.5 from the arena's wall x = -3: an arena 1.6 wide leaves
  // it 0.1 m, less than its radius 0.17.
  EXPECT_EQ(errorOf(withHeader("arena: [[-1.6, -1.6], [1.6, -1.6], [1.6, 1.6], [-1.6, 1.6]]\n" +
                               kTwoRobots)),
            "four.yaml: robots[0].start: robot 1 starts overlapping arena: centre 0.1 m from "
            "arena, radius 0.17 m (got '[-1.5, -1.5, 0.785]')");
  EXPECT_EQ(errorOf(withHeader("arena: [[0, -3], [3, -3], [3, 3], [0, 3]]\n" + kTwoRobots)),
            "four.yaml: robots[0].start: robot 1 starts overlapping arena: centre outside the "
            "arena (got '[-1.5, -1.5, 0.785]')");
  // Robot 2's goal (-1.5, 1.5) is inside the obstacle.
  EXPECT_EQ(errorOf(withHeader("obstacles:\n  - [[-2, 1], [-1, 1], [-1, 2], [-2, 2]]\n" +
                               kTwoRobots)),
            "four.yaml: robots[1].goal: robot 2 cannot arrive: goal inside obstacles[0] "
            "(got '[-1.5, 1.5]')");
  // 0.1 from the obstacle's edge x = -1.4: with goal radius 0.05 the centre gets 0.15 at most.
  EXPECT_EQ(errorOf(withHeader("obstacles:\n  - [[-1.4, 1], [-1, 1], [-1, 2], [-1.4, 2]]\n" +
                               kTwoRobots)),
            "four.yaml: robots[1].goal: robot 2 cannot arrive: goal 0.1 m from obstacles[0], "
            "radius 0.17 m, goal radius 0.05 m (got '[-1.5, 1.5]')");
}

}  // namespace
}  // namespace hrvo::config
