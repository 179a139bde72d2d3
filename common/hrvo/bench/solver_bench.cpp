// SPDX-License-Identifier: Apache-2.0
// The solver per agent per step: build every neighbour's HRVO and choose the velocity.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "hrvo/hrvo/planner.h"

namespace {

// Random crowded scenes: neighbours within 0.4..2.5 m moving at up to 0.5 m/s, the agent heading
// into them, so that v_pref is usually blocked.
struct Scene {
  hrvo::DiscState self;
  hrvo::Vector2 v_pref;
  std::vector<hrvo::NeighborDisc> neighbors;
};

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): neighbours per scene, then scenes.
std::vector<Scene> makeScenes(int neighbor_count, int scene_count) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Scene> scenes(scene_count);
  for (Scene& scene : scenes) {
    scene.self.radius = 0.17;
    scene.self.v_W = {0.25, 0.0};
    scene.v_pref = {0.25, 0.0};
    for (int k = 0; k < neighbor_count; ++k) {
      hrvo::NeighborDisc neighbor;
      const double distance = 0.4 + 2.1 * unit(rng);
      const double angle = 2.0 * M_PI * unit(rng);
      neighbor.state.p_W = distance * hrvo::Vector2(std::cos(angle), std::sin(angle));
      neighbor.state.v_W = 0.5 * hrvo::Vector2(unit(rng) - 0.5, unit(rng) - 0.5);
      neighbor.state.radius = 0.17;
      scene.neighbors.push_back(neighbor);
    }
  }
  return scenes;
}

void BM_PlanPerAgentStep(benchmark::State& state) {
  const auto scenes = makeScenes(static_cast<int>(state.range(0)), 1024);
  hrvo::HrvoPlanner planner;
  std::size_t index = 0;
  for (auto _ : state) {
    const Scene& scene = scenes[index++ & 1023];
    benchmark::DoNotOptimize(planner.plan(scene.self, scene.v_pref, 0.5, scene.neighbors));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlanPerAgentStep)->Arg(1)->Arg(4)->Arg(10)->Arg(30);

}  // namespace

BENCHMARK_MAIN();
