// SPDX-License-Identifier: Apache-2.0
// ReaderOptions::only_ids: the filter's reading of the serialized id, and a flood of strange ids
// that fills a plain reader's instances while the filtered reader still gets the lab's robots;
// IdLanes, both readers behind one callback.

#include "id_filter.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <set>

#include "hrvo/dds/dds.h"

namespace hrvo::dds {
namespace {

using namespace std::chrono_literals;
using hrvo_msgs::msg::RobotState;

constexpr int kFilterTestDomain = 232;
constexpr int kLanesTestDomain = 228;

std::vector<unsigned char> payload(std::int32_t id, bool little_endian) {
  std::vector<unsigned char> bytes = {0x00, static_cast<unsigned char>(little_endian ? 1 : 0), 0, 0};
  const auto u = static_cast<std::uint32_t>(id);
  for (int i = 0; i < 4; ++i) {
    const int shift = little_endian ? 8 * i : 8 * (3 - i);
    bytes.push_back(static_cast<unsigned char>(u >> shift));
  }
  bytes.insert(bytes.end(), {1, 2, 3, 4});  // the rest of the sample
  return bytes;
}

TEST(IdFilter, TheExpressionIsTheSortedIdsAndReadsBack) {
  EXPECT_EQ(detail::idFilterExpression({7, 2, -1, 2}), "-1,2,7");
  EXPECT_EQ(detail::idFilterExpression({3, 1}, true), "!1,3");
  EXPECT_EQ(detail::parseIdFilterExpression("-1,2,7"), (detail::IdSet{{-1, 2, 7}, false}));
  EXPECT_EQ(detail::parseIdFilterExpression("!1,3"), (detail::IdSet{{1, 3}, true}));
  for (const char* bad : {"", "!", "2,1", "1,1", "1,x", "1,,2", "99999999999", "1,2,"}) {
    EXPECT_FALSE(detail::parseIdFilterExpression(bad)) << bad;
  }
}

TEST(IdFilter, KeepsASampleByItsFirstMemberInEitherByteOrder) {
  const detail::IdSet only{{-5, 3, 70000}, false};
  const detail::IdSet except{{-5, 3, 70000}, true};
  for (const bool little : {true, false}) {
    for (const std::int32_t id : {-5, 3, 70000}) {
      const auto bytes = payload(id, little);
      EXPECT_TRUE(detail::idFilterKeeps(only, bytes.data(), bytes.size())) << id << little;
      EXPECT_FALSE(detail::idFilterKeeps(except, bytes.data(), bytes.size())) << id << little;
    }
    for (const std::int32_t id : {0, 4, -3, 70001}) {
      const auto bytes = payload(id, little);
      EXPECT_FALSE(detail::idFilterKeeps(only, bytes.data(), bytes.size())) << id << little;
      EXPECT_TRUE(detail::idFilterKeeps(except, bytes.data(), bytes.size())) << id << little;
    }
  }
  // 3 little-endian read as big-endian is 50331648: the byte order is taken from the header.
  auto swapped = payload(3, true);
  swapped[1] = 0;
  EXPECT_FALSE(detail::idFilterKeeps(only, swapped.data(), swapped.size()));
  // Too short, another encapsulation (XCDR2, 0x0007), no payload: dropped by either.
  const auto bytes = payload(3, true);
  auto xcdr2 = payload(3, true);
  xcdr2[1] = 0x07;
  for (const bool except_listed : {false, true}) {
    const detail::IdSet& set = except_listed ? except : only;
    EXPECT_FALSE(detail::idFilterKeeps(set, bytes.data(), 7));
    EXPECT_FALSE(detail::idFilterKeeps(set, xcdr2.data(), xcdr2.size()));
    EXPECT_FALSE(detail::idFilterKeeps(set, nullptr, 0));
  }
}

// Ids seen by one reader, and a wait for a set of them.
class SeenIds {
 public:
  auto callback() {
    return [this](const RobotState& state, const SampleInfo&) {
      {
        const std::lock_guard lock(mutex_);
        seen_.insert(state.robot_id());
      }
      changed_.notify_all();
    };
  }
  bool waitForAll(const std::set<std::int32_t>& ids, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] {
      return std::all_of(ids.begin(), ids.end(), [&](std::int32_t id) { return seen_.count(id); });
    });
  }
  std::set<std::int32_t> seen() {
    const std::lock_guard lock(mutex_);
    return seen_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::set<std::int32_t> seen_;
};

TEST(IdFilter, AFloodOfStrangeIdsDoesNotCrowdOutTheLabsRobots) {
  const ParticipantConfig config{HRVO_DDS_QOS_FILE, std::string(kDefaultParticipantProfile),
                                 kFilterTestDomain};
  Participant lab(config, "lab_reader");
  SeenIds plain_seen;
  SeenIds filtered_seen;
  SeenIds others_seen;
  ReaderOptions only_lab;
  only_lab.only_ids = std::vector<std::int32_t>{1, 2, 3, 4};
  ReaderOptions all_but_lab;
  all_but_lab.except_ids = only_lab.only_ids;
  const Reader<RobotState> plain(lab, plain_seen.callback());
  const Reader<RobotState> filtered(lab, filtered_seen.callback(), {}, only_lab);
  const Reader<RobotState> others(lab, others_seen.callback(), {}, all_but_lab);

  Participant stranger(config, "stranger");
  Writer<RobotState> flood(stranger);
  Participant localization(config, "localization");
  Writer<RobotState> states(localization);
  ASSERT_TRUE(flood.waitForMatch(3, 20s));
  ASSERT_TRUE(states.waitForMatch(3, 20s));

  // As many strange ids as a reader holds instances (max_instances 1024 in the profiles).
  RobotState state;
  state.radius(0.17);
  for (std::int32_t id = 1000; id < 2024; ++id) {
    state.robot_id(id);
    ASSERT_TRUE(flood.write(state));
  }
  ASSERT_TRUE(flood.waitForAcknowledgments(20s));
  for (std::int32_t id = 1; id <= 4; ++id) {
    state.robot_id(id);
    ASSERT_TRUE(states.write(state));
  }
  // Not acknowledged: the plain reader has no instance left for them, and says so never.
  EXPECT_TRUE(filtered_seen.waitForAll({1, 2, 3, 4}, 10s));
  const std::set<std::int32_t> filtered_ids = filtered_seen.seen();
  EXPECT_EQ(filtered_ids, (std::set<std::int32_t>{1, 2, 3, 4}));  // and no stranger
  // The lane of the others holds strangers only (as many as it has instances).
  const std::set<std::int32_t> other_ids = others_seen.seen();
  EXPECT_FALSE(other_ids.empty());
  EXPECT_TRUE(std::none_of(other_ids.begin(), other_ids.end(),
                           [](std::int32_t id) { return id >= 1 && id <= 4; }));
  // The plain reader, for comparison: its instances are the strangers'.
  const std::set<std::int32_t> plain_ids = plain_seen.seen();
  const auto lab_ids = std::count_if(plain_ids.begin(), plain_ids.end(),
                                     [](std::int32_t id) { return id >= 1 && id <= 4; });
  std::cout << "unfiltered reader: " << plain_ids.size() << " ids, " << lab_ids
            << " of the lab's 4; filtered reader: " << filtered_ids.size() << " ids\n";
}

// Ids seen by IdLanes, by lane.
class SeenLanes {
 public:
  auto callback() {
    return [this](const RobotState& state, const SampleInfo&, bool listed) {
      {
        const std::lock_guard lock(mutex_);
        (listed ? listed_ : unlisted_).insert(state.robot_id());
      }
      changed_.notify_all();
    };
  }
  bool waitForCount(std::size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout,
                             [&] { return listed_.size() + unlisted_.size() >= count; });
  }
  std::set<std::int32_t> listed() {
    const std::lock_guard lock(mutex_);
    return listed_;
  }
  std::set<std::int32_t> unlisted() {
    const std::lock_guard lock(mutex_);
    return unlisted_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::set<std::int32_t> listed_;
  std::set<std::int32_t> unlisted_;
};

TEST(IdLanes, ListedIdsComeThroughTheirLaneAndTheRestThroughTheOther) {
  const ParticipantConfig config{HRVO_DDS_QOS_FILE, std::string(kDefaultParticipantProfile),
                                 kLanesTestDomain};
  Participant lab(config, "lab_reader");
  SeenLanes with_list;
  SeenLanes without_list;
  const IdLanes<RobotState> lanes(lab, std::vector<std::int32_t>{1, 2}, with_list.callback());
  const IdLanes<RobotState> one_lane(lab, std::nullopt, without_list.callback());

  Participant localization(config, "localization");
  Writer<RobotState> states(localization);
  ASSERT_TRUE(states.waitForMatch(3, 20s));  // the two lanes and the one reader
  RobotState state;
  state.radius(0.17);
  for (const std::int32_t id : {1, 2, 7, 8}) {
    state.robot_id(id);
    ASSERT_TRUE(states.write(state));
  }
  ASSERT_TRUE(states.waitForAcknowledgments(20s));
  ASSERT_TRUE(with_list.waitForCount(4, 10s));
  ASSERT_TRUE(without_list.waitForCount(4, 10s));
  EXPECT_EQ(with_list.listed(), (std::set<std::int32_t>{1, 2}));
  EXPECT_EQ(with_list.unlisted(), (std::set<std::int32_t>{7, 8}));
  // No list: one reader, and nothing is listed.
  EXPECT_TRUE(without_list.listed().empty());
  EXPECT_EQ(without_list.unlisted(), (std::set<std::int32_t>{1, 2, 7, 8}));
}

}  // namespace
}  // namespace hrvo::dds
