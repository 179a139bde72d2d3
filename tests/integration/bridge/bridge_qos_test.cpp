// SPDX-License-Identifier: Apache-2.0
// hrvo-bridge and remote endpoints whose QoS does not match its own (issue 19): DDS drops such
// a pair without a sample or an error, so the bridge must say which topic and which policy, on
// its Health, once per remote endpoint. What a foreign endpoint must offer: idl/README.md.

#include "bridge_test_support.h"

namespace hrvo::bridge::test {
namespace {

using BridgeQos = BridgeFixture;

// A tool that writes WheelCommand with SHARED ownership and AUTOMATIC liveliness (here: the
// RobotState writer profile) is refused by the bridge's exclusive, MANUAL_BY_TOPIC reader; a
// VOLATILE EmergencyStop writer (the telemetry writer profile) by its transient-local reader.
TEST_F(BridgeQos, RemoteWritersOfIncompatibleQosAreNamedOnHealth) {
  start(22, {{1, oi::Model::kCreate2}});  // domain 222
  waitUntilSafe(0, 1);
  LatestHealth health_log(*participant_);
  dds::Participant tool(dds::ParticipantConfig{HRVO_DDS_QOS_FILE, "hrvo_default", domain_},
                        "foreign_tool");

  dds::Writer<msg::WheelCommand> shared_commands(tool, dds::TopicTraits<msg::WheelCommand>::kTopic,
                                                 dds::TopicTraits<msg::RobotState>::kWriterProfile);
  const std::string ownership =
      "rt/hrvo/wheel_command: a remote writer does not match: incompatible QoS OWNERSHIP, "
      "LIVELINESS (what it must offer: idl/README.md)";
  const auto first =
      health_log.waitFor([&](const msg::Health& h) { return h.last_error() == ownership; }, 15s);
  ASSERT_TRUE(first) << "last Health error: "
                     << health_log.waitFor([](const msg::Health&) { return true; }, 1s)
                            .value_or(msg::Health{})
                            .last_error();
  EXPECT_EQ(shared_commands.matchedCount(), 0);

  dds::Writer<msg::EmergencyStop> volatile_stop(
      tool, dds::TopicTraits<msg::EmergencyStop>::kTopic,
      dds::TopicTraits<msg::RobotTelemetry>::kWriterProfile);
  const std::string durability =
      "rt/hrvo/emergency_stop: a remote writer does not match: incompatible QoS DURABILITY "
      "(what it must offer: idl/README.md)";
  const auto second =
      health_log.waitFor([&](const msg::Health& h) { return h.last_error() == durability; }, 15s);
  ASSERT_TRUE(second);
  EXPECT_EQ(volatile_stop.matchedCount(), 0);
  // The writers that keep the contract still match: the fixture's agent and operator.
  EXPECT_GE(commands_->matchedCount(), 1);
  EXPECT_GE(estop_->matchedCount(), 1);
}

}  // namespace
}  // namespace hrvo::bridge::test
