// SPDX-License-Identifier: Apache-2.0
#include "lab_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace hrvo::lab {
namespace {

using Json = nlohmann::ordered_json;

// A quantile in `scale` units, null without samples (a latency of 0 ms would pass for a fast one).
Json quantile(const Distribution& d, double value, double scale = 1.0) {
  if (d.samples == 0 || !std::isfinite(value)) return nullptr;
  return scale * value;
}

// A number of the metrics for printing; NaN if it is null or missing.
double number(const Json& metrics, const char* key) {
  const auto it = metrics.find(key);
  return it != metrics.end() && it->is_number() ? it->get<double>()
                                                : std::numeric_limits<double>::quiet_NaN();
}

// An integer of the metrics for printing; 0 if it is missing.
long long count(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number_integer() ? it->get<long long>() : 0;
}

std::string format(const char* pattern, auto... values) {
  char line[512];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

}  // namespace

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a swap fails the JSON parse at once.
Json labMetrics(const std::string& simulator_metrics, const std::string& origin,
                const LabMeasurements& lab) {
  Json metrics = Json::parse(simulator_metrics, nullptr, /*allow_exceptions=*/false);
  if (!metrics.is_object()) throw std::runtime_error(origin + ": expected a JSON object");
  const Distribution& e2e = lab.command_latency.to_bridge;
  const Distribution& to_command = lab.command_latency.to_command;
  metrics["localization_error_p50_m"] = quantile(lab.localization, lab.localization.p50);
  metrics["localization_error_p95_m"] = quantile(lab.localization, lab.localization.p95);
  metrics["localization_error_max_m"] = quantile(lab.localization, lab.localization.max);
  metrics["localization_samples"] = lab.localization.samples;
  metrics["state_latency_p50_ms"] = quantile(lab.state_latency, lab.state_latency.p50, 1e3);
  metrics["state_latency_p99_ms"] = quantile(lab.state_latency, lab.state_latency.p99, 1e3);
  metrics["command_latency_p50_ms"] = quantile(to_command, to_command.p50, 1e3);
  metrics["command_latency_p99_ms"] = quantile(to_command, to_command.p99, 1e3);
  metrics["e2e_latency_p50_ms"] = quantile(e2e, e2e.p50, 1e3);
  metrics["e2e_latency_p99_ms"] = quantile(e2e, e2e.p99, 1e3);
  metrics["e2e_latency_max_ms"] = quantile(e2e, e2e.max, 1e3);
  metrics["latency_samples"] = e2e.samples;
  metrics["shm_zombie_files_removed"] = lab.shm_files_removed;
  metrics["shm_zombie_files_left"] = lab.shm_files_left;
  metrics["interrupted"] = lab.interrupted;
  metrics["foreign_states"] = lab.foreign_states;
  Json& processes = metrics["processes"] = Json::object();
  Json& cpu = metrics["process_cpu_s"] = Json::object();
  for (const LabMeasurements::Process& process : lab.processes) {
    processes[process.name] = process.end;
    if (process.cpu) {
      cpu[process.name] = {{"user", process.cpu->user}, {"system", process.cpu->system}};
    }
  }
  return metrics;
}

std::string missionSummary(const Json& metrics) {
  const std::string scenario = metrics.value("scenario", std::string("?"));
  const bool arrived = metrics.value("all_reached", false);
  std::string text = format(
      "hrvo-lab: %s: %s, %lld collisions, min clearance %.3f m, makespan %.1f s, time ratio "
      "%.2f, path ratio %.3f, oscillations/robot %.2f\n"
      "hrvo-lab: localization error p50 %.1f mm, p95 %.1f mm (%lld states); end-to-end "
      "latency capture -> bridge p50 %.1f ms, p99 %.1f ms (%lld commands)\n"
      "hrvo-lab: latency stages p50 / p99: capture -> state %.1f / %.1f ms, -> agent's "
      "command %.1f / %.1f ms\n",
      scenario.c_str(), arrived ? "all arrived" : "NOT all arrived", (count(metrics, "collisions")),
      number(metrics, "min_clearance_m"), number(metrics, "makespan_s"),
      number(metrics, "mean_time_ratio"), number(metrics, "mean_path_ratio"),
      number(metrics, "oscillations_per_robot"), 1e3 * number(metrics, "localization_error_p50_m"),
      1e3 * number(metrics, "localization_error_p95_m"), (count(metrics, "localization_samples")),
      number(metrics, "e2e_latency_p50_ms"), number(metrics, "e2e_latency_p99_ms"),
      (count(metrics, "latency_samples")), number(metrics, "state_latency_p50_ms"),
      number(metrics, "state_latency_p99_ms"), number(metrics, "command_latency_p50_ms"),
      number(metrics, "command_latency_p99_ms"));
  const auto cpu = metrics.find("process_cpu_s");
  if (cpu == metrics.end() || !cpu->is_object() || cpu->empty()) return text;
  text += "hrvo-lab: CPU s (user + system):";
  const char* separator = " ";
  for (const auto& [name, used] : cpu->items()) {
    text += format("%s%s %.1f + %.1f", separator, name.c_str(), number(used, "user"),
                   number(used, "system"));
    separator = ", ";
  }
  return text + "\n";
}

Json soakReport(const std::string& scenario, const Json& metrics, const SoakRecord& soak) {
  Json report;
  report["scenario"] = scenario;
  report["duration_s"] = soak.duration;
  report["collisions"] = count(metrics, "collisions");
  report["min_clearance_m"] =
      metrics.contains("min_clearance_m") ? metrics["min_clearance_m"] : Json(nullptr);
  Json& legs = report["goals_reached"] = Json::object();
  int total_legs = 0;
  for (const auto& [robot, reached] : soak.legs) {
    legs[std::to_string(robot)] = reached;
    total_legs += reached;
  }
  report["goals_reached_total"] = total_legs;
  const double warm_up = std::max(soak.sample_period, 0.1 * soak.duration);
  Json& memory = report["memory_kb"] = Json::object();
  for (const auto& [name, samples] : soak.rss_kb) {
    if (samples.empty()) continue;
    const auto warm = std::find_if(samples.begin(), samples.end(),
                                   [&](const auto& sample) { return sample.first >= warm_up; });
    const auto& [warm_t, warm_kb] = warm != samples.end() ? *warm : samples.back();
    const auto& [end_t, end_kb] = samples.back();
    long max_kb = 0;
    for (const auto& sample : samples) max_kb = std::max(max_kb, sample.second);
    const double growth_per_hour =
        end_t > warm_t ? 3600.0 * static_cast<double>(end_kb - warm_kb) / (end_t - warm_t) : 0.0;
    memory[name] = {{"start", samples.front().second},
                    {"warm", warm_kb},
                    {"end", end_kb},
                    {"max", max_kb},
                    {"growth_kb_per_hour", growth_per_hour},
                    {"samples", samples.size()}};
  }
  Json& health = report["health"] = Json::object();
  for (const auto& [instance, last] : soak.final_health) {
    HealthView over = last;
    if (const auto start = soak.start_health.find(instance); start != soak.start_health.end()) {
      over.samples_received -= start->second.samples_received;
      over.dropped -= start->second.dropped;
      over.samples_lost -= start->second.samples_lost;
      over.deadline_misses -= start->second.deadline_misses;
    }
    health[instance] = {{"service", over.service},
                        {"samples_received", over.samples_received},
                        {"dropped", over.dropped},
                        {"samples_lost", over.samples_lost},
                        {"deadline_misses", over.deadline_misses}};
  }
  return report;
}

std::string soakSummary(const Json& report) {
  std::string out =
      format("hrvo-lab: soak %.0f s: %lld goals reached, %lld collisions, min clearance %.3f m\n",
             number(report, "duration_s"), (count(report, "goals_reached_total")),
             (count(report, "collisions")), number(report, "min_clearance_m"));
  out += format("hrvo-lab: %-14s %10s %10s %10s %10s %12s\n", "process", "start kB", "warm kB",
                "end kB", "max kB", "growth kB/h");
  for (const auto& [name, m] : report.at("memory_kb").items()) {
    out += format("hrvo-lab: %-14s %10llu %10llu %10llu %10llu %12.0f\n", name.c_str(),
                  (count(m, "start")), (count(m, "warm")), (count(m, "end")), (count(m, "max")),
                  number(m, "growth_kb_per_hour"));
  }
  out += format("hrvo-lab: %-14s %12s %10s %10s %10s\n", "instance", "received", "dropped", "lost",
                "deadline");
  for (const auto& [instance, h] : report.at("health").items()) {
    out += format("hrvo-lab: %-14s %12llu %10llu %10llu %10llu\n", instance.c_str(),
                  (count(h, "samples_received")), (count(h, "dropped")), (count(h, "samples_lost")),
                  (count(h, "deadline_misses")));
  }
  return out;
}

}  // namespace hrvo::lab
