// SPDX-License-Identifier: Apache-2.0
#include "endpoint_cores.h"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <utility>

#include "hrvo/base/check.h"
#include "hrvo/dds/error.h"
#include "hrvo/dds/incompatible_qos.h"
#include "hrvo/log/log.h"

namespace hrvo::dds::detail {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

WallTime toWallTime(const eprosima::fastrtps::rtps::Time_t& time) {
  return WallTime(
      std::chrono::duration_cast<WallTime::duration>(std::chrono::nanoseconds(time.to_ns())));
}

InstanceState toInstanceState(fdds::InstanceStateKind kind) {
  switch (kind) {
    case fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE:
      return InstanceState::kDisposed;
    case fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE:
      return InstanceState::kNoWriters;
    default:
      return InstanceState::kAlive;
  }
}

/// `previous`: the per-policy counts at the last event, updated here; the policies whose count
/// grew since are the ones this event is about.
IncompatibleQosStatus toIncompatible(const fdds::IncompatibleQosStatus& status,
                                     std::vector<std::uint32_t>& previous) {
  IncompatibleQosStatus out{static_cast<int>(status.total_count),
                            static_cast<int>(status.total_count_change),
                            qosPolicyName(status.last_policy_id),
                            {}};
  previous.resize(status.policies.size(), 0);
  for (std::size_t id = 0; id < status.policies.size(); ++id) {
    if (status.policies[id].count > previous[id]) {
      out.policies.push_back(qosPolicyName(status.policies[id].policy_id));
    }
    previous[id] = status.policies[id].count;
  }
  if (out.policies.empty()) out.policies.push_back(out.last_policy);
  return out;
}

void reportIncompatible(const std::string& topic, RemoteEndpointKind remote,
                        const IncompatibleQosStatus& status) {
  log::warn(incompatibleQosMessage(topic, remote, status));
}

}  // namespace

void MatchCounter::update(int current_count) {
  {
    const std::lock_guard lock(mutex_);
    count_ = current_count;
  }
  changed_.notify_all();
}

int MatchCounter::count() const {
  const std::lock_guard lock(mutex_);
  return count_;
}

bool MatchCounter::waitFor(int count, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return count_ >= count; });
}

WriterCore::WriterCore(
    ParticipantImpl& participant, const fdds::TypeSupport& type,
    // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): unknown profiles throw.
    std::string_view topic, std::string_view profile, WriterEvents events,
    const WriterOptions& options)
    : participant_(participant),
      topic_name_(topic),
      events_(std::move(events)),
      publisher_(participant.publisher(options.partitions)) {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(std::string(profile), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError(participant_.config().profiles_file.string() + ": no data writer profile '" +
                   std::string(profile) + "' (topic " + topic_name_ + ")");
  }
  if (options.ownership_strength) {
    qos.ownership_strength().value = *options.ownership_strength;
  }
  topic_ = participant_.acquireTopic(topic_name_, type);
  writer_ = publisher_->create_datawriter(topic_, qos, this, fdds::StatusMask::all());
  if (writer_ == nullptr) {
    participant_.releaseTopic(topic_);
    throw DdsError("cannot create a data writer on " + topic_name_ + " with profile '" +
                   std::string(profile) + "' (" + participant_.describe() + ")");
  }
}

WriterCore::~WriterCore() {
  {
    const std::lock_guard lock(status_mutex_);
    closed_ = true;
  }
  publisher_->delete_datawriter(writer_);
  participant_.releaseTopic(topic_);
}

bool WriterCore::waitForAcknowledgments(std::chrono::milliseconds timeout) {
  const auto seconds = std::chrono::duration<double>(timeout).count();
  return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

bool WriterCore::write(const void* sample) {
  // DataWriter::write() takes a non-const pointer but only reads the sample.
  return writer_->write(const_cast<void*>(sample));
}

bool WriterCore::assertLiveliness() {
  return writer_->assert_liveliness() == ReturnCode_t::RETCODE_OK;
}

void WriterCore::on_publication_matched(fdds::DataWriter* /*writer*/,
                                        const fdds::PublicationMatchedStatus& info) {
  matched_.update(info.current_count);
  const std::lock_guard lock(status_mutex_);
  if (!closed_ && events_.on_matched) {
    events_.on_matched(
        MatchedStatus{info.current_count, info.current_count_change, info.total_count});
  }
}

void WriterCore::on_offered_deadline_missed(fdds::DataWriter* /*writer*/,
                                            const fdds::OfferedDeadlineMissedStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (!closed_ && events_.on_deadline_missed) {
    events_.on_deadline_missed(DeadlineMissedStatus{static_cast<int>(status.total_count),
                                                    static_cast<int>(status.total_count_change)});
  }
}

void WriterCore::on_offered_incompatible_qos(fdds::DataWriter* /*writer*/,
                                             const fdds::OfferedIncompatibleQosStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (closed_) {
    return;
  }
  const IncompatibleQosStatus incompatible = toIncompatible(status, incompatible_counts_);
  if (events_.on_incompatible_qos) {
    events_.on_incompatible_qos(incompatible);
  } else {
    reportIncompatible(topic_name_, RemoteEndpointKind::kReader, incompatible);
  }
}

void WriterCore::on_liveliness_lost(fdds::DataWriter* /*writer*/,
                                    const fdds::LivelinessLostStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (!closed_ && events_.on_liveliness_lost) {
    events_.on_liveliness_lost(LivelinessLostStatus{static_cast<int>(status.total_count),
                                                    static_cast<int>(status.total_count_change)});
  }
}

ReaderCore::ReaderCore(
    ParticipantImpl& participant, const fdds::TypeSupport& type,
    // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): unknown profiles throw.
    std::string_view topic, std::string_view profile, RawCallback on_data, ReaderEvents events,
    const ReaderOptions& options)
    : participant_(participant),
      type_(type),
      topic_name_(topic),
      on_data_(std::move(on_data)),
      events_(std::move(events)),
      options_(options),
      subscriber_(participant.subscriber(options.partitions)) {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(std::string(profile), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError(participant_.config().profiles_file.string() + ": no data reader profile '" +
                   std::string(profile) + "' (topic " + topic_name_ + ")");
  }
  sample_ = type_.create_data();
  topic_ = participant_.acquireTopic(topic_name_, type);
  HRVO_CHECK(!(options.only_ids && options.except_ids), "only_ids and except_ids together");
  HRVO_CHECK(!options.only_ids || !options.only_ids->empty(), "only_ids without an id");
  if (options.only_ids || (options.except_ids && !options.except_ids->empty())) {
    try {
      filtered_ = options.only_ids
                      ? participant_.createIdFilteredTopic(topic_, *options.only_ids, false)
                      : participant_.createIdFilteredTopic(topic_, *options.except_ids, true);
    } catch (...) {
      participant_.releaseTopic(topic_);
      type_.delete_data(sample_);
      throw;
    }
  }
  reader_ = subscriber_->create_datareader(
      filtered_ != nullptr ? static_cast<fdds::TopicDescription*>(filtered_) : topic_, qos, this,
      fdds::StatusMask::all());
  if (reader_ == nullptr) {
    if (filtered_ != nullptr) participant_.deleteFilteredTopic(filtered_);
    participant_.releaseTopic(topic_);
    type_.delete_data(sample_);
    throw DdsError("cannot create a data reader on " + topic_name_ + " with profile '" +
                   std::string(profile) + "' (" + participant_.describe() + ")");
  }
}

ReaderCore::~ReaderCore() {
  {
    const std::lock_guard lock(data_mutex_);
    data_closed_ = true;
  }
  {
    const std::lock_guard lock(status_mutex_);
    status_closed_ = true;
  }
  subscriber_->delete_datareader(reader_);
  if (filtered_ != nullptr) participant_.deleteFilteredTopic(filtered_);
  participant_.releaseTopic(topic_);
  type_.delete_data(sample_);
}

void ReaderCore::on_data_available(fdds::DataReader* reader) {
  const std::lock_guard lock(data_mutex_);
  if (data_closed_) {
    return;
  }
  fdds::SampleInfo info;
  while (reader->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data && !options_.include_invalid_samples) {
      continue;
    }
    const SampleInfo meta{toWallTime(info.source_timestamp), toWallTime(info.reception_timestamp),
                          info.valid_data, toInstanceState(info.instance_state)};
    on_data_(sample_, meta);
  }
}

void ReaderCore::on_subscription_matched(fdds::DataReader* /*reader*/,
                                         const fdds::SubscriptionMatchedStatus& info) {
  matched_.update(info.current_count);
  const std::lock_guard lock(status_mutex_);
  if (!status_closed_ && events_.on_matched) {
    events_.on_matched(
        MatchedStatus{info.current_count, info.current_count_change, info.total_count});
  }
}

void ReaderCore::on_requested_deadline_missed(fdds::DataReader* /*reader*/,
                                              const fdds::RequestedDeadlineMissedStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (!status_closed_ && events_.on_deadline_missed) {
    events_.on_deadline_missed(DeadlineMissedStatus{static_cast<int>(status.total_count),
                                                    static_cast<int>(status.total_count_change)});
  }
}

void ReaderCore::on_liveliness_changed(fdds::DataReader* /*reader*/,
                                       const fdds::LivelinessChangedStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (!status_closed_ && events_.on_liveliness_changed) {
    events_.on_liveliness_changed(
        LivelinessChangedStatus{status.alive_count, status.not_alive_count,
                                status.alive_count_change, status.not_alive_count_change});
  }
}

void ReaderCore::on_sample_lost(fdds::DataReader* /*reader*/,
                                const fdds::SampleLostStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (!status_closed_ && events_.on_sample_lost) {
    events_.on_sample_lost(SampleLostStatus{static_cast<int>(status.total_count),
                                            static_cast<int>(status.total_count_change)});
  }
}

void ReaderCore::on_requested_incompatible_qos(fdds::DataReader* /*reader*/,
                                               const fdds::RequestedIncompatibleQosStatus& status) {
  const std::lock_guard lock(status_mutex_);
  if (status_closed_) {
    return;
  }
  const IncompatibleQosStatus incompatible = toIncompatible(status, incompatible_counts_);
  if (events_.on_incompatible_qos) {
    events_.on_incompatible_qos(incompatible);
  } else {
    reportIncompatible(topic_name_, RemoteEndpointKind::kWriter, incompatible);
  }
}

}  // namespace hrvo::dds::detail

namespace hrvo::dds {

std::string incompatibleQosMessage(std::string_view topic, RemoteEndpointKind remote,
                                   const IncompatibleQosStatus& status, int count) {
  const bool writer = remote == RemoteEndpointKind::kWriter;
  std::string message(topic);
  message += ": ";
  if (count > 1) {
    message += std::to_string(count) + (writer ? " remote writers do" : " remote readers do");
  } else {
    message += writer ? "a remote writer does" : "a remote reader does";
  }
  message += " not match: incompatible QoS ";
  const std::vector<std::string>& policies =
      status.policies.empty() ? std::vector<std::string>{status.last_policy} : status.policies;
  for (std::size_t i = 0; i < policies.size(); ++i) {
    if (i > 0) message += ", ";
    message += policies[i];
  }
  message +=
      writer ? " (what it must offer: idl/README.md)" : " (what it may request: idl/README.md)";
  return message;
}

void IncompatibleQosLog::watch(ReaderEvents& events, std::string_view topic) {
  events.on_incompatible_qos = [this, name = std::string(topic)](const IncompatibleQosStatus& s) {
    onEvent(name, RemoteEndpointKind::kWriter, s);
  };
}

void IncompatibleQosLog::watch(WriterEvents& events, std::string_view topic) {
  events.on_incompatible_qos = [this, name = std::string(topic)](const IncompatibleQosStatus& s) {
    onEvent(name, RemoteEndpointKind::kReader, s);
  };
}

void IncompatibleQosLog::onEvent(std::string_view topic, RemoteEndpointKind remote,
                                 const IncompatibleQosStatus& status) {
  {
    const std::lock_guard lock(mutex_);
    int& highest = highest_count_[{std::string(topic), remote}];
    if (status.total_count <= highest) return;  // another endpoint of ours reported this one
    const int count = status.total_count - highest;
    highest = status.total_count;
    reported_ += static_cast<std::uint64_t>(count);
    pending_.push_back(incompatibleQosMessage(topic, remote, status, count));
  }
  if (wake_) wake_();
}

std::vector<std::string> IncompatibleQosLog::take() {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  out.swap(pending_);
  return out;
}

std::uint64_t IncompatibleQosLog::reported() const {
  const std::lock_guard lock(mutex_);
  return reported_;
}

}  // namespace hrvo::dds
