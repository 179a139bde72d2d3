// SPDX-License-Identifier: Apache-2.0
#include "hrvo/world/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace hrvo::world {
namespace {

config::Scenario twoRobots(double gap) {
  config::Scenario scenario;
  scenario.name = "two";
  scenario.kinematics = config::Kinematics::kHolonomic;
  config::RobotSpec a;
  a.id = 1;
  a.start_W = {0.0, 0.0};
  a.goal_W = Eigen::Vector2d(4.0, 0.0);
  config::RobotSpec b = a;
  b.id = 2;
  b.start_W = {0.34 + gap, 0.0};
  b.goal_W = Eigen::Vector2d(0.34 + gap, 4.0);
  scenario.robots = {a, b};
  return scenario;
}

// Robot 1 drives into robot 2, which stands still: 2 cm of overlap is a collision.
TEST(Metrics, OverlapBeyondOneMillimetreIsACollision) {
  World world(twoRobots(0.01));
  MetricsRecorder recorder;
  recorder.observe(world);
  world.setVelocity(0, {0.3, 0.0});
  world.step(0.1);  // 3 cm closer: clearance 0.01 - 0.03 = -0.02
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.collisions, 1);
  ASSERT_EQ(metrics.collision_pairs.size(), 1u);
  EXPECT_EQ(metrics.collision_pairs[0], std::make_pair(1, 2));
  EXPECT_NEAR(metrics.min_clearance_m, -0.02, 1e-9);
}

TEST(Metrics, HalfMillimetreOverlapIsNotACollision) {
  World world(twoRobots(-0.0005));
  MetricsRecorder recorder;
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.collisions, 0);
  EXPECT_NEAR(metrics.min_clearance_m, -0.0005, 1e-12);
}

// Robot 1 (radius 0.17 at the origin) drives towards an obstacle whose edge is at x = 0.2 and
// an arena whose wall is at y = -0.2: after 0.1 s at 0.3 m/s it is 0.2 - 0.03 = 0.17 from the
// obstacle (touching, no collision) and 0.2 from the arena; after 0.2 s 0.14 from it, 3 cm in.
TEST(Metrics, DrivingIntoAnObstacleIsAWallCollision) {
  config::Scenario scenario = twoRobots(5.0);
  scenario.map.obstacles.push_back({{0.2, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {0.2, 1.0}});
  scenario.map.arena = arena::Polygon{{-3, -0.2}, {10, -0.2}, {10, 10}, {-3, 10}};
  World world(scenario);
  MetricsRecorder recorder;
  recorder.observe(world);
  world.setVelocity(0, {0.3, 0.0});
  world.step(0.1);
  recorder.observe(world);
  EXPECT_EQ(recorder.finish(world).wall_collisions, 0);
  EXPECT_NEAR(recorder.finish(world).min_clearance_m, 0.0, 1e-9);
  world.step(0.1);
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.wall_collisions, 1);
  EXPECT_EQ(metrics.collisions, 1);  // no robot pair: robot 2 is 5 m away
  ASSERT_EQ(metrics.wall_collision_pairs.size(), 1u);
  EXPECT_EQ(metrics.wall_collision_pairs[0], std::make_pair(1, std::string("obstacles[0]")));
  EXPECT_NEAR(metrics.min_clearance_m, -0.03, 1e-9);
  const nlohmann::ordered_json json = metricsJson(metrics);
  EXPECT_EQ(json["wall_collisions"], 1);
  EXPECT_EQ(json["wall_collision_pairs"].dump(), R"([[1,"obstacles[0]"]])");
}

// A zigzag: headings 0, +0.38, -0.38, +0.38, -0.38, +0.38 rad: five turns of alternating sign.
TEST(Metrics, OscillationsCountSignChangesOfTurning) {
  config::Scenario scenario = twoRobots(2.0);
  World world(scenario);
  MetricsRecorder recorder;
  recorder.observe(world);
  for (const double vy : {0.1, -0.1, 0.1, -0.1, 0.1}) {
    world.setVelocity(0, {0.25, vy});
    world.step(0.1);
    recorder.observe(world);
  }
  const Metrics metrics = recorder.finish(world);
  // Robot 1: 5 alternating turns -> 4 sign changes; robot 2 never moved. Mean over 2 robots.
  EXPECT_DOUBLE_EQ(metrics.oscillations_per_robot, 2.0);
  EXPECT_FALSE(metrics.all_reached);
}

// Integrated at a 5 ms physics step and sampled every 0.1 s, the zigzag counts its 4 sign changes,
// while a collision that lasts 20 ms, between two motion samples, is still caught: clearance is
// checked at every snapshot.
TEST(Metrics, MotionIsSampledAtTheSensingPeriodCollisionsAtEveryStep) {
  World world(twoRobots(2.0));
  MetricsRecorder recorder(0.1);
  recorder.observe(world);
  for (const double vy : {0.1, -0.1, 0.1, -0.1, 0.1}) {
    world.setVelocity(0, {0.25, vy});
    for (int k = 0; k < 20; ++k) {
      world.step(0.005);
      recorder.observe(world);
    }
  }
  EXPECT_DOUBLE_EQ(recorder.finish(world).oscillations_per_robot, 2.0);

  World crossing(twoRobots(0.002));
  MetricsRecorder sampled(0.1);
  sampled.observe(crossing);
  crossing.setVelocity(0, {0.5, 0.0});  // 2.5 mm per step: overlap 3 mm after 2 steps
  for (int k = 0; k < 2; ++k) {
    crossing.step(0.005);
    sampled.observe(crossing);
  }
  crossing.setVelocity(0, {-0.5, 0.0});
  for (int k = 0; k < 4; ++k) {
    crossing.step(0.005);
    sampled.observe(crossing);
  }
  EXPECT_EQ(sampled.finish(crossing).collisions, 1);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then a disc as RobotSpec has it.
config::RobotSpec disc(int id, double x, double y, double radius) {
  config::RobotSpec spec;
  spec.id = id;
  spec.start_W = {x, y};
  spec.goal_W = Eigen::Vector2d(x + 100.0, y);
  spec.radius = radius;
  return spec;
}

// Collisions and minimum clearance of one snapshot over all O(n^2) pairs, by the recorder's rules.
struct BruteForce {
  std::set<std::pair<int, int>> collided;
  std::optional<double> min_clearance;

  void observe(const World& world) {
    const auto& robots = world.robots();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const RobotTruth& a = robots[i];
        const RobotTruth& b = robots[j];
        if (!a.spec.cooperative && !b.spec.cooperative) continue;
        const double clearance =
            std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) - a.spec.radius - b.spec.radius;
        if (!min_clearance || clearance < *min_clearance) min_clearance = clearance;
        if (clearance < -kCollisionDepth) collided.insert(std::minmax(a.spec.id, b.spec.id));
      }
    }
  }
};

// Ids of the `k` robots whose centres are nearest robot `self`'s.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): as NeighborIndex::query, to compare.
std::vector<int> nearestCentres(const World& world, int self, int k) {
  const auto& robots = world.robots();
  std::vector<std::pair<double, int>> by_distance;
  for (int j = 0; j < static_cast<int>(robots.size()); ++j) {
    if (j == self) continue;
    by_distance.emplace_back(
        std::hypot(robots[j].pose.x - robots[self].pose.x, robots[j].pose.y - robots[self].pose.y),
        robots[j].spec.id);
  }
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<int> ids;
  ids.reserve(static_cast<std::size_t>(k));
  for (int n = 0; n < k; ++n) ids.push_back(by_distance[n].second);
  return ids;
}

// A big disc A (r = 1) overlaps a small one B (r = 0.1) by 5 cm: centres 1.05 apart, 1.1 needed.
// Six tiny discs (r = 0.03) ring A at centre distance 1.04 (clearance 0.01), at 30 + 60 k deg, and
// six small discs (r = 0.05) ring B on its far side at 0.2 (clearance 0.05), at -75..75 deg in
// steps of 30 (chord 0.4 sin 15 deg = 0.1035: clearance 3.5 mm between ring neighbours). So A's six
// nearest centres are the tiny discs and B's are its ring: a search over the six nearest of each
// robot misses the one contact, and would report 3.5 mm instead of -5 cm.
TEST(Metrics, AContactBeyondTheSixNearestCentresOfBothIsCounted) {
  config::Scenario scenario;
  scenario.name = "big_and_small";
  scenario.kinematics = config::Kinematics::kHolonomic;
  scenario.robots = {disc(1, 0.0, 0.0, 1.0), disc(2, 1.05, 0.0, 0.1)};
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (int k = 0; k < 6; ++k) {
    const double angle = (30.0 + 60.0 * k) * kDeg;
    scenario.robots.push_back(disc(3 + k, 1.04 * std::cos(angle), 1.04 * std::sin(angle), 0.03));
  }
  for (int k = 0; k < 6; ++k) {
    const double angle = (-75.0 + 30.0 * k) * kDeg;
    scenario.robots.push_back(
        disc(9 + k, 1.05 + 0.2 * std::cos(angle), 0.2 * std::sin(angle), 0.05));
  }
  World world(scenario);
  const std::vector<int> near_a = nearestCentres(world, 0, 6);
  const std::vector<int> near_b = nearestCentres(world, 1, 6);
  ASSERT_EQ(std::count(near_a.begin(), near_a.end(), 2), 0);
  ASSERT_EQ(std::count(near_b.begin(), near_b.end(), 1), 0);

  MetricsRecorder recorder;
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.collisions, 1);
  ASSERT_EQ(metrics.collision_pairs.size(), 1u);
  EXPECT_EQ(metrics.collision_pairs[0], std::make_pair(1, 2));
  EXPECT_NEAR(metrics.min_clearance_m, -0.05, 1e-12);
}

// Random crowds: n discs of radii 0.05-0.6 m in `clusters` squares of side `side` [m], the clusters
// up to `spread` [m] apart; a fifth are non-cooperative obstacles. Everything moves at random for a
// few steps; collisions and the minimum clearance must match the brute force over all pairs.
struct Crowd {
  int robots;
  int clusters;
  double side;
  double spread;
};

TEST(Metrics, CollisionsAndMinClearanceMatchBruteForceOverRandomCrowds) {
  std::mt19937 rng(20240615);
  const std::vector<Crowd> crowds = {
      {40, 1, 3.0, 0.0},      // packed: most discs touch several others
      {400, 1, 12.0, 0.0},    // dense: over a thousand contacts
      {1000, 1, 60.0, 0.0},   // spread out: hundreds of contacts as they move
      {200, 1, 400.0, 0.0},   // sparse: no contact, clearance beyond the contact distance
      {600, 3, 6.0, 500.0},   // packed clusters far apart
      {30, 30, 0.0, 1000.0},  // every pair far apart
      {2, 2, 0.0, 20.0},
  };
  for (std::size_t c = 0; c < crowds.size(); ++c) {
    const Crowd& crowd = crowds[c];
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Eigen::Vector2d> centres;
    centres.reserve(static_cast<std::size_t>(crowd.clusters));
    for (int k = 0; k < crowd.clusters; ++k) {
      centres.emplace_back(crowd.spread * unit(rng), crowd.spread * unit(rng));
    }
    config::Scenario scenario;
    scenario.name = "random";
    scenario.kinematics = config::Kinematics::kHolonomic;
    for (int i = 0; i < crowd.robots; ++i) {
      const Eigen::Vector2d& centre = centres[i % crowd.clusters];
      config::RobotSpec spec = disc(i + 1, centre.x() + crowd.side * unit(rng),
                                    centre.y() + crowd.side * unit(rng), 0.05 + 0.55 * unit(rng));
      if (unit(rng) < 0.2) {
        spec.cooperative = false;
        spec.goal_W.reset();
        spec.velocity_W = Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5);
      }
      scenario.robots.push_back(spec);
    }
    World world(scenario);
    MetricsRecorder recorder;
    BruteForce brute;
    for (int step = 0; step < 6; ++step) {
      if (step > 0) {
        for (int i = 0; i < crowd.robots; ++i) {
          world.setVelocity(i, {unit(rng) - 0.5, unit(rng) - 0.5});
        }
        world.step(0.5);
      }
      recorder.observe(world);
      brute.observe(world);
    }
    const Metrics metrics = recorder.finish(world);
    ASSERT_TRUE(brute.min_clearance);
    const std::vector<std::pair<int, int>> expected(brute.collided.begin(), brute.collided.end());
    EXPECT_EQ(metrics.collision_pairs, expected) << "crowd " << c;
    EXPECT_EQ(metrics.collisions, static_cast<int>(brute.collided.size())) << "crowd " << c;
    EXPECT_NEAR(metrics.min_clearance_m, *brute.min_clearance, 1e-12) << "crowd " << c;
  }
}

// Only non-cooperative obstacles: no pair counts, whatever their overlap.
TEST(Metrics, ObstaclesAloneHaveNoClearanceOrCollisions) {
  config::Scenario scenario = twoRobots(-0.1);
  for (config::RobotSpec& spec : scenario.robots) {
    spec.cooperative = false;
    spec.goal_W.reset();
    spec.velocity_W = Eigen::Vector2d::Zero();
  }
  World world(scenario);
  MetricsRecorder recorder;
  recorder.observe(world);
  const Metrics metrics = recorder.finish(world);
  EXPECT_EQ(metrics.collisions, 0);
  EXPECT_EQ(metrics.min_clearance_m, 0.0);
}

TEST(Metrics, JsonHasTheRequiredKeys) {
  World world(twoRobots(1.0));
  MetricsRecorder recorder;
  recorder.observe(world);
  std::ostringstream out;
  writeMetricsJson(recorder.finish(world), out);
  for (const char* key : {"\"all_reached\"", "\"collisions\"", "\"min_clearance_m\"",
                          "\"makespan_s\"", "\"mean_time_ratio\"", "\"mean_path_ratio\"",
                          "\"oscillations_per_robot\"", "\"solver_ns_per_agent_step\""}) {
    EXPECT_NE(out.str().find(key), std::string::npos) << key;
  }
}

TEST(Json, NonFiniteNumbersAreNull) {
  World world(twoRobots(1.0));
  MetricsRecorder recorder;
  recorder.observe(world);
  Metrics metrics = recorder.finish(world);
  metrics.min_clearance_m = std::nan("");
  metrics.makespan_s = -std::numeric_limits<double>::infinity();
  const nlohmann::ordered_json json = metricsJson(metrics);
  EXPECT_TRUE(json["min_clearance_m"].is_null());
  EXPECT_TRUE(json["makespan_s"].is_null());
  std::ostringstream out;
  writeMetricsJson(metrics, out);
  EXPECT_EQ(nlohmann::ordered_json::parse(out.str()), json);
}

TEST(Metrics, AScenarioNameWithQuotesStaysOneJsonString) {
  World world(twoRobots(1.0));
  MetricsRecorder recorder;
  recorder.observe(world);
  Metrics metrics = recorder.finish(world);
  metrics.scenario = "say \"hi\"";
  std::ostringstream out;
  writeMetricsJson(metrics, out);
  EXPECT_EQ(nlohmann::ordered_json::parse(out.str())["scenario"], "say \"hi\"") << out.str();
  EXPECT_NE(out.str().find("\"scenario\": \"say \\\"hi\\\"\",\n"), std::string::npos) << out.str();
}

TEST(Trace, HeaderAndOneRowPerRobot) {
  World world(twoRobots(1.0));
  std::ostringstream out;
  writeTraceHeader(out);
  writeTraceRows(world, out);
  EXPECT_EQ(out.str(),
            "t,id,x,y,theta,vx,vy\n"
            "0.0000,1,0.00000,0.00000,0.00000,0.00000,0.00000\n"
            "0.0000,2,1.34000,0.00000,0.00000,0.00000,0.00000\n");
}

}  // namespace
}  // namespace hrvo::world
