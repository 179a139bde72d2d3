// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <string_view>

#include "hrvo/dds/participant.h"
#include "hrvo/dds/status.h"
#include "hrvo/dds/topics.h"

namespace hrvo::dds {

namespace detail {
class WriterCore;
}  // namespace detail

/// A typed DDS data writer. Exists for the types of topics.h (explicitly instantiated in the
/// library). Thread-safe: write() may be called from any thread.
template <typename T>
class Writer {
 public:
  /// Writes T's topic (TopicTraits<T>::kTopic) with its writer profile.
  /// @throws DdsError if the profile is missing from the participant's profiles file.
  explicit Writer(Participant& participant, WriterEvents events = {}, WriterOptions options = {});
  /// Any topic name and writer profile of the profiles file (tests, tools).
  /// @throws DdsError
  Writer(Participant& participant, std::string_view topic, std::string_view profile,
         WriterEvents events = {}, WriterOptions options = {});
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  Writer(Writer&&) = delete;
  Writer& operator=(Writer&&) = delete;

  /// Publishes one sample; also asserts liveliness. Returns false if DDS refused it (e.g. a
  /// reliable history stayed full past max_blocking_time).
  bool write(const T& sample);

  /// Asserts liveliness without data (MANUAL_BY_TOPIC topics, while there is nothing to send).
  bool assertLiveliness();

  /// Blocks until every matched reliable reader has acknowledged every sample written, or the
  /// timeout expires (a tool that writes once and exits). @return true if all acknowledged.
  bool waitForAcknowledgments(std::chrono::milliseconds timeout);

  /// Number of matched readers.
  [[nodiscard]] int matchedCount() const;

  /// Blocks until at least `count` readers are matched or the timeout expires.
  /// @return true if matched in time.
  [[nodiscard]] bool waitForMatch(int count, std::chrono::milliseconds timeout) const;

  [[nodiscard]] const std::string& topic() const;

 private:
  std::unique_ptr<detail::WriterCore> core_;
};

}  // namespace hrvo::dds
