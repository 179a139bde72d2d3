// SPDX-License-Identifier: Apache-2.0
#include "bridge_config.h"

#include <yaml-cpp/yaml.h>

#include <limits>
#include <set>
#include <sstream>

#include "hrvo/oi/commands.h"

namespace hrvo::bridge {
namespace {

Duration seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

std::string formatSeconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

RobotConfig readRobot(const config::YamlMap& map) {
  RobotConfig robot;
  robot.id = map.integerIn("id", 0, std::numeric_limits<int>::max());
  robot.device = map.string("device");
  robot.model =
      map.oneOf("model", {"create1", "create2"}) == "create1" ? oi::Model::kCreate1 : oi::Model::kCreate2;
  robot.wheel_base = map.positive("wheel_base", nominalWheelBase(robot.model));
  if (robot.wheel_base > 1.0) map.fail("wheel_base", "must be <= 1 m");
  robot.max_wheel_speed = map.positive("max_wheel_speed", robot.max_wheel_speed);
  if (robot.max_wheel_speed > oi::kMaxWheelSpeed) {
    map.fail("max_wheel_speed", "must be <= 0.5 m/s (the Open Interface's limit)");
  }
  map.finish();
  return robot;
}

BridgeConfig readBridgeConfig(const config::YamlMap& root) {
  BridgeConfig config;
  config.dds = dds::readParticipantConfig(root.map("dds"));
  config.instance = root.string("instance", config.instance);

  LinkTiming& timing = config.timing;
  const double period = root.numberIn("command_period", 1e-3, 1.0, 1.0 / 15.0);
  timing.command_period = seconds(period);
  const double stale_after = root.numberIn("stale_after", 1e-3, 10.0, 3.0 * period);
  if (stale_after < period) {
    root.fail("stale_after", "must be >= command_period (" + formatSeconds(period) + ")");
  }
  timing.stale_after = seconds(stale_after);
  timing.link_timeout = seconds(root.numberIn("link_timeout", 0.05, 5.0, 0.2));
  timing.handshake_timeout = seconds(root.numberIn("handshake_timeout", 0.1, 30.0, 1.0));
  const double backoff_min = root.numberIn("reconnect_backoff_min", 0.01, 10.0, 0.1);
  const double backoff_max =
      root.numberIn("reconnect_backoff_max", 0.01, 60.0, std::max(2.0, backoff_min));
  if (backoff_max < backoff_min) {
    root.fail("reconnect_backoff_max",
              "must be >= reconnect_backoff_min (" + formatSeconds(backoff_min) + ")");
  }
  timing.reconnect_backoff_min = seconds(backoff_min);
  timing.reconnect_backoff_max = seconds(backoff_max);
  timing.max_command_age = seconds(root.numberIn("max_command_age", 0.0, 60.0, 1.0));
  timing.obey_timeout = seconds(root.numberIn("obey_timeout", 0.05, 5.0, 0.3));
  timing.stop_retry = seconds(root.numberIn("stop_retry", 0.01, 5.0, 0.1));

  std::set<int> ids;
  std::set<std::string> devices;
  for (const config::YamlMap& entry : root.maps("robots")) {
    RobotConfig robot = readRobot(entry);
    if (!ids.insert(robot.id).second) entry.fail("id", "duplicate robot id");
    if (!devices.insert(robot.device).second) entry.fail("device", "duplicate device");
    config.robots.push_back(std::move(robot));
  }
  root.finish();
  return config;
}

}  // namespace

BridgeConfig parseBridgeConfig(const std::string& yaml_text, const std::string& origin,
                               const std::filesystem::path& base_dir) {
  return readBridgeConfig(config::YamlMap::parse(yaml_text, origin, base_dir));
}

BridgeConfig loadBridgeConfig(const std::filesystem::path& file) {
  return readBridgeConfig(config::YamlMap::loadFile(file));
}

}  // namespace hrvo::bridge
