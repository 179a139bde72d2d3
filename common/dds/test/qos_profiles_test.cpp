// SPDX-License-Identifier: Apache-2.0
// Reads config/dds/hrvo_qos.xml back through Fast DDS: a misspelt XML element is only logged by
// Fast DDS, so the values that matter are asserted here.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>
#include <hrvo_msgs/msg/CameraFrame.h>
#include <hrvo_msgs/msg/EmergencyStop.h>
#include <hrvo_msgs/msg/Goal.h>
#include <hrvo_msgs/msg/Health.h>
#include <hrvo_msgs/msg/RobotState.h>
#include <hrvo_msgs/msg/RobotTelemetry.h>
#include <hrvo_msgs/msg/WheelCommand.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <memory>
#include <string>

#include "hrvo/dds/topics.h"

namespace hrvo::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::types::ReturnCode_t;
using Duration = eprosima::fastrtps::Duration_t;

constexpr int kQosTestDomain = 231;
const Duration k200ms(0, 200'000'000);
const Duration k500ms(0, 500'000'000);

class DdsQosProfiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    ASSERT_EQ(factory->load_XML_profiles_file(HRVO_DDS_QOS_FILE), ReturnCode_t::RETCODE_OK);
    participant_ = factory->create_participant_with_profile(
        kQosTestDomain, std::string(kDefaultParticipantProfile));
    ASSERT_NE(participant_, nullptr);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  static void TearDownTestSuite() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  static fdds::DomainParticipantQos participantQos(std::string_view profile) {
    fdds::DomainParticipantQos qos;
    EXPECT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                  std::string(profile), qos),
              ReturnCode_t::RETCODE_OK)
        << profile;
    return qos;
  }
  template <typename T>
  static fdds::DataWriterQos writerQos() {
    fdds::DataWriterQos qos;
    EXPECT_EQ(publisher_->get_datawriter_qos_from_profile(
                  std::string(TopicTraits<T>::kWriterProfile), qos),
              ReturnCode_t::RETCODE_OK);
    return qos;
  }
  template <typename T>
  static fdds::DataReaderQos readerQos() {
    fdds::DataReaderQos qos;
    EXPECT_EQ(subscriber_->get_datareader_qos_from_profile(
                  std::string(TopicTraits<T>::kReaderProfile), qos),
              ReturnCode_t::RETCODE_OK);
    return qos;
  }

  /// The rules of DDS request/offer matching that the profiles must satisfy.
  template <typename T>
  static void expectCompatible() {
    const fdds::DataWriterQos w = writerQos<T>();
    const fdds::DataReaderQos r = readerQos<T>();
    SCOPED_TRACE(std::string(TopicTraits<T>::kTopic));
    EXPECT_GE(w.reliability().kind, r.reliability().kind);
    EXPECT_GE(w.durability().kind, r.durability().kind);
    EXPECT_LE(w.deadline().period, r.deadline().period);
    EXPECT_GE(w.liveliness().kind, r.liveliness().kind);
    EXPECT_LE(w.liveliness().lease_duration, r.liveliness().lease_duration);
    EXPECT_EQ(w.ownership().kind, r.ownership().kind);
    // Keep-last 1 per instance on both sides; PREALLOCATED_WITH_REALLOC for unbounded types.
    EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(w.history().depth, 1);
    EXPECT_EQ(r.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(r.history().depth, 1);
    EXPECT_EQ(w.endpoint().history_memory_policy,
              eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);
    EXPECT_EQ(r.endpoint().history_memory_policy,
              eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);
    EXPECT_EQ(w.data_sharing().kind(), fdds::OFF);
    EXPECT_EQ(r.data_sharing().kind(), fdds::OFF);
  }

  static fdds::DomainParticipant* participant_;
  static fdds::Publisher* publisher_;
  static fdds::Subscriber* subscriber_;
};

fdds::DomainParticipant* DdsQosProfiles::participant_ = nullptr;
fdds::Publisher* DdsQosProfiles::publisher_ = nullptr;
fdds::Subscriber* DdsQosProfiles::subscriber_ = nullptr;

TEST_F(DdsQosProfiles, EveryTopicOffersWhatItsReadersRequest) {
  expectCompatible<hrvo_msgs::msg::RobotState>();
  expectCompatible<hrvo_msgs::msg::WheelCommand>();
  expectCompatible<hrvo_msgs::msg::Goal>();
  expectCompatible<hrvo_msgs::msg::CameraFrame>();
  expectCompatible<hrvo_msgs::msg::RobotTelemetry>();
  expectCompatible<hrvo_msgs::msg::Health>();
  expectCompatible<hrvo_msgs::msg::EmergencyStop>();
}

TEST_F(DdsQosProfiles, RobotStateIsReliableWithDeadline) {
  const auto w = writerQos<hrvo_msgs::msg::RobotState>();
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.deadline().period, k200ms);
  EXPECT_EQ(readerQos<hrvo_msgs::msg::RobotState>().deadline().period, k200ms);
}

TEST_F(DdsQosProfiles, WheelCommandIsExclusiveWithDeadlineAndManualLiveliness) {
  const auto w = writerQos<hrvo_msgs::msg::WheelCommand>();
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.ownership().kind, fdds::EXCLUSIVE_OWNERSHIP_QOS);
  EXPECT_EQ(w.ownership_strength().value, 10u);
  EXPECT_EQ(w.deadline().period, k200ms);
  EXPECT_EQ(w.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(w.liveliness().lease_duration, k500ms);
  const auto r = readerQos<hrvo_msgs::msg::WheelCommand>();
  EXPECT_EQ(r.ownership().kind, fdds::EXCLUSIVE_OWNERSHIP_QOS);
  EXPECT_EQ(r.deadline().period, k200ms);
}

TEST_F(DdsQosProfiles, GoalAndEmergencyStopReachLateJoiners) {
  for (const auto& w :
       {writerQos<hrvo_msgs::msg::Goal>(), writerQos<hrvo_msgs::msg::EmergencyStop>()}) {
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(w.reliable_writer_qos().times.heartbeatPeriod, k200ms);
  }
  for (const auto& r :
       {readerQos<hrvo_msgs::msg::Goal>(), readerQos<hrvo_msgs::msg::EmergencyStop>()}) {
    EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  }
}

TEST_F(DdsQosProfiles, DefaultParticipantHasLargeDataTransportsAndFastAnnouncements) {
  const auto qos = participantQos(kDefaultParticipantProfile);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  const auto shm = std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(
      qos.transport().user_transports[0]);
  ASSERT_NE(shm, nullptr);
  EXPECT_EQ(shm->segment_size(), 512u * 1024);  // small writers; frame writers get more
  const auto udp =
      std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(qos.transport().user_transports[1]);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->sendBufferSize, 4u * 1024 * 1024);
  EXPECT_EQ(udp->receiveBufferSize, 4u * 1024 * 1024);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod, k500ms);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol,
            eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE);
}

TEST_F(DdsQosProfiles, DiscoveryClientPointsAtOneServer) {
  const auto qos = participantQos(kDiscoveryClientParticipantProfile);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 1u);
}

TEST_F(DdsQosProfiles, UnicastPeersHasPeersAndNoMulticast) {
  const auto qos = participantQos(kUnicastPeersParticipantProfile);
  EXPECT_FALSE(qos.wire_protocol().builtin.initialPeersList.empty());
  EXPECT_FALSE(qos.wire_protocol().builtin.metatrafficUnicastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
}

TEST_F(DdsQosProfiles, SingleTransportProfilesHaveOneTransport) {
  const auto shm = participantQos(kShmOnlyParticipantProfile);
  ASSERT_EQ(shm.transport().user_transports.size(), 1u);
  EXPECT_NE(std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(
                shm.transport().user_transports[0]),
            nullptr);
  const auto udp = participantQos(kUdpOnlyParticipantProfile);
  ASSERT_EQ(udp.transport().user_transports.size(), 1u);
  EXPECT_NE(
      std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(udp.transport().user_transports[0]),
      nullptr);
  EXPECT_FALSE(udp.transport().use_builtin_transports);
}

}  // namespace
}  // namespace hrvo::dds
