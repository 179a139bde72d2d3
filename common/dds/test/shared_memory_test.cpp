// SPDX-License-Identifier: Apache-2.0
// The shared-memory budget: segments sized for what a participant sends, and the one line that
// refuses a start when /dev/shm has no room (the lab tests run it in a 64 MiB and a 4 MiB tmpfs).

#include "hrvo/dds/shared_memory.h"

#include <gtest/gtest.h>

#include "hrvo/dds/error.h"
#include "hrvo/dds/participant.h"
#include "hrvo/dds/topics.h"

namespace hrvo::dds {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1024} * 1024;
constexpr std::uint64_t kSmallSegment = std::uint64_t{512} * 1024;

TEST(SharedMemory, SmallWritersKeepTheProfilesSegment) {
  EXPECT_EQ(shmSegmentBytes(kSmallSegment, 0), kSmallSegment);
  EXPECT_EQ(shmSegmentBytes(3 * kMiB, 0), 3 * kMiB);
}

TEST(SharedMemory, FrameWritersGetRoomForThreeFramesAndAtLeastTheMeasuredMinimum) {
  // A 1024x768 mono8 frame: the measured 8 MiB.
  EXPECT_EQ(shmSegmentBytes(kSmallSegment, 1024 * 768 + 4096), kLargeSampleMinSegmentBytes);
  // 2048x1536: three frames, rounded up to whole MiB.
  const std::uint64_t hd = 2048 * 1536 + 4096;
  EXPECT_EQ(shmSegmentBytes(kSmallSegment, hd), 10 * kMiB);
  EXPECT_GE(shmSegmentBytes(kSmallSegment, hd), 3 * hd);
  // A profile asking for more than that keeps its size.
  EXPECT_EQ(shmSegmentBytes(32 * kMiB, hd), 32 * kMiB);
}

TEST(SharedMemory, AParticipantTakesItsSegmentPlusItsPortFiles) {
  // Measured in /dev/shm: an 8 MiB segment is an 8,413,728-byte file, each port 52,416 bytes.
  const std::uint64_t bytes = shmParticipantBytes(8 * kMiB);
  EXPECT_GE(bytes, 8'413'728u + 2 * 52'416u);
  EXPECT_LT(bytes, 8 * kMiB + kMiB);
  EXPECT_LT(shmParticipantBytes(kSmallSegment), kMiB);
}

TEST(SharedMemory, ShortageIsOneLineWithNeedFreeAndRemedies) {
  EXPECT_FALSE(shmShortage(10 * kMiB, 10 * kMiB, "this participant"));
  const auto line = shmShortage(13 * kMiB + kMiB / 2, 4 * kMiB, "the lab's 8 DDS participants");
  ASSERT_TRUE(line);
  EXPECT_EQ(*line,
            "/dev/shm has 4.0 MiB free, the lab's 8 DDS participants would take 13.5 MiB of shared "
            "memory for DDS: give it more (podman/docker run --shm-size=64m), remove what fills "
            "it, or run over UDP only (HRVO_DDS_PROFILE=hrvo_udp_only)");
  EXPECT_EQ(line->find('\n'), std::string::npos);
  // Room for the rest too: twice the need, in 64 MiB steps.
  EXPECT_NE(shmShortage(40 * kMiB, 0, "x")->find("--shm-size=128m"), std::string::npos);
}

TEST(SharedMemory, TheProfilesSizeEachParticipantForWhatItWrites) {
  ParticipantConfig config{HRVO_DDS_QOS_FILE, std::string(kDefaultParticipantProfile), 0};
  const auto small = sharedMemoryBytes(config);
  ASSERT_TRUE(small);
  EXPECT_EQ(*small, shmParticipantBytes(kSmallSegment));
  config.largest_sample_bytes = 1024 * 768 + 4096;
  EXPECT_EQ(sharedMemoryBytes(config), shmParticipantBytes(kLargeSampleMinSegmentBytes));
  config.profile = std::string(kUdpOnlyParticipantProfile);
  EXPECT_FALSE(sharedMemoryBytes(config));  // no shared memory at all
  config.profile = "no_such_profile";
  EXPECT_THROW(sharedMemoryBytes(config), DdsError);
}

}  // namespace
}  // namespace hrvo::dds
