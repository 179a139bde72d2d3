// SPDX-License-Identifier: Apache-2.0
#include "hrvo/dds/shared_memory.h"

#include <algorithm>
#include <cstdio>

namespace hrvo::dds {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1024} * 1024;
constexpr std::uint64_t kPageBytes = 4096;

constexpr std::uint64_t roundUp(std::uint64_t bytes, std::uint64_t unit) {
  return (bytes + unit - 1) / unit * unit;
}

}  // namespace

std::uint64_t shmSegmentBytes(std::uint64_t profile_segment_bytes,
                              std::uint64_t largest_sample_bytes) {
  if (largest_sample_bytes == 0) return profile_segment_bytes;
  // Three in flight: the one being written, the one a slow reader still holds, and one spare.
  constexpr std::uint64_t kSamplesInFlight = 3;
  return std::max({profile_segment_bytes, kLargeSampleMinSegmentBytes,
                   roundUp(kSamplesInFlight * largest_sample_bytes, kMiB)});
}

std::uint64_t shmParticipantBytes(std::uint64_t segment_bytes) {
  // Measured with Fast DDS 2.9: an 8 MiB segment is an 8,413,728-byte file (25 KiB header), a
  // port a 52,416-byte file, a lock or mutex file one page.
  constexpr std::uint64_t kSegmentHeaderBytes = std::uint64_t{64} * 1024;
  constexpr std::uint64_t kPortBytes = 52416;
  constexpr std::uint64_t kPortFiles = 3;  // metatraffic and user unicast, the domain's multicast
  const std::uint64_t port = roundUp(kPortBytes, kPageBytes) + 2 * kPageBytes;
  return roundUp(segment_bytes + kSegmentHeaderBytes, kPageBytes) + kPageBytes + kPortFiles * port;
}

std::string mebibytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / kMiB);
  return text;
}

std::optional<std::string> shmShortage(std::uint64_t needed, std::uint64_t free,
                                       const std::string& what,
                                       const std::filesystem::path& dir) {
  if (needed <= free) return std::nullopt;
  // Room for the rest of the lab too: twice the need, in 64 MiB steps.
  const std::uint64_t suggested = roundUp(2 * needed, 64 * kMiB) / kMiB;
  return dir.string() + " has " + mebibytes(free) + " free, " + what + " would take " +
         mebibytes(needed) + " of shared memory for DDS: give it more (podman/docker run "
         "--shm-size=" + std::to_string(suggested) + "m), remove what fills it, or run over UDP "
         "only (HRVO_DDS_PROFILE=hrvo_udp_only)";
}

}  // namespace hrvo::dds
