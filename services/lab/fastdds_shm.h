// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>

namespace hrvo::lab {

/// Fast DDS's shared-memory files in `dir` (fastrtps_* and sem.fastrtps_*).
std::set<std::string> fastddsShmFiles(const std::filesystem::path& dir = "/dev/shm");

/// The name that Fast DDS's files of one segment or port share: "fastrtps_<id>" for
/// "fastrtps_<id>", "fastrtps_<id>_el" (its lock) and "sem.fastrtps_<id>_mutex".
std::string shmGroupOf(const std::string& file);

/// The DDS domain whose participants use the SHM port group `group` ("fastrtps_port<N>"): the
/// RTPS port mapping (port base 7400, domain gain 250) gives N = 7400 + 250 * domain + offset.
/// Nothing for a segment group or a port outside the mapping.
std::optional<int> shmPortDomain(const std::string& group);

/// Which groups a caller deals with (for example those of one lab run).
using ShmGroupFilter = std::function<bool(const std::string& group)>;

/// Whether the calling process's own mappings count as holding a group. Fast DDS may keep the
/// segments of the participants it heard from mapped after its own participants are gone; a
/// launcher that has destroyed all of its participants says kHoldsNoParticipant, so that a
/// killed service's segment it once read from is still found.
enum class ShmCaller { kMayHoldParticipants, kHoldsNoParticipant };

/// The files of the groups that no live process holds: no file of the group is mapped or open in
/// any process (/proc/<pid>/maps and fd), and its lock file, if any, can be locked. A process
/// killed before it could unlink its files leaves them so; so does a port whose listener was
/// killed once the others have closed it (port and mutex, no lock file: `fastdds shm clean` does
/// not see those). Safe while other Fast DDS processes run.
std::set<std::string> zombieShmFiles(const std::filesystem::path& dir = "/dev/shm",
                                     const ShmGroupFilter& filter = {},
                                     ShmCaller caller = ShmCaller::kMayHoldParticipants);
/// Removes zombieShmFiles(dir, filter); returns the number of files removed.
int removeZombieShmFiles(const std::filesystem::path& dir = "/dev/shm",
                         const ShmGroupFilter& filter = {},
                         ShmCaller caller = ShmCaller::kMayHoldParticipants);

}  // namespace hrvo::lab
