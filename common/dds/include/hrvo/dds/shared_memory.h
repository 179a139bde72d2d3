// SPDX-License-Identifier: Apache-2.0
#pragma once

// What Fast DDS's shared-memory (SHM) transport takes in /dev/shm, and the check made before a
// participant is created. Each participant maps one segment of its own for what it sends, and
// Fast DDS touches the whole segment when the participant is created: on a tmpfs without room
// (a container's /dev/shm is 64 MB by default) that is a SIGBUS with nothing in the log. So the
// segment is sized for the participant's largest sample and the free space is checked first.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace hrvo::dds {

/// Where Fast DDS keeps its shared-memory files on Linux.
inline const std::filesystem::path kShmDir = "/dev/shm";

/// [bytes] Fast DDS's SHM segment when a profile uses its builtin transports.
inline constexpr std::uint64_t kFastDdsDefaultSegmentBytes = std::uint64_t{512} * 1024;

/// [bytes] The smallest segment of a participant that writes large samples (camera frames):
/// measured, a 786 KB frame at 15 Hz takes p50 ~11 ms through a 512 KiB segment and ~0.6 ms
/// through 4-8 MiB (../shared/notes/fastdds.md).
inline constexpr std::uint64_t kLargeSampleMinSegmentBytes = std::uint64_t{8} * 1024 * 1024;

/// [bytes] The segment of a participant whose largest sample is `largest_sample_bytes` (0: only
/// small ones): the profile's segment, or for large samples room for three in flight and at
/// least kLargeSampleMinSegmentBytes, in whole MiB.
std::uint64_t shmSegmentBytes(std::uint64_t profile_segment_bytes,
                              std::uint64_t largest_sample_bytes);

/// [bytes] What one participant with that segment takes in /dev/shm: the segment with Fast DDS's
/// header, its two listening ports (52,416-byte files with their locks, measured) and its share
/// of the domain's discovery port, in tmpfs pages.
std::uint64_t shmParticipantBytes(std::uint64_t segment_bytes);

/// The one line refusing a start when `needed` bytes do not fit in the `free` bytes of `dir`:
/// how much is needed by `what` (e.g. "this participant", "the lab's 8 participants"), how much
/// is free, and how to give more. Nothing when it fits.
std::optional<std::string> shmShortage(std::uint64_t needed, std::uint64_t free,
                                       const std::string& what,
                                       const std::filesystem::path& dir = kShmDir);

/// "8.0 MiB": bytes in MiB with one decimal, the unit of `df -h` and of `--shm-size=64m`.
std::string mebibytes(std::uint64_t bytes);

}  // namespace hrvo::dds
