// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hrvo/log/log.h"

namespace hrvo::lab {

/// `hrvo-lab run` arguments.
struct LabOptions {
  std::filesystem::path scenario;
  std::filesystem::path out_dir;
  std::filesystem::path config;   ///< the lab file (config/lab/lab.yaml)
  std::filesystem::path bin_dir;  ///< the services' binaries; empty: found next to hrvo-lab
  std::vector<std::string> simulator_faults;  ///< hrvo-simulator --fault specs
  /// (robot id, mission time [s]): SIGKILL that robot's agent then (a fault test).
  std::vector<std::pair<int, double>> kill_agents;
  /// Per service ("simulator", "localization", "bridge", "agent"): run its processes through
  /// this command, e.g. a network namespace (`deploy/netns/hrvo-netns exec --lab L --host {id}
  /// --`) or a container (`deploy/container/hrvo-container run --lab L --name {name} --mount
  /// {out} --`). In each word "{id}" becomes the robot id (empty for the other services),
  /// "{name}" the process name (simulator, localization, bridge, agent_<id>), "{out}" the
  /// absolute output directory, which holds every file a service reads or writes.
  std::map<std::string, std::vector<std::string>> prefixes;
  std::optional<int> domain_id;   ///< overrides the lab file's (and HRVO_DDS_DOMAIN)
  /// A soak run (`hrvo-lab soak`): robots cycle between start and goal for this long [s] of
  /// mission time, then everything stops; DIR/soak.json reports memory, health and safety.
  std::optional<double> soak_duration;
  double soak_sample_period = 10.0;  ///< [s] between memory samples of every process
  bool quiet = false;             ///< no progress lines
  /// --log-level of every service it starts; nothing: their own default (info).
  std::optional<log::Level> log_level;
  /// DDS Security on whatever the lab file says (its security.tool makes the identities).
  bool secure = false;
};

/// The services a prefix may name ("all" in `--prefix all=...` stands for each of them).
inline constexpr const char* kPrefixableServices[] = {"simulator", "localization", "bridge",
                                                      "agent"};

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitRunFailed = 1;  ///< a robot did not arrive, a collision, a service died
inline constexpr int kExitInterrupted = 130;

/// Runs the scenario through every service and writes out_dir/{trace.csv, metrics.json,
/// trace.png}, logs/ and config/. The caller must have blocked SIGCHLD, SIGINT and SIGTERM in
/// every thread. Returns the exit status (messages on stderr, progress on stdout).
int runLab(const LabOptions& options);

}  // namespace hrvo::lab
