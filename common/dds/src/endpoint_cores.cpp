// SPDX-License-Identifier: Apache-2.0
#include "endpoint_cores.h"

#include <cstdio>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <utility>

#include "hrvo/dds/error.h"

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

IncompatibleQosStatus toIncompatible(const fdds::IncompatibleQosStatus& status) {
  return IncompatibleQosStatus{static_cast<int>(status.total_count),
                               static_cast<int>(status.total_count_change),
                               qosPolicyName(status.last_policy_id)};
}

void reportIncompatible(const std::string& topic, const char* side,
                        const IncompatibleQosStatus& status) {
  std::fprintf(stderr, "hrvo::dds: %s: a remote %s has incompatible QoS (%s)\n", topic.c_str(),
               side, status.last_policy.c_str());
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

WriterCore::WriterCore(ParticipantImpl& participant, fdds::TypeSupport type, std::string_view topic,
                       std::string_view profile, WriterEvents events, const WriterOptions& options)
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
  topic_ = participant_.acquireTopic(topic_name_, std::move(type));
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
  if (events_.on_incompatible_qos) {
    events_.on_incompatible_qos(toIncompatible(status));
  } else {
    reportIncompatible(topic_name_, "reader", toIncompatible(status));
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

ReaderCore::ReaderCore(ParticipantImpl& participant, fdds::TypeSupport type, std::string_view topic,
                       std::string_view profile, RawCallback on_data, ReaderEvents events,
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
  topic_ = participant_.acquireTopic(topic_name_, std::move(type));
  reader_ = subscriber_->create_datareader(topic_, qos, this, fdds::StatusMask::all());
  if (reader_ == nullptr) {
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
  if (events_.on_incompatible_qos) {
    events_.on_incompatible_qos(toIncompatible(status));
  } else {
    reportIncompatible(topic_name_, "writer", toIncompatible(status));
  }
}

}  // namespace hrvo::dds::detail
