// SPDX-License-Identifier: Apache-2.0
// Seeded random bytes through a RobotLink's stream path (the parser inside the bridge core): no
// crash, no hang, no false frame, and random input never makes the bridge move a robot. A
// second case hides intact frames in garbage: every one of them is found.

#include <gtest/gtest.h>

#include <random>

#include "link_test_util.h"

namespace hrvo::bridge::test {
namespace {

// Everything the bridge wrote, decoded; fails on any Drive Direct that is not a stop.
void expectOnlyStops(RobotLink& link, oi::CommandParser& robot) {
  for (const oi::Command& c : drain(link, robot)) {
    if (const auto* drive = std::get_if<oi::cmd::DriveDirect>(&c)) {
      EXPECT_EQ(drive->right_mm_s, 0);
      EXPECT_EQ(drive->left_mm_s, 0);
    }
  }
}

TEST(BridgeParserFuzz, RandomBytesCommitNoFrameAndMoveNoRobot) {
  std::mt19937 rng(20240605);  // fixed seed
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> chunk_size(1, 64);
  // The link stays open throughout, so that every byte goes through the parser.
  LinkTiming timing;
  timing.link_timeout = std::chrono::hours(1);
  timing.handshake_timeout = std::chrono::hours(1);
  RobotLink link(testRobot(), timing);
  oi::CommandParser robot;
  Time now = kT0;
  link.tick(now);
  link.takeActions();
  link.onOpened(now);
  expectOnlyStops(link, robot);
  std::size_t fed = 0;
  std::vector<std::uint8_t> chunk;
  while (fed < 2'000'000) {
    chunk.resize(static_cast<std::size_t>(chunk_size(rng)));
    for (auto& b : chunk) b = static_cast<std::uint8_t>(byte(rng));
    // Bias towards the header and N so that candidate frames are examined often.
    if (chunk.size() > 2 && byte(rng) < 64) {
      chunk[0] = oi::kStreamHeader;
      chunk[1] = 22;
    }
    link.onBytes(now, chunk);
    fed += chunk.size();
    now += 1ms;
    link.tick(now);
    ASSERT_TRUE(link.takeActions().empty());
    expectOnlyStops(link, robot);
    ASSERT_NE(link.phase(), Phase::kActive);
    ASSERT_NE(link.phase(), Phase::kAwaitingSafe);
  }
  EXPECT_EQ(link.parserStats().frames_ok, 0U);
  EXPECT_GT(link.parserStats().header_mismatches + link.parserStats().framesCorrupt(), 0U);
  EXPECT_EQ(link.parserStats().bytes_total, fed);
  EXPECT_EQ(link.phase(), Phase::kHandshake);  // still waiting for a first valid frame
}

TEST(BridgeParserFuzz, IntactFramesHiddenInGarbageAreAllFound) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> gap(0, 40);
  std::uniform_int_distribution<int> chunk_size(1, 50);
  RobotLink link(testRobot(), LinkTiming{});
  Time t = bringUp(link, kT0);
  const std::size_t ok_before = link.parserStats().frames_ok;
  std::vector<std::uint8_t> stream;
  constexpr int kFrames = 5000;
  for (int i = 0; i < kFrames; ++i) {
    const int n = gap(rng);
    for (int k = 0; k < n; ++k) {
      // Garbage without the header byte cannot swallow the frame that follows it.
      auto b = static_cast<std::uint8_t>(byte(rng));
      stream.push_back(b == oi::kStreamHeader ? 0 : b);
    }
    const auto f = frame(2, static_cast<std::uint8_t>(i % 16));
    stream.insert(stream.end(), f.begin(), f.end());
  }
  std::size_t at = 0;
  while (at < stream.size()) {
    const std::size_t n = std::min(stream.size() - at, static_cast<std::size_t>(chunk_size(rng)));
    link.onBytes(t, std::span<const std::uint8_t>(stream).subspan(at, n));
    at += n;
  }
  EXPECT_EQ(link.parserStats().frames_ok - ok_before, static_cast<std::size_t>(kFrames));
  EXPECT_EQ(link.phase(), Phase::kActive);
}

}  // namespace
}  // namespace hrvo::bridge::test
