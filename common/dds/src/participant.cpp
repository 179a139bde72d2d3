// SPDX-License-Identifier: Apache-2.0
#include "hrvo/dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/rtps/participant/ParticipantDiscoveryInfo.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "hrvo/base/check.h"
#include "hrvo/dds/error.h"
#include "hrvo/dds/shared_memory.h"
#include "hrvo/sys/free_space.h"
#include "participant_impl.h"

namespace hrvo::dds {
namespace detail {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

/// Loads each profiles file once per process: Fast DDS keeps profiles in a process-wide registry
/// and reports every profile of a second load as an error. Known by content, not path: the
/// launcher reads the lab's file, then the copy it gives the services (identical profiles).
void loadProfilesOnce(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::error_code error;
  const std::filesystem::path canonical = std::filesystem::canonical(file, error);
  std::ifstream in(canonical, std::ios::binary);
  if (error || !in) {
    throw DdsError(file.string() + ": cannot open the QoS profiles file: " +
                   (error ? error.message() : std::string("cannot read it")));
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::lock_guard lock(mutex);
  if (loaded.contains(text.str())) {
    return;
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(canonical.string()) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError(file.string() +
                   ": not a valid Fast DDS profiles file (see the Fast DDS log above)");
  }
  loaded.insert(text.str());
}

std::string fileUri(const std::filesystem::path& file) {
  std::string uri = "file://";
  uri += std::filesystem::absolute(file).lexically_normal().string();
  return uri;
}

/// The dds.sec.* properties of Fast DDS's built-in plugins, after checking that every file
/// exists (Fast DDS itself reports a missing or mismatched file only as "initialization error").
void addSecurityProperties(const SecurityConfig& security, fdds::DomainParticipantQos& qos) {
  const SecurityFiles files = securityFiles(security);
  for (const std::filesystem::path* file :
       {&files.identity_ca, &files.identity_certificate, &files.private_key, &files.governance,
        &files.permissions}) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(*file, error)) {
      std::string message = "security: identity '";
      message += security.identity;
      message += "': missing ";
      message += file->string();
      message += " (create it with deploy/security/hrvo-security)";
      throw DdsError(message);
    }
  }
  auto& properties = qos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back(auth + "identity_ca", fileUri(files.identity_ca));
  properties.emplace_back(auth + "identity_certificate", fileUri(files.identity_certificate));
  properties.emplace_back(auth + "private_key", fileUri(files.private_key));
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back(access + "permissions_ca", fileUri(files.permissions_ca));
  properties.emplace_back(access + "governance", fileUri(files.governance));
  properties.emplace_back(access + "permissions", fileUri(files.permissions));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

/// The participant QoS of config.profile (never a copy of PARTICIPANT_QOS_DEFAULT, which would
/// silently ignore the XML), with its name.
fdds::DomainParticipantQos profileQos(const ParticipantConfig& config) {
  loadProfilesOnce(config.profiles_file);
  fdds::DomainParticipantQos qos;
  if (fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
          config.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(config.profiles_file.string() + ": no participant profile '" + config.profile +
                   "'");
  }
  return qos;
}

/// Sizes the SHM transport of `qos` for config.largest_sample_bytes; returns the segment, or
/// nothing without shared memory. The profile's descriptor is shared by every participant of the
/// process made from it: a resized one is a copy.
std::optional<std::uint64_t> sizeSharedMemory(fdds::DomainParticipantQos& qos,
                                              const ParticipantConfig& config) {
  using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
  if (qos.transport().use_builtin_transports) {
    return shmSegmentBytes(kFastDdsDefaultSegmentBytes, 0);  // builtin: default size, not ours
  }
  for (auto& transport : qos.transport().user_transports) {
    const auto shm = std::dynamic_pointer_cast<SharedMemTransportDescriptor>(transport);
    if (!shm) continue;
    const std::uint64_t segment = shmSegmentBytes(shm->segment_size(), config.largest_sample_bytes);
    if (segment != shm->segment_size()) {
      auto sized = std::make_shared<SharedMemTransportDescriptor>(*shm);
      sized->segment_size(static_cast<std::uint32_t>(segment));
      transport = sized;
    }
    return segment;
  }
  return std::nullopt;
}

/// While Fast DDS creates a participant it touches its whole segment: should /dev/shm fill up
/// between the check and then (another process starting), one line and exit 1, not a silent
/// SIGBUS. Only around creation, where a SIGBUS can only mean that.
class SigbusGuard {
 public:
  SigbusGuard() {
    static constexpr char kLine[] =
        "DDS: /dev/shm ran out while creating the participant's shared-memory segment (SIGBUS): "
        "give it more room (podman/docker run --shm-size=256m) or run over UDP only "
        "(HRVO_DDS_PROFILE=hrvo_udp_only)\n";
    struct sigaction action {};
    action.sa_handler = [](int) {
      // NOLINTNEXTLINE(readability-implicit-bool-conversion): (void)! drops a warn_unused_result.
      (void)!::write(STDERR_FILENO, kLine, sizeof kLine - 1);
      ::_exit(1);
    };
    ::sigemptyset(&action.sa_mask);
    ::sigaction(SIGBUS, &action, &previous_);
  }
  ~SigbusGuard() { ::sigaction(SIGBUS, &previous_, nullptr); }
  SigbusGuard(const SigbusGuard&) = delete;
  SigbusGuard& operator=(const SigbusGuard&) = delete;

 private:
  struct sigaction previous_ {};
};

}  // namespace

ParticipantImpl::ParticipantImpl(ParticipantConfig config, std::string_view name)
    : config_(std::move(config)) {
  if (config_.domain_id < 0 || config_.domain_id > kMaxDomainId) {
    throw DdsConfigError("domain id must be in [0, 232] (got '" +
                         std::to_string(config_.domain_id) + "')");
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = profileQos(config_);
  if (const auto segment = sizeSharedMemory(qos, config_)) {
    const std::uint64_t needed = shmParticipantBytes(*segment);
    const auto free = sys::freeBytes(kShmDir);
    if (const auto shortage = free ? shmShortage(needed, *free, "this participant") : std::nullopt) {
      throw DdsError(*shortage);
    }
  }
  if (!name.empty()) {
    qos.name(std::string(name));
  }
  if (config_.security.enabled) {
    addSecurityProperties(config_.security, qos);
  }
  {
    static std::mutex creating;  // one SIGBUS handler at a time
    const std::lock_guard lock(creating);
    const SigbusGuard guard;
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(config_.domain_id),
                                               qos, &discovery_, fdds::StatusMask::none());
  }
  if (participant_ == nullptr) {
    std::string message = "cannot create the DDS participant (";
    message += describe();
    message += ")";
    if (config_.security.enabled) {
      message +=
          ": are the certificate, the permissions and the governance signed by the CA of the same "
          "directory, and still valid?";
    }
    throw DdsError(message);
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the publisher or subscriber (" + describe() + ")");
  }
}

namespace {

// The publisher or subscriber of a partition set, made on first use with `qos` plus the
// partitions by `create`; `what` names it in the error.
template <typename Entity, typename Qos, typename Create>
Entity* entityOfPartitions(std::map<std::vector<std::string>, Entity*>& made,
                           const std::vector<std::string>& partitions, Qos qos, Create create,
                           const char* what, const std::string& participant) {
  Entity*& entity = made[partitions];
  if (entity == nullptr) {
    for (const std::string& partition : partitions) qos.partition().push_back(partition.c_str());
    entity = create(qos);
    if (entity == nullptr) {
      made.erase(partitions);
      throw DdsError(std::string("cannot create a ") + what + " for partition " +
                     partitions.front() + " (" + participant + ")");
    }
  }
  return entity;
}

}  // namespace

fdds::Publisher* ParticipantImpl::publisher(const std::vector<std::string>& partitions) {
  if (partitions.empty()) return publisher_;
  const std::lock_guard lock(mutex_);
  return entityOfPartitions(
      partitioned_publishers_, partitions, fdds::PUBLISHER_QOS_DEFAULT,
      [&](const fdds::PublisherQos& qos) { return participant_->create_publisher(qos); },
      "publisher", describe());
}

fdds::Subscriber* ParticipantImpl::subscriber(const std::vector<std::string>& partitions) {
  if (partitions.empty()) return subscriber_;
  const std::lock_guard lock(mutex_);
  return entityOfPartitions(
      partitioned_subscribers_, partitions, fdds::SUBSCRIBER_QOS_DEFAULT,
      [&](const fdds::SubscriberQos& qos) { return participant_->create_subscriber(qos); },
      "subscriber", describe());
}

void ParticipantImpl::DiscoveryListener::on_participant_discovery(
    fdds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  std::ostringstream guid;
  guid << info.info.m_guid.guidPrefix;
  const std::lock_guard lock(mutex_);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
    case Status::CHANGED_QOS_PARTICIPANT:
      names_[guid.str()] = info.info.m_participantName.to_string();
      break;
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT:
      names_.erase(guid.str());
      break;
  }
}

std::vector<std::string> ParticipantImpl::DiscoveryListener::names() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> names;
  for (const auto& [guid, name] : names_) names.push_back(name);
  return names;
}

std::vector<std::string> ParticipantImpl::remoteParticipants() const { return discovery_.names(); }

ParticipantImpl::~ParticipantImpl() {
  {
    const std::lock_guard lock(mutex_);
    HRVO_CHECK(topics_.empty(), "a Writer or Reader outlives its Participant");
  }
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* ParticipantImpl::acquireTopic(const std::string& name, const fdds::TypeSupport& type) {
  const std::lock_guard lock(mutex_);
  const std::string& type_name = type.get_type_name();
  auto found = topics_.find(name);
  if (found != topics_.end()) {
    if (found->second.topic->get_type_name() != type_name) {
      throw DdsError("topic '" + name + "' already has type '" +
                     found->second.topic->get_type_name() + "', not '" + type_name + "'");
    }
    ++found->second.users;
    return found->second.topic;
  }
  if (!registered_types_.contains(type_name)) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("cannot register type '" + type_name + "' (" + describe() + ")");
    }
    registered_types_.insert(type_name);
  }
  fdds::Topic* topic = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("cannot create topic '" + name + "' (" + describe() + ")");
  }
  topics_.emplace(name, TopicEntry{topic, 1});
  return topic;
}

void ParticipantImpl::releaseTopic(fdds::Topic* topic) {
  const std::lock_guard lock(mutex_);
  auto found = topics_.find(topic->get_name());
  HRVO_CHECK(found != topics_.end() && found->second.topic == topic,
                 "release of an unknown topic");
  if (--found->second.users == 0) {
    participant_->delete_topic(topic);
    topics_.erase(found);
  }
}

fdds::ContentFilteredTopic* ParticipantImpl::createIdFilteredTopic(
    fdds::Topic* topic, const std::vector<std::int32_t>& ids, bool except) {
  const std::lock_guard lock(mutex_);
  if (!id_filters_registered_) {
    if (participant_->register_content_filter_factory(kIdFilterClass, &id_filters_) !=
        ReturnCode_t::RETCODE_OK) {
      throw DdsError("cannot register the id filter (" + describe() + ")");
    }
    id_filters_registered_ = true;
  }
  const std::string name =
      topic->get_name() + "/only_ids/" + std::to_string(++filtered_topics_made_);
  const std::string expression = idFilterExpression(ids, except);
  fdds::ContentFilteredTopic* filtered =
      participant_->create_contentfilteredtopic(name, topic, expression, {}, kIdFilterClass);
  if (filtered == nullptr) {
    throw DdsError("cannot filter " + topic->get_name() + " by ids '" + expression + "' (" +
                   describe() + ")");
  }
  return filtered;
}

void ParticipantImpl::deleteFilteredTopic(fdds::ContentFilteredTopic* filtered) {
  const std::lock_guard lock(mutex_);
  participant_->delete_contentfilteredtopic(filtered);
}

std::string ParticipantImpl::describe() const {
  std::string text = "domain " + std::to_string(config_.domain_id) + ", profile '" +
                     config_.profile + "' of " + config_.profiles_file.string();
  if (config_.security.enabled) {
    text += ", identity '";
    text += config_.security.identity;
    text += "' of ";
    text += config_.security.dir.string();
  }
  return text;
}

std::string qosPolicyName(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case fdds::LATENCYBUDGET_QOS_POLICY_ID:
      return "LATENCY_BUDGET";
    case fdds::OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case fdds::LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case fdds::RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case fdds::PRESENTATION_QOS_POLICY_ID:
      return "PRESENTATION";
    case fdds::PARTITION_QOS_POLICY_ID:
      return "PARTITION";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case fdds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY_ENFORCEMENT";
    case fdds::DISABLEPOSITIVEACKS_QOS_POLICY_ID:
      return "DISABLE_POSITIVE_ACKS";
    default:
      return "policy " + std::to_string(static_cast<unsigned>(id));
  }
}

}  // namespace detail

Participant::Participant(const ParticipantConfig& config, std::string_view name)
    : impl_(std::make_unique<detail::ParticipantImpl>(config, name)) {}

Participant::~Participant() = default;

int Participant::domainId() const { return impl_->config().domain_id; }

const std::string& Participant::profile() const { return impl_->config().profile; }

const std::filesystem::path& Participant::profilesFile() const {
  return impl_->config().profiles_file;
}

bool Participant::secure() const { return impl_->config().security.enabled; }

std::optional<std::uint64_t> sharedMemoryBytes(const ParticipantConfig& config) {
  eprosima::fastdds::dds::DomainParticipantQos qos = detail::profileQos(config);
  const auto segment = detail::sizeSharedMemory(qos, config);
  if (!segment) return std::nullopt;
  return shmParticipantBytes(*segment);
}

std::vector<std::string> Participant::remoteParticipants() const {
  return impl_->remoteParticipants();
}

}  // namespace hrvo::dds
