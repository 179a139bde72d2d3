// SPDX-License-Identifier: Apache-2.0
// Whole decision steps for large crowds: build the neighbour index, then for every agent find its
// 10 nearest neighbours within 5 m, build their obstacles and choose a velocity. The scene is frozen
// (one robot per square metre, everyone heading to a random goal) so that every iteration does the
// same work; per-agent time should grow no faster than log N.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "hrvo/hrvo/neighbor_index.h"
#include "hrvo/hrvo/planner.h"

namespace {

struct Crowd {
  std::vector<hrvo::DiscState> states;
  std::vector<hrvo::Vector2> positions;
  std::vector<hrvo::Vector2> preferred;
};

Crowd makeCrowd(int count) {
  std::mt19937_64 rng(17);
  const double side = std::sqrt(static_cast<double>(count));  // [m]: one robot per m^2
  std::uniform_real_distribution<double> coordinate(0.0, side);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  Crowd crowd;
  while (static_cast<int>(crowd.states.size()) < count) {
    const hrvo::Vector2 p(coordinate(rng), coordinate(rng));
    bool clear = true;
    for (const auto& other : crowd.positions) {
      if ((other - p).squaredNorm() < 0.36 * 0.36) {
        clear = false;
        break;
      }
    }
    if (!clear) continue;
    const double heading = angle(rng);
    hrvo::DiscState state;
    state.p_W = p;
    state.radius = 0.17;
    state.v_W = 0.2 * hrvo::Vector2(std::cos(heading), std::sin(heading));
    crowd.states.push_back(state);
    crowd.positions.push_back(p);
    crowd.preferred.emplace_back(0.25 * hrvo::Vector2(std::cos(heading), std::sin(heading)));
  }
  return crowd;
}

void BM_CrowdDecisionStep(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const Crowd crowd = makeCrowd(count);
  hrvo::HrvoPlanner planner;
  hrvo::NeighborIndex index;
  std::vector<hrvo::Neighbor> found;
  std::vector<hrvo::NeighborDisc> neighbors;
  for (auto _ : state) {
    index.build(crowd.positions);
    for (int i = 0; i < count; ++i) {
      index.query(i, 5.0, 10, found);
      neighbors.clear();
      for (const auto& n : found) neighbors.push_back({crowd.states[n.index], true});
      benchmark::DoNotOptimize(planner.plan(crowd.states[i], crowd.preferred[i], 0.5, neighbors));
    }
  }
  state.SetItemsProcessed(state.iterations() * count);
  state.counters["ns_per_agent"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * count,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CrowdDecisionStep)->Arg(256)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
