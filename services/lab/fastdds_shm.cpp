// SPDX-License-Identifier: Apache-2.0
#include "fastdds_shm.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <charconv>
#include <fstream>
#include <map>
#include <system_error>
#include <vector>

namespace hrvo::lab {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPrefix = "fastrtps_";
constexpr std::string_view kPortPrefix = "fastrtps_port";
constexpr std::string_view kLockSuffix = "_el";
constexpr std::string_view kSemPrefix = "sem.";
constexpr std::string_view kMutexSuffix = "_mutex";
// The RTPS well-known port mapping (DDSI-RTPS 2.x, 9.6.1.1), as Fast DDS uses it for SHM ports.
constexpr int kPortBase = 7400;
constexpr int kDomainGain = 250;
constexpr int kMaxDomain = 232;

// True if some process holds the lock (the file stays open and locked in every live owner).
bool lockedByAnother(const fs::path& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);  // also releases our lock
  return locked;
}

// The files directly in `dir` that a live process maps or holds open, the calling process
// included unless `caller` says it holds no participant. Processes this user may not inspect are
// not seen: their files are not this user's to remove either (/dev/shm is sticky), unless it is
// root, which sees every process but a sandbox's init.
std::set<std::string> filesInUse(const fs::path& dir, ShmCaller caller) {
  const std::string self = std::to_string(::getpid());
  std::set<std::string> in_use;
  const std::string prefix = (fs::absolute(dir).lexically_normal() / "").string();
  const auto note = [&](std::string_view path) {
    if (!path.starts_with(prefix)) return;
    path.remove_prefix(prefix.size());
    if (path.ends_with(" (deleted)")) return;  // unlinked: not the file in the directory
    if (path.find('/') == std::string_view::npos) in_use.emplace(path);
  };
  std::error_code error;
  for (const auto& process : fs::directory_iterator("/proc", error)) {
    const std::string pid = process.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (caller == ShmCaller::kHoldsNoParticipant && pid == self) continue;
    std::ifstream maps(process.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const std::size_t slash = line.find('/');
      if (slash != std::string::npos) note(std::string_view(line).substr(slash));
    }
    std::error_code fd_error;
    for (const auto& fd : fs::directory_iterator(process.path() / "fd", fd_error)) {
      std::error_code link_error;
      const fs::path target = fs::read_symlink(fd.path(), link_error);
      if (!link_error) note(target.string());
    }
  }
  return in_use;
}

}  // namespace

std::set<std::string> fastddsShmFiles(const fs::path& dir) {
  std::set<std::string> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(kPrefix) || name.starts_with("sem.fastrtps_")) files.insert(name);
  }
  return files;
}

std::string shmGroupOf(const std::string& file) {
  std::string_view name = file;
  if (name.starts_with(kSemPrefix) && name.ends_with(kMutexSuffix)) {
    name.remove_prefix(kSemPrefix.size());
    name.remove_suffix(kMutexSuffix.size());
  } else if (name.ends_with(kLockSuffix)) {
    name.remove_suffix(kLockSuffix.size());
  }
  return std::string(name);
}

std::optional<int> shmPortDomain(const std::string& group) {
  if (!std::string_view(group).starts_with(kPortPrefix)) return std::nullopt;
  const char* first = group.data() + kPortPrefix.size();
  const char* last = group.data() + group.size();
  int port = 0;
  const auto [end, error] = std::from_chars(first, last, port);
  if (error != std::errc{} || end != last || port < kPortBase) return std::nullopt;
  const int domain = (port - kPortBase) / kDomainGain;
  if (domain > kMaxDomain) return std::nullopt;
  return domain;
}

std::set<std::string> zombieShmFiles(const fs::path& dir, const ShmGroupFilter& filter,
                                     ShmCaller caller) {
  std::map<std::string, std::vector<std::string>> groups;
  for (const std::string& file : fastddsShmFiles(dir)) {
    const std::string group = shmGroupOf(file);
    if (!filter || filter(group)) groups[group].push_back(file);
  }
  std::set<std::string> zombies;
  if (groups.empty()) return zombies;
  const std::set<std::string> in_use = filesInUse(dir, caller);
  for (const auto& [group, files] : groups) {
    bool held = false;
    for (const std::string& file : files) {
      held = held || in_use.contains(file);
      if (file == group + std::string(kLockSuffix)) held = held || lockedByAnother(dir / file);
    }
    if (held) continue;
    zombies.insert(files.begin(), files.end());
  }
  return zombies;
}

int removeZombieShmFiles(const fs::path& dir, const ShmGroupFilter& filter, ShmCaller caller) {
  int removed = 0;
  for (const std::string& name : zombieShmFiles(dir, filter, caller)) {
    std::error_code error;
    if (fs::remove(dir / name, error)) ++removed;
  }
  return removed;
}

}  // namespace hrvo::lab
