// SPDX-License-Identifier: Apache-2.0
#include "lab_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hrvo::lab {
namespace {

WallTime ns(std::int64_t since_epoch) { return WallTime(Duration(since_epoch)); }

TEST(Distribution, QuantilesInterpolateBetweenOrderStatistics) {
  // 0..100: the q-quantile is 100 q exactly.
  std::vector<double> values;
  for (int i = 100; i >= 0; --i) values.push_back(i);
  const Distribution d = distributionOf(values);
  EXPECT_EQ(d.samples, 101u);
  EXPECT_DOUBLE_EQ(d.p50, 50.0);
  EXPECT_DOUBLE_EQ(d.p95, 95.0);
  EXPECT_DOUBLE_EQ(d.p99, 99.0);
  EXPECT_DOUBLE_EQ(d.max, 100.0);
  EXPECT_EQ(distributionOf({}).samples, 0u);
  // Two values: the median is their mean.
  EXPECT_DOUBLE_EQ(distributionOf({1.0, 3.0}).p50, 2.0);
}

TEST(LocalizationError, MatchesStatesToTheirFrameByStampAndId) {
  const std::string truth =
      "sequence,capture_stamp_ns,t,id,x,y,theta\n"
      "5,1000,0.0,1,1.0,2.0,0.0\n"
      "5,1000,0.0,2,-1.0,0.0,0.0\n"
      "6,2000,0.1,1,1.1,2.0,0.0\n";
  const std::vector<StateSample> states = {
      {1, ns(1000), 1.003, 2.004, {}},  // 5 mm off
      {2, ns(1000), -1.0, 0.0, {}},     // exact
      {1, ns(2000), 1.1, 2.01, {}},     // 10 mm off
      {1, ns(500), 9.0, 9.0, {}},       // a frame before the mission: not in the truth, ignored
      {3, ns(1000), 0.0, 0.0, {}},      // no such robot in that frame: ignored
  };
  const Distribution d = localizationError(truth, "truth.csv", states);
  EXPECT_EQ(d.samples, 3u);
  EXPECT_NEAR(d.p50, 0.005, 1e-12);
  EXPECT_NEAR(d.max, 0.010, 1e-12);
  EXPECT_EQ(firstCapture(truth, "truth.csv"), ns(1000));
  EXPECT_EQ(firstCapture("sequence,capture_stamp_ns,t,id,x,y,theta\n", "empty.csv"), std::nullopt);
}

TEST(LocalizationError, MalformedTruthNamesFileLineAndValue) {
  try {
    localizationError("sequence,capture_stamp_ns,t,id,x,y,theta\n1,2,3,4,abc,6,7\n", "run/f.csv",
                      {});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "run/f.csv: line 2: expected a finite number (got 'abc')");
  }
  try {
    localizationError("t,id\n", "run/f.csv", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(),
                 "run/f.csv: line 1: expected the header 'sequence,capture_stamp_ns,t,id,x,y,"
                 "theta' (got 't,id')");
  }
  EXPECT_THROW(localizationError("sequence,capture_stamp_ns,t,id,x,y,theta\n1,2,3\n", "f", {}),
               std::runtime_error);
}

TEST(CommandLatency, CountsCommandsFromStatesOfTheMissionOnly) {
  const std::string log =
      "robot_id,sequence_number,state_capture_stamp_ns,stamp_ns,received_ns,left_speed,"
      "right_speed\n"
      "1,1,1000000000,1010000000,1012000000,0.2,0.25\n"  // 12 ms, the agent's command after 10
      "1,2,1000000000,0,1070000000,0.2,0.25\n"  // the same state 58 ms later: a repeat, ignored
      "1,3,0,0,1050000000,0,0\n"                // a stop without a state: ignored
      "2,1,900000000,0,905000000,0,0\n"         // before the mission's first frame: ignored
      "2,2,1100000000,1103000000,1104000000,0.1,0.1\n";  // 4 ms, the agent's command after 3
  const CommandLatency latency = commandLatency(log, "commands.csv", ns(1000000000));
  const Distribution& d = latency.to_bridge;
  EXPECT_EQ(d.samples, 2u);
  EXPECT_NEAR(d.p50, 0.008, 1e-12);
  EXPECT_NEAR(d.max, 0.012, 1e-12);
  EXPECT_EQ(latency.to_command.samples, 2u);
  EXPECT_NEAR(latency.to_command.p50, 0.0065, 1e-12);
  EXPECT_NEAR(latency.to_command.max, 0.010, 1e-12);
  EXPECT_THROW(commandLatency("robot_id\n", "c.csv", ns(0)), std::runtime_error);
}

TEST(StateLatency, CaptureToReceiptOfTheMissionsStates) {
  const std::vector<StateSample> states = {
      {1, ns(1000000000), 0.0, 0.0, ns(1005000000)},  // 5 ms
      {2, ns(1000000000), 0.0, 0.0, ns(1009000000)},  // 9 ms
      {1, ns(900000000), 0.0, 0.0, ns(901000000)},    // before the mission: ignored
      {3, ns(1100000000), 0.0, 0.0, std::nullopt}};   // receive time unknown: ignored
  const Distribution d = stateLatency(states, ns(1000000000));
  EXPECT_EQ(d.samples, 2u);
  EXPECT_NEAR(d.p50, 0.007, 1e-12);
  EXPECT_NEAR(d.max, 0.009, 1e-12);
}

}  // namespace
}  // namespace hrvo::lab
