// SPDX-License-Identifier: Apache-2.0
// Writer<T> and Reader<T>, instantiated for every type of topics.h.

#include <utility>

#include "endpoint_cores.h"
#include "hrvo/dds/reader.h"
#include "hrvo/dds/writer.h"
#include "type_support.h"

namespace hrvo::dds {

template <typename T>
Writer<T>::Writer(Participant& participant, WriterEvents events, WriterOptions options)
    : Writer(participant, TopicTraits<T>::kTopic, TopicTraits<T>::kWriterProfile, std::move(events),
             options) {}

template <typename T>
Writer<T>::Writer(Participant& participant, std::string_view topic, std::string_view profile,
                  WriterEvents events, WriterOptions options)
    : core_(std::make_unique<detail::WriterCore>(participant.impl(), detail::makeTypeSupport<T>(),
                                                 topic, profile, std::move(events), options)) {}

template <typename T>
Writer<T>::~Writer() = default;

template <typename T>
bool Writer<T>::write(const T& sample) {
  return core_->write(&sample);
}

template <typename T>
bool Writer<T>::assertLiveliness() {
  return core_->assertLiveliness();
}

template <typename T>
int Writer<T>::matchedCount() const {
  return core_->matchedCount();
}

template <typename T>
bool Writer<T>::waitForAcknowledgments(std::chrono::milliseconds timeout) {
  return core_->waitForAcknowledgments(timeout);
}

template <typename T>
bool Writer<T>::waitForMatch(int count, std::chrono::milliseconds timeout) const {
  return core_->waitForMatch(count, timeout);
}

template <typename T>
const std::string& Writer<T>::topic() const {
  return core_->topic();
}

template <typename T>
Reader<T>::Reader(Participant& participant, DataCallback on_data, ReaderEvents events,
                  ReaderOptions options)
    : Reader(participant, TopicTraits<T>::kTopic, TopicTraits<T>::kReaderProfile,
             std::move(on_data), std::move(events), options) {}

template <typename T>
Reader<T>::Reader(Participant& participant, std::string_view topic, std::string_view profile,
                  DataCallback on_data, ReaderEvents events, ReaderOptions options) {
  HRVO_CHECK(on_data != nullptr, "a Reader needs a data callback");
  HRVO_CHECK((!options.only_ids && !options.except_ids) || TopicTraits<T>::kIdIsFirstMember,
             "ReaderOptions::only_ids/except_ids on a type whose first member is not an int32 id");
  auto raw = [callback = std::move(on_data)](const void* sample, const SampleInfo& info) {
    callback(*static_cast<const T*>(sample), info);
  };
  core_ =
      std::make_unique<detail::ReaderCore>(participant.impl(), detail::makeTypeSupport<T>(), topic,
                                           profile, std::move(raw), std::move(events), options);
}

template <typename T>
Reader<T>::~Reader() = default;

template <typename T>
int Reader<T>::matchedCount() const {
  return core_->matchedCount();
}

template <typename T>
bool Reader<T>::waitForMatch(int count, std::chrono::milliseconds timeout) const {
  return core_->waitForMatch(count, timeout);
}

template <typename T>
const std::string& Reader<T>::topic() const {
  return core_->topic();
}

template class Writer<hrvo_msgs::msg::RobotState>;
template class Writer<hrvo_msgs::msg::WheelCommand>;
template class Writer<hrvo_msgs::msg::Goal>;
template class Writer<hrvo_msgs::msg::CameraFrame>;
template class Writer<hrvo_msgs::msg::RobotTelemetry>;
template class Writer<hrvo_msgs::msg::Health>;
template class Writer<hrvo_msgs::msg::EmergencyStop>;

template class Reader<hrvo_msgs::msg::RobotState>;
template class Reader<hrvo_msgs::msg::WheelCommand>;
template class Reader<hrvo_msgs::msg::Goal>;
template class Reader<hrvo_msgs::msg::CameraFrame>;
template class Reader<hrvo_msgs::msg::RobotTelemetry>;
template class Reader<hrvo_msgs::msg::Health>;
template class Reader<hrvo_msgs::msg::EmergencyStop>;

}  // namespace hrvo::dds
