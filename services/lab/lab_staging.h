// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/config/scenario.h"
#include "hrvo/sys/unique_fd.h"
#include "simulator_config.h"

namespace hrvo::lab {

// What a run checks and stages before any process starts: the output directory's room, the
// shared memory its participants need, the domain's claim, the services' binaries and
// command lines, and the files it reads and writes. Each refusal is one line naming what and
// how to mend it.

/// @throws std::runtime_error "<path>: cannot open file"
std::string readFile(const std::filesystem::path& path);
/// Replaces `path` atomically. @throws std::runtime_error "<path>: cannot write file"
void writeFile(const std::filesystem::path& path, const std::string& text);
/// Copies `file` to dir/name (unless it is that file) and returns the copy's path.
/// @throws std::runtime_error naming both
std::filesystem::path copyInto(const std::filesystem::path& dir, const std::filesystem::path& file,
                               const std::filesystem::path& name);
/// @throws config::ConfigError "<path>: <yaml-cpp's problem>"
YAML::Node loadYaml(const std::filesystem::path& path);

/// [byte] What a run writes at most: per robot and frame (at most 30 Hz) a trace row, a
/// frame-truth row and a command-log row, with room to spare, plus logs and the figure.
std::uintmax_t resultBytes(const config::Scenario& scenario, std::optional<double> soak_duration);

/// A full disk found at the end would lose the mission's results: refuses before it starts.
/// `dir` need not exist yet (its nearest existing parent is asked).
/// @throws std::runtime_error "<dir>: N MiB free, the run's results need up to M MiB: ..."
void requireFreeSpace(const std::filesystem::path& dir, std::uintmax_t needed);

/// The shared memory of the run's participants that map their segment in this host's /dev/shm
/// (a service behind a --prefix wrapper may have its own /dev/shm and checks it itself).
struct SharedMemoryNeed {
  std::uint64_t bytes = 0;
  int participants = 0;
};
/// `participant_bytes`: one participant's segment; `camera_bytes`: the simulator's, which
/// writes the frames; the launcher's own participant is counted too.
SharedMemoryNeed sharedMemoryNeed(std::uint64_t participant_bytes, std::uint64_t camera_bytes,
                                  const std::map<std::string, std::vector<std::string>>& prefixes,
                                  int agents);

/// One lab per DDS domain on this machine: claimed with a lock file in the temporary directory
/// held for the run (across machines, discovery finds another lab).
/// @throws std::runtime_error "domain D is in use by another hrvo-lab on this machine (pid P)..."
sys::UniqueFd claimDomain(int domain);

/// A service binary: in `bin_dir` if given, else next to hrvo-lab (installed) or in its sibling
/// build directory (build/services/<service>/hrvo-<service>).
/// @throws config::ConfigError naming where it looked and --bin-dir
std::filesystem::path findBinary(const std::string& name, const std::filesystem::path& bin_dir);

/// The lab file hrvo-lab in `self_dir` reads without --config: installed, lab/lab.yaml of the
/// installed configs (sys::installedConfigDir); in the build tree `build_default` (the source
/// tree's config/lab/lab.yaml).
std::filesystem::path defaultLabConfig(const std::filesystem::path& self_dir,
                                       const std::filesystem::path& build_default);

/// `argv` behind a service's --prefix words, in which "{id}", "{name}" and "{out}" become
/// `id`, `name` and `out` (LabOptions::prefixes); no prefix: `argv` itself.
std::vector<std::string> wrapCommand(const std::vector<std::string>* prefix, const std::string& id,
                                     const std::string& name, const std::filesystem::path& out,
                                     std::vector<std::string> argv);

/// The agents' static map, staged: when `map` is not empty, written to config_dir/kMapFile
/// (mapFileText) and its name relative to config_dir returned (RunPlan::map_file, as the
/// agents' settings beside it name it); an empty map: an empty path, and any earlier run's map
/// file removed. @throws std::runtime_error "<path>: cannot write file"
std::filesystem::path stageAgentMap(const std::filesystem::path& config_dir,
                                    const arena::StaticMap& map, const std::string& scenario_name);

/// The files an earlier run in `out` may have left whose presence would pass for this run's.
std::vector<std::filesystem::path> earlierOutputs(const std::filesystem::path& out,
                                                  const std::filesystem::path& run_dir);

}  // namespace hrvo::lab
