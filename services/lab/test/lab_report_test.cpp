// SPDX-License-Identifier: Apache-2.0
// metrics.json and soak.json as structures: the simulator's metrics merged with the launcher's,
// the soak's memory growth and Health over the soak, and the lines printed from them.
#include "lab_report.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hrvo::lab {
namespace {

using Json = nlohmann::ordered_json;

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a count, then quantiles.
Distribution of(std::size_t samples, double p50, double p99) {
  Distribution d;
  d.samples = samples;
  d.p50 = p50;
  d.p95 = p99;
  d.p99 = p99;
  d.max = p99;
  return d;
}

TEST(LabMetrics, TheLaunchersMeasurementsFollowTheSimulatorsMetrics) {
  LabMeasurements lab;
  lab.localization = of(100, 0.001, 0.003);
  lab.state_latency = of(100, 0.004, 0.009);
  lab.command_latency.to_command = of(50, 0.006, 0.012);
  lab.command_latency.to_bridge = of(50, 0.007, 0.015);
  lab.shm_files_removed = 2;
  lab.foreign_states = 3;
  lab.processes = {{"simulator", "exit status 0", CpuTime{3.5, 0.25}},
                   {"agent_1", "killed by SIGKILL", CpuTime{0.5, 0.125}},
                   {"bridge", "running", std::nullopt}};
  const Json m = labMetrics(R"({"scenario": "s \"q\"", "all_reached": true, "collisions": 0})",
                            "run/simulator_metrics.json", lab);
  auto key = m.begin();
  EXPECT_EQ(key.key(), "scenario") << "the simulator's fields come first, in their order";
  EXPECT_EQ(m["scenario"], "s \"q\"");
  EXPECT_DOUBLE_EQ(m["localization_error_p95_m"].get<double>(), 0.003);
  EXPECT_DOUBLE_EQ(m["state_latency_p99_ms"].get<double>(), 9.0);
  EXPECT_DOUBLE_EQ(m["command_latency_p50_ms"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(m["e2e_latency_p99_ms"].get<double>(), 15.0);
  EXPECT_EQ(m["latency_samples"], 50);
  EXPECT_EQ(m["shm_zombie_files_removed"], 2);
  EXPECT_EQ(m["interrupted"], false);
  EXPECT_EQ(m["foreign_states"], 3);
  EXPECT_EQ(m["processes"]["agent_1"], "killed by SIGKILL");
  EXPECT_EQ(m["processes"]["bridge"], "running");
  EXPECT_DOUBLE_EQ(m["process_cpu_s"]["simulator"]["user"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(m["process_cpu_s"]["agent_1"]["system"].get<double>(), 0.125);
  EXPECT_FALSE(m["process_cpu_s"].contains("bridge")) << "not reaped: unknown";
  const std::string summary = missionSummary(m);
  EXPECT_NE(
      summary.find("hrvo-lab: CPU s (user + system): simulator 3.5 + 0.2, agent_1 0.5 + 0.1\n"),
      std::string::npos)
      << summary;
  // Round trip through text: what the tests and tools read back.
  EXPECT_EQ(Json::parse(m.dump(2)), m);
}

TEST(LabMetrics, AQuantileOfNoSamplesIsNullNotZero) {
  const Json m = labMetrics("{}", "x.json", LabMeasurements{});
  EXPECT_TRUE(m["e2e_latency_p50_ms"].is_null());
  EXPECT_TRUE(m["localization_error_p50_m"].is_null());
  EXPECT_EQ(m["latency_samples"], 0);
}

TEST(LabMetrics, SimulatorMetricsThatAreNoObjectAreNamed) {
  try {
    labMetrics("[1, 2]", "run/simulator_metrics.json", LabMeasurements{});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "run/simulator_metrics.json: expected a JSON object");
  }
  EXPECT_THROW(labMetrics("{\"a\": ", "x", LabMeasurements{}), std::runtime_error);
}

TEST(MissionSummary, PrintsTheMetricsItReadsAndNanForNull) {
  LabMeasurements lab;
  lab.localization = of(10, 0.0012, 0.0034);
  lab.command_latency.to_bridge = of(20, 0.0071, 0.0152);
  const Json m = labMetrics(
      R"({"scenario": "four_corners", "all_reached": false, "collisions": 1,
          "min_clearance_m": -0.01, "makespan_s": 17.84, "mean_time_ratio": 1.04,
          "mean_path_ratio": 1.012, "oscillations_per_robot": 2.5})",
      "m", lab);
  EXPECT_EQ(missionSummary(m),
            "hrvo-lab: four_corners: NOT all arrived, 1 collisions, min clearance -0.010 m, "
            "makespan 17.8 s, time ratio 1.04, path ratio 1.012, oscillations/robot 2.50\n"
            "hrvo-lab: localization error p50 1.2 mm, p95 3.4 mm (10 states); end-to-end latency "
            "capture -> bridge p50 7.1 ms, p99 15.2 ms (20 commands)\n"
            "hrvo-lab: latency stages p50 / p99: capture -> state nan / nan ms, -> agent's "
            "command nan / nan ms\n");
}

TEST(SoakReport, GrowthAfterTheWarmUpAndHealthOverTheSoak) {
  SoakRecord soak(60.0);
  soak.duration = 3600.0;
  soak.legs = {{1, 40}, {2, 38}};
  // Warm-up: a tenth of the run (360 s). 10 MB at start-up, then 1 MB more by the end.
  soak.rss_kb["agent_1"] = {{0.0, 1000}, {300.0, 11000}, {360.0, 12000}, {3600.0, 13000}};
  soak.rss_kb["bridge"] = {};
  HealthView start;
  start.service = "agent";
  start.samples_received = 100;
  start.dropped = 1;
  HealthView end = start;
  end.samples_received = 54100;
  end.dropped = 4;
  end.deadline_misses = 2;
  soak.start_health["agent_1"] = start;
  soak.final_health["agent_1"] = end;
  const Json metrics = {{"collisions", 0}, {"min_clearance_m", 0.061}};
  const Json report = soakReport("circle_8", metrics, soak);
  EXPECT_EQ(report["goals_reached"]["1"], 40);
  EXPECT_EQ(report["goals_reached_total"], 78);
  const Json& memory = report["memory_kb"]["agent_1"];
  EXPECT_EQ(memory["start"], 1000);
  EXPECT_EQ(memory["warm"], 12000);
  EXPECT_EQ(memory["max"], 13000);
  EXPECT_NEAR(memory["growth_kb_per_hour"].get<double>(), 1000.0 * 3600.0 / 3240.0, 1e-9);
  EXPECT_EQ(memory["samples"], 4);
  EXPECT_FALSE(report["memory_kb"].contains("bridge")) << "no samples, no entry";
  EXPECT_EQ(report["health"]["agent_1"]["samples_received"], 54000);
  EXPECT_EQ(report["health"]["agent_1"]["dropped"], 3);
  EXPECT_EQ(report["health"]["agent_1"]["deadline_misses"], 2);
  const std::string printed = soakSummary(report);
  EXPECT_EQ(printed.substr(0, printed.find('\n')),
            "hrvo-lab: soak 3600 s: 78 goals reached, 0 collisions, min clearance 0.061 m");
  EXPECT_NE(printed.find("hrvo-lab: agent_1              1000      12000      13000      13000"
                         "         1111\n"),
            std::string::npos)
      << printed;
  EXPECT_NE(
      printed.find("hrvo-lab: agent_1               54000          3          0          2\n"),
      std::string::npos)
      << printed;
}

}  // namespace
}  // namespace hrvo::lab
