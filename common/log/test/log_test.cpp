// SPDX-License-Identifier: Apache-2.0
#include "hrvo/log/log.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hrvo::log {
namespace {

using namespace std::chrono_literals;

/// A logger on a string with clocks the test moves: the wall clock starts at
/// 2025-03-01T12:00:00.250Z (1740830400 s after the epoch, plus 250 ms).
struct LogUnderTest {
  std::ostringstream out;
  std::chrono::system_clock::time_point wall{std::chrono::seconds(1740830400) + 250ms};
  std::chrono::steady_clock::time_point steady{std::chrono::hours(1)};
  Logger logger;

  explicit LogUnderTest(Level level = Level::kInfo)
      : logger("hrvo-test", level, &out,
               Clocks{[this] { return wall; }, [this] { return steady; }}) {}

  void advance(std::chrono::milliseconds by) {
    wall += by;
    steady += by;
  }

  /// The lines written since the last call.
  std::string take() {
    std::string text = out.str();
    out.str("");
    return text;
  }
};

TEST(Log, ALineIsTimeServiceLevelAndMessage) {
  LogUnderTest log;
  log.logger.log(Level::kWarn, "robot 2: link lost");
  EXPECT_EQ(log.take(), "2025-03-01T12:00:00.250Z hrvo-test [warn] robot 2: link lost\n");
  log.advance(1001ms);
  log.logger.log(Level::kInfo, "up");
  log.logger.log(Level::kError, "down");
  EXPECT_EQ(log.take(),
            "2025-03-01T12:00:01.251Z hrvo-test [info] up\n"
            "2025-03-01T12:00:01.251Z hrvo-test [error] down\n");
}

TEST(Log, AMessageWithLineBreaksStaysOneLine) {
  LogUnderTest log;
  log.logger.log(Level::kError, "first\nsecond\r\nthird");
  EXPECT_EQ(log.take(), "2025-03-01T12:00:00.250Z hrvo-test [error] first second  third\n");
}

TEST(Log, EventsBelowTheLevelAreDropped) {
  LogUnderTest log(Level::kWarn);
  log.logger.log(Level::kTrace, "t");
  log.logger.log(Level::kDebug, "d");
  log.logger.log(Level::kInfo, "i");
  log.logger.log(Level::kWarn, "w");
  log.logger.log(Level::kError, "e");
  EXPECT_EQ(log.take(),
            "2025-03-01T12:00:00.250Z hrvo-test [warn] w\n"
            "2025-03-01T12:00:00.250Z hrvo-test [error] e\n");
  EXPECT_FALSE(log.logger.enabled(Level::kInfo));
  EXPECT_TRUE(log.logger.enabled(Level::kError));

  log.logger.setLevel(Level::kTrace);
  EXPECT_EQ(log.logger.level(), Level::kTrace);
  log.logger.log(Level::kTrace, "t");
  EXPECT_EQ(log.take(), "2025-03-01T12:00:00.250Z hrvo-test [trace] t\n");

  log.logger.setLevel(Level::kOff);
  log.logger.log(Level::kError, "e");
  EXPECT_FALSE(log.logger.enabled(Level::kError));
  EXPECT_FALSE(log.logger.enabled(Level::kOff));  // off is a level to set, not one to log at
  log.logger.log(Level::kOff, "never");
  EXPECT_EQ(log.take(), "");
}

TEST(Log, LevelsByName) {
  for (const std::string_view name : kLevelNames) {
    ASSERT_TRUE(parseLevel(name)) << name;
    EXPECT_EQ(levelName(*parseLevel(name)), name);
  }
  EXPECT_EQ(parseLevel("warn"), Level::kWarn);
  EXPECT_EQ(parseLevel("warning"), std::nullopt);
  EXPECT_EQ(parseLevel("INFO"), std::nullopt);
  EXPECT_EQ(parseLevel(""), std::nullopt);
}

TEST(Log, RepeatsOfAKeyGoOutOncePerPeriodAndSayHowManyWereHeldBack) {
  LogUnderTest log;
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "dropped 1");
  log.advance(50ms);
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "dropped 2");
  log.advance(100ms);
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "dropped 3");
  EXPECT_EQ(log.take(), "2025-03-01T12:00:00.250Z hrvo-test [warn] dropped 1\n");
  log.advance(50ms);  // 200 ms after the first that went out
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "dropped 4");
  EXPECT_EQ(log.take(),
            "2025-03-01T12:00:00.450Z hrvo-test [warn] dropped 4 (2 more suppressed)\n");
  log.advance(200ms);
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "dropped 5");
  EXPECT_EQ(log.take(), "2025-03-01T12:00:00.650Z hrvo-test [warn] dropped 5\n");
}

TEST(Log, KeysAreLimitedEachOnItsOwn) {
  LogUnderTest log;
  log.logger.logLimited(Level::kWarn, "robot 1", 1s, "robot 1 unseen");
  log.logger.logLimited(Level::kWarn, "robot 2", 1s, "robot 2 unseen");
  log.logger.logLimited(Level::kWarn, "robot 1", 1s, "robot 1 unseen");
  log.logger.log(Level::kWarn, "not limited");
  log.logger.log(Level::kWarn, "not limited");
  EXPECT_EQ(log.take(),
            "2025-03-01T12:00:00.250Z hrvo-test [warn] robot 1 unseen\n"
            "2025-03-01T12:00:00.250Z hrvo-test [warn] robot 2 unseen\n"
            "2025-03-01T12:00:00.250Z hrvo-test [warn] not limited\n"
            "2025-03-01T12:00:00.250Z hrvo-test [warn] not limited\n");
}

TEST(Log, EventsBelowTheLevelAreNotCountedAsSuppressed) {
  LogUnderTest log(Level::kError);
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "hidden by the level");
  log.logger.setLevel(Level::kInfo);
  log.logger.logLimited(Level::kWarn, "drop", 200ms, "first seen");
  EXPECT_EQ(log.take(), "2025-03-01T12:00:00.250Z hrvo-test [warn] first seen\n");
}

TEST(Log, TheProcessLoggerTakesTheServiceAndLevel) {
  configure("hrvo-test", Level::kError);
  EXPECT_EQ(processLogger().level(), Level::kError);
  EXPECT_FALSE(processLogger().enabled(Level::kWarn));
  configure("hrvo", Level::kInfo);
  EXPECT_EQ(processLogger().level(), Level::kInfo);
}

}  // namespace
}  // namespace hrvo::log
