// SPDX-License-Identifier: Apache-2.0
#include "hrvo/lab/trace_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace hrvo::lab {
namespace {

constexpr const char* kHeader = "t,id,x,y,theta,vx,vy\n";

std::vector<TraceRow> parse(const std::string& text) {
  std::istringstream in(text);
  return parseTraceCsv(in, "run/trace.csv");
}

// The message of the TraceCsvError that parsing `text` throws; "" when it parses.
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const TraceCsvError& error) {
    return error.what();
  }
  return "";
}

TEST(TraceCsv, ReadsRowsInFileOrder) {
  const std::vector<TraceRow> rows =
      parse(std::string(kHeader) + "0.0000,1,0.5,-1.25,3.14159,0.2,-0.1\n0.0667,2,1e-3,2,0,0,0\n");
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0].t, 0.0);
  EXPECT_EQ(rows[0].id, 1);
  EXPECT_EQ(rows[0].x, 0.5);
  EXPECT_EQ(rows[0].y, -1.25);
  EXPECT_EQ(rows[0].theta, 3.14159);
  EXPECT_EQ(rows[0].vx, 0.2);
  EXPECT_EQ(rows[0].vy, -0.1);
  EXPECT_EQ(rows[1].t, 0.0667);
  EXPECT_EQ(rows[1].id, 2);
  EXPECT_EQ(rows[1].x, 1e-3);
}

TEST(TraceCsv, AcceptsCarriageReturnsAndAHeaderAlone) {
  EXPECT_EQ(parse("t,id,x,y,theta,vx,vy\r\n1,3,0,0,0,0,0\r\n").size(), 1U);
  EXPECT_TRUE(parse(kHeader).empty());
}

TEST(TraceCsv, BadValuesNameOriginLineColumnAndValue) {
  const std::string good = "0,1,0,0,0,0,0\n";
  EXPECT_EQ(errorOf(kHeader + good + "0.1,1,abc,0,0,0,0\n"),
            "run/trace.csv: line 3: x: not a number (got 'abc')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,nan,0,0,0\n")),
            "run/trace.csv: line 2: y: must be finite (got 'nan')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,0,-inf,0,0\n")),
            "run/trace.csv: line 2: theta: must be finite (got '-inf')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,0,0,1e999,0\n")),
            "run/trace.csv: line 2: vx: must be finite (got '1e999')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,0,0,0,\n")),
            "run/trace.csv: line 2: vy: not a number (got '')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1.5,0,0,0,0,0\n")),
            "run/trace.csv: line 2: id: not an integer (got '1.5')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,99999999999,0,0,0,0,0\n")),
            "run/trace.csv: line 2: id: not an integer (got '99999999999')");
  EXPECT_EQ(errorOf(kHeader + std::string("-0.1,1,0,0,0,0,0\n")),
            "run/trace.csv: line 2: t: must be >= 0 (got '-0.1')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1, 2,0,0,0,0\n")),
            "run/trace.csv: line 2: x: not a number (got ' 2')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,2m,0,0,0,0\n")),
            "run/trace.csv: line 2: x: not a number (got '2m')");
}

TEST(TraceCsv, LongValuesAreCutInTheMessage) {
  const std::string junk(100, 'z');
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,") + junk + ",0,0,0,0\n"),
            "run/trace.csv: line 2: x: not a number (got '" + std::string(40, 'z') + "...')");
}

TEST(TraceCsv, WrongHeaderOrColumnCountIsAnError) {
  EXPECT_EQ(errorOf(""), "run/trace.csv: empty input, expected header 't,id,x,y,theta,vx,vy'");
  EXPECT_EQ(errorOf("t,id,x,y\n0,1,0,0\n"),
            "run/trace.csv: line 1: expected header 't,id,x,y,theta,vx,vy' (got 't,id,x,y')");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,0,0,0\n")),
            "run/trace.csv: line 2: expected 7 columns (got 6)");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,0,0,0,0,0\n")),
            "run/trace.csv: line 2: expected 7 columns (got 8)");
  EXPECT_EQ(errorOf(kHeader + std::string("0,1,0,0,0,0,0\n\n0,1,0,0,0,0,0\n")),
            "run/trace.csv: line 3: expected 7 columns (got 1)");
}

TEST(TraceCsv, GarbageGivesRowsOrATraceCsvErrorNeverACrash) {
  std::mt19937 random(20090101);  // fixed seed
  const auto pick = [&](int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(random);
  };
  // Mostly 6 to 8 fields of number-like characters, so that the number parsing is reached.
  const std::string characters = "0123456789.-+eEnaif \x01\xff\r";
  std::size_t parsed = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = kHeader;
    for (int line = pick(0, 4); line > 0; --line) {
      for (int field = pick(6, 8); field > 0; --field) {
        for (int c = pick(0, 5); c > 0; --c) {
          text += characters[pick(0, static_cast<int>(characters.size()) - 1)];
        }
        if (field > 1) text += ',';
      }
      text += '\n';
    }
    std::istringstream in(text);
    try {
      for (const TraceRow& row : parseTraceCsv(in, "fuzz")) {
        EXPECT_TRUE(std::isfinite(row.x) && std::isfinite(row.vy) && row.t >= 0.0);
      }
      ++parsed;
    } catch (const TraceCsvError& error) {
      EXPECT_EQ(std::string(error.what()).rfind("fuzz: line ", 0), 0U) << error.what();
    }
  }
  EXPECT_GT(parsed, 0U);  // the texts without lines at least
}

}  // namespace
}  // namespace hrvo::lab
