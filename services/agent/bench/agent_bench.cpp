// SPDX-License-Identifier: Apache-2.0
// The agent's work per cycle, state received -> wheel command written: neighbour selection,
// obstacles, velocity selection and the wheel conversion (and, in the DDS variant, the write),
// for 4, 16 and 64 robots in view.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "hrvo/agent/agent_core.h"
#include "hrvo/dds/dds.h"

namespace {

// with_dds: also convert and write the WheelCommand through a real DDS writer (no reader, so the
// cost is the agent's own: serialisation and the send path).
void agentCycle(benchmark::State& state, bool with_dds) {
  const int robots = static_cast<int>(state.range(0));
  std::unique_ptr<hrvo::dds::Participant> participant;
  std::unique_ptr<hrvo::dds::Writer<hrvo_msgs::msg::WheelCommand>> writer;
  if (with_dds) {
    participant = std::make_unique<hrvo::dds::Participant>(
        hrvo::dds::ParticipantConfig{HRVO_DDS_QOS_FILE, "hrvo_default", 231}, "agent_bench");
    writer = std::make_unique<hrvo::dds::Writer<hrvo_msgs::msg::WheelCommand>>(*participant);
  }
  std::uint32_t sequence = 0;
  hrvo::agent::AgentConfig config;
  config.robot_id = 0;
  hrvo::agent::AgentCore core(config);
  core.onGoal({0, {4.0, 0.0}, 0.25});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  hrvo::WallTime t = hrvo::wallTimeAt(1.7e9);
  auto state_of = [](int id, hrvo::WallTime time, const Eigen::Vector2d& p,
                     const Eigen::Vector2d& v) {
    hrvo::agent::ObservedState s;
    s.robot_id = id;
    s.capture_time = time;
    s.p_W = p;
    s.v_W = v;
    s.heading = std::atan2(v.y(), v.x());
    s.radius = 0.17;
    s.covariance = Eigen::Matrix4d::Identity() * 1e-6;
    return s;
  };
  // Others spread over a 6 m x 6 m lab around the agent at 0.25 m/s; every frame brings all of
  // their states, then the agent's own, which triggers the computation (a frozen scene, so every
  // cycle does the same work).
  std::vector<hrvo::agent::ObservedState> others;
  for (int id = 1; id < robots; ++id) {
    Eigen::Vector2d p(3.0 * unit(rng), 3.0 * unit(rng));
    if (p.norm() < 0.5) p = p.normalized() * 0.5 + Eigen::Vector2d(0.01, 0.0);
    others.push_back(state_of(id, t, p, 0.25 * Eigen::Vector2d(unit(rng), unit(rng)).normalized()));
  }
  for (auto _ : state) {
    t += hrvo::fromSeconds(1.0 / 15.0);
    for (auto& other : others) {
      other.capture_time = t;
      core.onState(other, t);
    }
    const auto output = core.onState(state_of(0, t, {0.0, 0.0}, {0.25, 0.0}), t);
    if (with_dds && output) {
      hrvo_msgs::msg::WheelCommand command;
      command.robot_id(0);
      command.stamp(hrvo::dds::nowStamp());
      command.sequence_number(++sequence);
      command.left_speed(output->left);
      command.right_speed(output->right);
      writer->write(command);
    }
    benchmark::DoNotOptimize(output);
  }
  writer.reset();
}

void BM_AgentCycle(benchmark::State& state) { agentCycle(state, false); }
void BM_AgentCycleWithDdsWrite(benchmark::State& state) { agentCycle(state, true); }
BENCHMARK(BM_AgentCycle)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_AgentCycleWithDdsWrite)->Arg(4)->Arg(16)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
