// SPDX-License-Identifier: Apache-2.0
#pragma once

// Type-erased writer and reader on top of Fast DDS; Writer<T> and Reader<T> are thin shells.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "hrvo/dds/status.h"
#include "participant_impl.h"

namespace hrvo::dds::detail {

/// Matched-endpoint count with a blocking wait.
class MatchCounter {
 public:
  void update(int current_count);
  int count() const;
  bool waitFor(int count, std::chrono::milliseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  int count_ = 0;
};

class WriterCore final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  /// @throws DdsError
  WriterCore(ParticipantImpl& participant, const eprosima::fastdds::dds::TypeSupport& type,
             std::string_view topic, std::string_view profile, WriterEvents events,
             const WriterOptions& options);
  ~WriterCore() override;
  WriterCore(const WriterCore&) = delete;
  WriterCore& operator=(const WriterCore&) = delete;

  bool write(const void* sample);
  bool assertLiveliness();
  bool waitForAcknowledgments(std::chrono::milliseconds timeout);
  int matchedCount() const { return matched_.count(); }
  bool waitForMatch(int count, std::chrono::milliseconds timeout) const {
    return matched_.waitFor(count, timeout);
  }
  const std::string& topic() const { return topic_name_; }

  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& status) override;
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& status) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter* writer,
                          const eprosima::fastdds::dds::LivelinessLostStatus& status) override;

 private:
  ParticipantImpl& participant_;
  std::string topic_name_;
  WriterEvents events_;
  MatchCounter matched_;
  std::mutex status_mutex_;  // serialises status callbacks with closing
  bool closed_ = false;
  // Incompatible-QoS count per policy id at the last event (guarded by status_mutex_).
  std::vector<std::uint32_t> incompatible_counts_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

class ReaderCore final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using RawCallback = std::function<void(const void* sample, const SampleInfo& info)>;

  /// @throws DdsError
  ReaderCore(ParticipantImpl& participant, const eprosima::fastdds::dds::TypeSupport& type,
             std::string_view topic, std::string_view profile, RawCallback on_data,
             ReaderEvents events, const ReaderOptions& options);
  ~ReaderCore() override;
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  int matchedCount() const { return matched_.count(); }
  bool waitForMatch(int count, std::chrono::milliseconds timeout) const {
    return matched_.waitFor(count, timeout);
  }
  const std::string& topic() const { return topic_name_; }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override;
  void on_liveliness_changed(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader* reader,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override;

 private:
  ParticipantImpl& participant_;
  eprosima::fastdds::dds::TypeSupport type_;
  std::string topic_name_;
  RawCallback on_data_;
  ReaderEvents events_;
  ReaderOptions options_;
  MatchCounter matched_;
  // Data and status callbacks have separate locks: Fast DDS may hold the reader's own lock while
  // it calls a status callback, and take() in the data callback needs that lock.
  std::mutex data_mutex_;  // serialises data callbacks (and the sample buffer) with closing
  bool data_closed_ = false;
  std::mutex status_mutex_;  // serialises status callbacks with closing
  bool status_closed_ = false;
  // Incompatible-QoS count per policy id at the last event (guarded by status_mutex_).
  std::vector<std::uint32_t> incompatible_counts_;
  void* sample_ = nullptr;  // reused buffer: a big sequence keeps its capacity between samples
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::ContentFilteredTopic* filtered_ = nullptr;  // ReaderOptions::only_ids
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace hrvo::dds::detail
