// SPDX-License-Identifier: Apache-2.0
// hrvo-ctl without DDS: its settings, samples as JSON lines, and the status table.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>

#include "ctl_config.h"
#include "ctl_json.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/time.h"
#include "lab_status.h"

namespace hrvo::ctl {
namespace {

namespace msg = hrvo_msgs::msg;
namespace K = msg::RobotTelemetry_Constants;
using std::chrono::milliseconds;
using std::chrono::seconds;

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a name, then what the file holds.
std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CtlConfig, TheShippedFileIsSecuredUnderTheOperatorIdentity) {
  const CtlConfig config = loadCtlConfig(HRVO_CTL_CONFIG);
  EXPECT_TRUE(config.dds.security.enabled);
  EXPECT_EQ(config.dds.security.identity, "operator");
  EXPECT_EQ(config.dds.domain_id, 0);
  EXPECT_TRUE(std::filesystem::exists(config.dds.profiles_file));
}

TEST(CtlConfig, AnUnknownKeyOrBadDomainIsNamed) {
  const auto unknown = writeTemp("ctl_unknown.yaml",
                                 "dds: {profiles_file: x.xml}\nspeed: 3\n");
  try {
    loadCtlConfig(unknown);
    FAIL() << "accepted an unknown key";
  } catch (const config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("speed"), std::string::npos) << error.what();
  }
  const auto domain = writeTemp("ctl_domain.yaml", "dds: {profiles_file: x.xml, domain_id: 300}\n");
  try {
    loadCtlConfig(domain);
    FAIL() << "accepted domain 300";
  } catch (const config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("dds.domain_id"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("300"), std::string::npos) << error.what();
  }
}

TEST(CtlJson, ASampleIsOneLineWithTheIdlsFieldNames) {
  msg::RobotState state;
  state.robot_id(3);
  state.x(1.25);
  state.y(-0.5);
  state.vx(std::numeric_limits<double>::quiet_NaN());
  state.capture_stamp(dds::toStamp(hrvo::WallTime(seconds(1700000000) + milliseconds(250))));
  const std::string line = jsonLine(toJson(state));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto parsed = nlohmann::json::parse(line);
  EXPECT_EQ(parsed["robot_id"], 3);
  EXPECT_DOUBLE_EQ(parsed["x"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(parsed["y"].get<double>(), -0.5);
  EXPECT_TRUE(parsed["vx"].is_null());  // JSON has no NaN
  EXPECT_EQ(parsed["capture_stamp"]["sec"], 1700000000);
  EXPECT_EQ(parsed["capture_stamp"]["nanosec"], 250000000u);
  EXPECT_EQ(parsed["covariance"].size(), 16u);
}

TEST(CtlJson, ACameraFrameCarriesItsSizeNotItsPixels) {
  msg::CameraFrame frame;
  frame.width(64);
  frame.height(48);
  frame.encoding("mono8");
  frame.data().assign(std::size_t{64} * 48, 7);
  const auto parsed = nlohmann::json::parse(jsonLine(toJson(frame)));
  EXPECT_EQ(parsed["data_bytes"], 64 * 48);
  EXPECT_FALSE(parsed.contains("data"));
}

TEST(CtlJson, BadUtf8InAStringDoesNotThrow) {
  msg::Health health;
  health.instance("bridge");
  health.last_error(std::string("bad \xff byte"));
  EXPECT_NO_THROW(nlohmann::json::parse(jsonLine(toJson(health))));
}

TEST(LabStatus, TheTableShowsEveryRobotAndServiceAndMarksTheSilentOnes) {
  const hrvo::WallTime now(seconds(1700000100));
  LabStatus status;
  EXPECT_TRUE(status.empty());
  msg::RobotState state;
  state.robot_id(1);
  state.x(0.5);
  state.y(1.5);
  state.vx(0.3);
  state.vy(0.4);
  state.capture_stamp(dds::toStamp(now - milliseconds(40)));
  status.add(state, now - milliseconds(30));
  msg::RobotTelemetry telemetry;
  telemetry.robot_id(2);
  telemetry.link_state(K::LINK_NOT_OBEYING);
  telemetry.oi_mode(K::OI_MODE_PASSIVE);
  telemetry.battery_charge(1500.0F);
  telemetry.battery_capacity(3000.0F);
  status.add(telemetry, now - seconds(10));  // heard long ago
  msg::Health health;
  health.instance("agent_1");
  health.service("agent");
  health.samples_received(120);
  health.dropped_stale(2);
  health.dropped_untimely(1);
  health.last_error("1 state(s) refused");
  status.add(health, now - milliseconds(500));
  EXPECT_FALSE(status.empty());

  const std::string table = formatStatus(status, now);
  EXPECT_NE(table.find("0.04 s"), std::string::npos) << table;        // robot 1's state age
  EXPECT_NE(table.find("0.500, 1.500"), std::string::npos) << table;  // its position
  EXPECT_NE(table.find("0.500 m/s"), std::string::npos) << table;     // |(0.3, 0.4)|
  EXPECT_NE(table.find("not obeying"), std::string::npos) << table;   // robot 2's link
  EXPECT_NE(table.find("passive"), std::string::npos) << table;
  EXPECT_NE(table.find("50 %"), std::string::npos) << table;          // battery
  EXPECT_NE(table.find("agent_1"), std::string::npos) << table;
  EXPECT_NE(table.find("1 state(s) refused"), std::string::npos) << table;
  // Robot 2 was heard 10 s ago: silent; robot 1 and the agent are not.
  std::istringstream lines(table);
  std::string line;
  int silent = 0;
  while (std::getline(lines, line)) {
    if (line.find("SILENT") == std::string::npos) continue;
    ++silent;
    EXPECT_EQ(line.rfind("2 ", 0), 0u) << line;
  }
  EXPECT_EQ(silent, 1) << table;
}

TEST(LabStatus, NamesOfLinkAndMode) {
  EXPECT_EQ(linkName(K::LINK_UP), "up");
  EXPECT_EQ(linkName(K::LINK_STALE), "stale");
  EXPECT_EQ(linkName(K::LINK_DOWN), "down");
  EXPECT_EQ(linkName(200), "unknown");
  EXPECT_EQ(oiModeName(K::OI_MODE_SAFE), "safe");
  EXPECT_EQ(oiModeName(K::OI_MODE_UNKNOWN), "unknown");
}

}  // namespace
}  // namespace hrvo::ctl
