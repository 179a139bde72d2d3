// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "hrvo/dds/participant_config.h"
#include "id_filter.h"

namespace hrvo::dds::detail {

/// The Fast DDS side of a Participant: the participant, one publisher, one subscriber, and the
/// topics shared by all endpoints of the same name.
class ParticipantImpl {
 public:
  /// @throws DdsError
  ParticipantImpl(ParticipantConfig config, std::string_view name);
  ~ParticipantImpl();
  ParticipantImpl(const ParticipantImpl&) = delete;
  ParticipantImpl& operator=(const ParticipantImpl&) = delete;

  /// The topic of that name, created on first use (and the type registered); counted.
  /// @throws DdsError if the name is taken by another type or Fast DDS refuses.
  eprosima::fastdds::dds::Topic* acquireTopic(const std::string& name,
                                              const eprosima::fastdds::dds::TypeSupport& type);
  /// One use less; the topic is deleted with its last user.
  void releaseTopic(eprosima::fastdds::dds::Topic* topic);
  /// A view of `topic` for one reader that keeps only the samples of `ids`, or with `except`
  /// all but those (id_filter.h). @throws DdsError if Fast DDS refuses.
  eprosima::fastdds::dds::ContentFilteredTopic* createIdFilteredTopic(
      eprosima::fastdds::dds::Topic* topic, const std::vector<std::int32_t>& ids, bool except);
  /// Deletes a view made by createIdFilteredTopic, after its reader.
  void deleteFilteredTopic(eprosima::fastdds::dds::ContentFilteredTopic* filtered);

  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  /// The publisher (subscriber) of exactly these partitions, created on first use; the default
  /// one for none. Fast DDS takes the partition of an endpoint from its publisher (subscriber).
  /// @throws DdsError
  eprosima::fastdds::dds::Publisher* publisher(const std::vector<std::string>& partitions);
  eprosima::fastdds::dds::Subscriber* subscriber(const std::vector<std::string>& partitions);
  const ParticipantConfig& config() const { return config_; }

  /// "domain 3, profile 'hrvo_default' of <file>": context for error messages.
  std::string describe() const;

  /// Names of the other participants discovered on the domain and not gone since.
  std::vector<std::string> remoteParticipants() const;

 private:
  // Keeps the names of the discovered participants (Fast DDS calls it from its own threads).
  class DiscoveryListener : public eprosima::fastdds::dds::DomainParticipantListener {
   public:
    void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                  eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
    std::vector<std::string> names() const;

   private:
    mutable std::mutex mutex_;
    std::map<std::string, std::string> names_;  // by GUID prefix
  };

  struct TopicEntry {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    int users = 0;
  };

  ParticipantConfig config_;
  DiscoveryListener discovery_;  // before participant_: outlives it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, TopicEntry> topics_;
  std::map<std::vector<std::string>, eprosima::fastdds::dds::Publisher*> partitioned_publishers_;
  std::map<std::vector<std::string>, eprosima::fastdds::dds::Subscriber*> partitioned_subscribers_;
  std::set<std::string> registered_types_;
  IdFilterFactory id_filters_;  // registered on first use; outlives the participant's readers
  bool id_filters_registered_ = false;
  int filtered_topics_made_ = 0;  // their names must be unique in the participant
};

/// Name of a QoS policy as DDS tools print it, e.g. "DURABILITY".
std::string qosPolicyName(eprosima::fastdds::dds::QosPolicyId_t id);

}  // namespace hrvo::dds::detail
