// SPDX-License-Identifier: Apache-2.0
#include "lab_staging.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "hrvo/config/yaml_map.h"
#include "hrvo/sys/free_space.h"
#include "hrvo/sys/install_layout.h"
#include "hrvo/sys/output_file.h"
#include "lab_plan.h"

namespace hrvo::lab {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  if (!sys::writeFileAtomically(path, text)) {
    throw std::runtime_error(path.string() + ": cannot write file");
  }
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): where to, what, and under which name.
fs::path copyInto(const fs::path& dir, const fs::path& file, const fs::path& name) {
  fs::path copy = dir / name;
  std::error_code error;
  if (fs::exists(copy) && fs::equivalent(file, copy, error)) return copy;
  if (!fs::copy_file(file, copy, fs::copy_options::overwrite_existing, error)) {
    throw std::runtime_error(copy.string() + ": cannot copy " + file.string() +
                             " there: " + error.message());
  }
  return copy;
}

YAML::Node loadYaml(const fs::path& path) {
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::Exception& error) {
    throw config::ConfigError(path.string() + ": " + error.what());
  }
}

// Measured: four_corners 1085 trace rows, 56 kB (~60 bytes a row).
std::uintmax_t resultBytes(const config::Scenario& scenario, std::optional<double> soak_duration) {
  constexpr double kMaxFrameRate = 30.0;
  constexpr double kBytesPerRobotFrame = 256.0;
  constexpr std::uintmax_t kLogsAndFigure = 32u << 20;
  const double seconds = soak_duration.value_or(scenario.max_time);
  return kLogsAndFigure +
         static_cast<std::uintmax_t>(static_cast<double>(scenario.robots.size()) * seconds *
                                     kMaxFrameRate * kBytesPerRobotFrame);
}

void requireFreeSpace(const fs::path& dir, std::uintmax_t needed) {
  fs::path existing = dir;
  while (!fs::exists(existing) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  std::error_code error;
  const std::optional<std::uint64_t> available = sys::freeBytes(existing, &error);
  if (!available) {
    throw std::runtime_error(dir.string() + ": cannot tell its free space: " + error.message());
  }
  if (*available < needed) {
    throw std::runtime_error(dir.string() + ": " + std::to_string(*available >> 20) +
                             " MiB free, the run's results need up to " +
                             std::to_string((needed + (1u << 20) - 1) >> 20) +
                             " MiB: free some space or choose another --out");
  }
}

SharedMemoryNeed sharedMemoryNeed(std::uint64_t participant_bytes, std::uint64_t camera_bytes,
                                  const std::map<std::string, std::vector<std::string>>& prefixes,
                                  int agents) {
  SharedMemoryNeed need{participant_bytes, 1};  // the launcher's own
  const auto add = [&](const std::string& service, std::uint64_t bytes, int count) {
    if (prefixes.contains(service)) return;
    need.bytes += bytes * static_cast<std::uint64_t>(count);
    need.participants += count;
  };
  add("simulator", camera_bytes, 1);
  add("localization", participant_bytes, 1);
  add("bridge", participant_bytes, 1);
  add("agent", participant_bytes, agents);
  return need;
}

sys::UniqueFd claimDomain(int domain) {
  const fs::path lock_file =
      fs::temp_directory_path() / ("hrvo-lab-domain-" + std::to_string(domain) + ".lock");
  sys::UniqueFd fd(::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644));
  if (!fd) throw std::runtime_error(lock_file.string() + ": cannot open the domain's lock file");
  if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) {
    std::ifstream holder(lock_file);
    std::string pid;
    holder >> pid;
    throw std::runtime_error("domain " + std::to_string(domain) +
                             " is in use by another hrvo-lab on this machine (pid " +
                             (pid.empty() ? "?" : pid) + "): choose another --domain");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd.get(), 0) != 0 || ::write(fd.get(), pid.data(), pid.size()) < 0) {
    // The lock is what counts; the pid is only for the message.
  }
  return fd;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): this binary's folder, then the fallback.
fs::path defaultLabConfig(const fs::path& self_dir, const fs::path& build_default) {
  const std::optional<fs::path> installed = sys::installedConfigDir(self_dir);
  return installed ? *installed / "lab" / "lab.yaml" : build_default;
}

fs::path findBinary(const std::string& name, const fs::path& bin_dir) {
  std::vector<fs::path> candidates;
  if (!bin_dir.empty()) {
    candidates.push_back(bin_dir / name);
  } else {
    const fs::path self = sys::executableDirectory();
    candidates.push_back(self / name);
    candidates.push_back(self / ".." / name.substr(std::string("hrvo-").size()) / name);
  }
  for (const fs::path& candidate : candidates) {
    if (::access(candidate.c_str(), X_OK) == 0) return fs::absolute(candidate).lexically_normal();
  }
  throw config::ConfigError(name + ": not found (looked at " + candidates.front().string() +
                            (candidates.size() > 1 ? ", " + candidates.back().string() : "") +
                            "; --bin-dir DIR names the services' directory)");
}

std::vector<std::string> wrapCommand(const std::vector<std::string>* prefix, const std::string& id,
                                     const std::string& name, const fs::path& out,
                                     std::vector<std::string> argv) {
  if (prefix == nullptr) return argv;
  const std::pair<std::string, std::string> placeholders[] = {
      {"{id}", id}, {"{name}", name}, {"{out}", out.string()}};
  std::vector<std::string> command;
  for (std::string word : *prefix) {
    for (const auto& [placeholder, value] : placeholders) {
      for (std::size_t at = 0; (at = word.find(placeholder, at)) != std::string::npos;
           at += value.size()) {
        word.replace(at, placeholder.size(), value);
      }
    }
    command.push_back(word);
  }
  command.insert(command.end(), argv.begin(), argv.end());
  return command;
}

fs::path stageAgentMap(const fs::path& config_dir, const arena::StaticMap& map,
                       const std::string& scenario_name) {
  if (map.empty()) {
    std::error_code ignored;
    fs::remove(config_dir / kMapFile, ignored);
    return {};
  }
  writeFile(config_dir / kMapFile, mapFileText(map, scenario_name));
  return kMapFile;
}

std::vector<fs::path> earlierOutputs(const fs::path& out, const fs::path& run_dir) {
  return {
      out / "trace.csv",           out / "metrics.json",     out / "trace.png",
      out / "soak.json",           run_dir / "ports.yaml",   run_dir / "camera.yaml",
      run_dir / "frame_truth.csv", run_dir / "commands.csv", run_dir / "simulator_metrics.json"};
}

}  // namespace hrvo::lab
