// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "process_group.h"
#include "lab_metrics.h"
#include "lab_views.h"

namespace hrvo::lab {

/// What the launcher measured itself, beside the simulator's metrics of the world.
struct LabMeasurements {
  Distribution localization;       ///< [m] estimate - truth
  Distribution state_latency;      ///< [s] capture -> RobotState at the launcher
  CommandLatency command_latency;  ///< [s] capture -> the agent's command, -> the bridge
  int shm_files_removed = 0;
  int shm_files_left = 0;
  bool interrupted = false;
  std::uint64_t foreign_states = 0;
  /// Every process of the run: how it ended ("exit status 0", "killed by SIGKILL", ...) and the
  /// CPU it used.
  struct Process {
    std::string name;
    std::string end;
    std::optional<CpuTime> cpu;  ///< absent: not reaped
  };
  std::vector<Process> processes;
};

/// metrics.json: the simulator's metrics (a JSON object, as world::metricsJson makes it) with
/// the launcher's measurements added after them (latencies in ms; a quantile of no samples is
/// null; `process_cpu_s`: user and system seconds per process).
/// @throws std::runtime_error "<origin>: ..." if `simulator_metrics` is not a JSON object
nlohmann::ordered_json labMetrics(const std::string& simulator_metrics, const std::string& origin,
                                  const LabMeasurements& lab);

/// The lines printed at the end of a mission, from its metrics.json (the CPU line when it has
/// process_cpu_s).
std::string missionSummary(const nlohmann::ordered_json& metrics);

/// What a soak run recorded besides the world's metrics.
struct SoakRecord {
  /// `period` [s] between memory samples: the warm-up is at least one.
  explicit SoakRecord(double period) : sample_period(period) {}
  double sample_period;         ///< [s] between memory samples
  double duration = 0.0;        ///< [s] of mission time
  std::map<int, int> legs;      ///< goals reached per robot
  /// VmRSS samples per process: (mission time [s], kB).
  std::map<std::string, std::vector<std::pair<double, long>>> rss_kb;
  std::map<std::string, HealthView> start_health, final_health;
};

/// soak.json: safety (collisions, min clearance from `metrics`), the legs, each process's memory
/// (start, after a warm-up of a tenth of the run but at least one sample period, end, max and
/// the growth per hour after the warm-up: start-up allocations are not a leak) and each
/// service's Health counters over the soak (the last Health minus the one at its start).
nlohmann::ordered_json soakReport(const std::string& scenario,
                                  const nlohmann::ordered_json& metrics, const SoakRecord& soak);

/// The tables printed at the end of a soak, from its soak.json.
std::string soakSummary(const nlohmann::ordered_json& report);

}  // namespace hrvo::lab
