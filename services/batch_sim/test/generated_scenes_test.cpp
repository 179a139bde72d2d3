// SPDX-License-Identifier: Apache-2.0
// Scenes nobody tuned for: antipodal circles with their starts and goals jittered by a few
// centimetres (the exact circle is symmetric, so its outcome hangs on rounding), and rooms with
// starts and goals drawn at random, many robots, both kinematics, both shipped time steps.
#include "batch_sim_core.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace hrvo::batch_sim {
namespace {

struct Endpoints {
  Vector2 start;
  Vector2 goal;
};

// What a generated scene's file says besides its robots: the Create robots of the lab by default.
struct SceneSettings {
  double max_time = 150.0;  // [s]
  const char* kinematics = "differential_drive";
  const char* defaults =
      "{radius: 0.17, pref_speed: 0.25, max_speed: 0.5, wheel_base: 0.26, goal_radius: 0.05, "
      "neighbor_dist: 5.0, max_neighbors: 10}";
};

// Each robot starts facing its goal.
config::Scenario scenarioOf(const std::string& name, const std::vector<Endpoints>& robots,
                            double time_step, const SceneSettings& settings = {}) {
  std::ostringstream text;
  text << "name: " << name << "\ntime_step: " << time_step << "\nmax_time: " << settings.max_time
       << "\nkinematics: " << settings.kinematics << "\ndefaults: " << settings.defaults
       << "\nrobots:\n";
  text.precision(10);  // the ends; the header at the default 6 digits (1/15 s as 0.0666667)
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Vector2 to_goal = robots[i].goal - robots[i].start;
    text << "  - {id: " << i + 1 << ", start: [" << robots[i].start.x() << ", "
         << robots[i].start.y() << ", " << std::atan2(to_goal.y(), to_goal.x()) << "], goal: ["
         << robots[i].goal.x() << ", " << robots[i].goal.y() << "]}\n";
  }
  return config::parseScenario(text.str(), name);
}

// Alternating the lab's 15 Hz and the batch scenes' 10 Hz.
double timeStepFor(int seed) { return seed % 2 == 0 ? 0.1 : 1.0 / 15.0; }

struct Circle {
  int count = 0;
  double radius = 0.0;  // [m]
};

// circle.count robots evenly on the circle, each to the antipode, both ends moved by up to 3 cm
// in x and y.
config::Scenario jitteredCircle(const Circle& circle, int seed) {
  const auto [count, radius] = circle;
  std::mt19937 random(static_cast<unsigned>(100 * count + seed));
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  std::vector<Endpoints> robots;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    const Vector2 start(radius * std::cos(angle) + jitter(random),
                        radius * std::sin(angle) + jitter(random));
    robots.push_back({start, Vector2(-start.x() + jitter(random), -start.y() + jitter(random))});
  }
  return scenarioOf("circle_" + std::to_string(count) + "_" + std::to_string(seed), robots,
                    timeStepFor(seed));
}

// `count` robots in a 6 m room: starts and goals uniform in [-2.7, 2.7]^2, each set at least
// 0.6 m apart among itself (so many goals lie on others' ways).
config::Scenario randomRoom(int count, int seed) {
  std::mt19937 random(static_cast<unsigned>(1000 * count + seed));
  std::uniform_real_distribution<double> coordinate(-2.7, 2.7);
  const auto draw = [&](std::vector<Vector2>& points) {
    for (;;) {
      const Vector2 p(coordinate(random), coordinate(random));
      bool clear = true;
      for (const Vector2& q : points) clear = clear && (p - q).norm() >= 0.6;
      if (clear) return points.push_back(p);
    }
  };
  std::vector<Vector2> starts;
  std::vector<Vector2> goals;
  for (int k = 0; k < count; ++k) draw(starts);
  for (int k = 0; k < count; ++k) draw(goals);
  std::vector<Endpoints> robots;
  robots.reserve(count);
  for (int k = 0; k < count; ++k) robots.push_back({starts[k], goals[k]});
  return scenarioOf("room_" + std::to_string(count) + "_" + std::to_string(seed), robots,
                    timeStepFor(seed));
}

struct Tally {
  int robots = 0;
  int arrived = 0;
  double oscillations = 0.0;  // summed over robots
};

Tally runAll(const std::vector<config::Scenario>& scenes, config::Kinematics kinematics,
             AvoidanceMode mode) {
  Tally tally;
  for (const config::Scenario& scene : scenes) {
    BatchOptions options;
    options.kinematics = kinematics;
    options.mode = mode;
    BatchSimulation simulation(scene, options);
    while (simulation.step()) {
    }
    const world::Metrics metrics = simulation.metrics();
    if (metrics.arrived < metrics.robots) {
      std::printf("  %s: %d of %d arrived by %.0f s\n", scene.name.c_str(), metrics.arrived,
                  metrics.robots, scene.max_time);
    }
    if (mode == AvoidanceMode::kHrvo) {
      EXPECT_EQ(metrics.collisions, 0) << scene.name;
      EXPECT_GE(metrics.arrived, 0.9 * metrics.robots) << scene.name;
    }
    tally.robots += metrics.robots;
    tally.arrived += metrics.arrived;
    tally.oscillations += metrics.oscillations_per_robot * metrics.robots;
  }
  const char* kinematics_name =
      kinematics == config::Kinematics::kHolonomic ? "holonomic" : "differential drive";
  std::printf("%s, %s: %d of %d robots arrived, %.2f heading reversals per robot\n",
              std::string(avoidanceModeName(mode)).c_str(), kinematics_name, tally.arrived,
              tally.robots, tally.oscillations / std::max(tally.robots, 1));
  return tally;
}

constexpr config::Kinematics kKinematics[] = {config::Kinematics::kDifferentialDrive,
                                             config::Kinematics::kHolonomic};

// Without collision, nearly all arrive (at most 1 % of the 528 robots per kinematics short of
// their goals, none of the scenes more than 10 %), and the hybrid obstacle dances clearly less
// than the reciprocal one, as the paper claims: at main all arrive, with 32.2 (differential
// drive) and 16.6 (holonomic) heading reversals per robot against 54.1 and 28.5 for rvo.
TEST(GeneratedScenes, JitteredCirclesArriveWithoutCollisionAndHrvoIsCalmerThanRvo) {
  std::vector<config::Scenario> scenes;
  for (const Circle& circle : {Circle{8, 2.5}, Circle{12, 3.0}, Circle{16, 3.0}, Circle{20, 3.5},
                               Circle{32, 4.5}}) {
    for (int seed = 0; seed < 6; ++seed) scenes.push_back(jitteredCircle(circle, seed));
  }
  for (const config::Kinematics kinematics : kKinematics) {
    const Tally hrvo = runAll(scenes, kinematics, AvoidanceMode::kHrvo);
    const Tally rvo = runAll(scenes, kinematics, AvoidanceMode::kRvo);
    EXPECT_GE(hrvo.arrived, 0.99 * hrvo.robots);
    EXPECT_LT(hrvo.oscillations / hrvo.robots, 0.8 * rvo.oscillations / rvo.robots)
        << "hrvo " << hrvo.oscillations / hrvo.robots << ", rvo "
        << rvo.oscillations / rvo.robots << " reversals per robot";
  }
}

// `count` holonomic robots 3 radii apart on a circle, each to the antipode (circle_1024's
// geometry), exact or (seed > 0) each end moved by up to 3 cm.
config::Scenario denseCircle(int count, double time_step, int seed) {
  const double spacing = 3.0 * 0.17;  // [m] along the circle
  const double radius = count * spacing / (2.0 * std::numbers::pi);
  std::mt19937 random(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  const auto moved = [&](double x) { return seed > 0 ? x + jitter(random) : x; };
  std::vector<Endpoints> robots;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    const Vector2 start(moved(radius * std::cos(angle)), moved(radius * std::sin(angle)));
    robots.push_back({start, Vector2(moved(-start.x()), moved(-start.y()))});
  }
  SceneSettings settings;
  settings.max_time = 6.0 * radius / 0.25;
  settings.kinematics = "holonomic";
  settings.defaults =
      "{radius: 0.17, pref_speed: 0.25, max_speed: 0.5, goal_radius: 0.17, neighbor_dist: 3.0, "
      "max_neighbors: 10}";
  return scenarioOf("dense_circle_" + std::to_string(count) + "_" + std::to_string(seed), robots,
                    time_step, settings);
}

// Everyone meets in the middle, where no velocity avoids every neighbour for many cycles: the
// fallback must keep them apart at both time steps (before its speed limit, 256 robots at dt
// 0.2 s touched, and 1024 at dt 0.1 s).
TEST(GeneratedScenes, DenseCirclesOfHundredsArriveWithoutTouchingAtBothTimeSteps) {
  for (const double time_step : {0.1, 0.2}) {
    for (const int seed : {0, 1}) {
      const config::Scenario scene = denseCircle(256, time_step, seed);
      BatchSimulation simulation(scene, BatchOptions{});
      while (simulation.step()) {
      }
      const world::Metrics metrics = simulation.metrics();
      EXPECT_EQ(metrics.collisions, 0) << scene.name << " at dt " << time_step;
      EXPECT_EQ(metrics.arrived, metrics.robots) << scene.name << " at dt " << time_step;
      std::printf("%s, dt %.1f s: %d of %d arrived, min clearance %.3f m, time ratio %.2f\n",
                  scene.name.c_str(), time_step, metrics.arrived, metrics.robots,
                  metrics.min_clearance_m, metrics.mean_time_ratio);
    }
  }
}

// At main all 492 robots arrive with both kinematics (before the fallback's speed limit 490 and
// 489: two crowded scenes still sorting themselves out at 150 s).
TEST(GeneratedScenes, RandomRoomsArriveWithoutCollision) {
  std::vector<config::Scenario> scenes;
  for (const int count : {10, 16, 24, 32}) {
    for (int seed = 0; seed < 6; ++seed) scenes.push_back(randomRoom(count, seed));
  }
  for (const config::Kinematics kinematics : kKinematics) {
    const Tally hrvo = runAll(scenes, kinematics, AvoidanceMode::kHrvo);
    EXPECT_GE(hrvo.arrived, 0.99 * hrvo.robots);
  }
}

}  // namespace
}  // namespace hrvo::batch_sim
