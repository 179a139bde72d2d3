// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "hrvo/dds/participant.h"
#include "hrvo/dds/status.h"
#include "hrvo/dds/topics.h"

namespace hrvo::dds {

namespace detail {
class ReaderCore;
}  // namespace detail

/// A typed DDS data reader that hands every sample to a callback. Exists for the types of
/// topics.h (explicitly instantiated in the library).
///
/// Callbacks run on a Fast DDS thread, one at a time per reader; the sample reference is valid
/// during the call only. They must be quick and must not throw. Destroying the Reader waits for a
/// running callback and guarantees that none runs afterwards.
template <typename T>
class Reader {
 public:
  using DataCallback = std::function<void(const T& sample, const SampleInfo& info)>;

  /// Reads T's topic (TopicTraits<T>::kTopic) with its reader profile.
  /// @throws DdsError if the profile is missing from the participant's profiles file.
  Reader(Participant& participant, DataCallback on_data, ReaderEvents events = {},
         ReaderOptions options = {});
  /// Any topic name and reader profile of the profiles file (tests, tools).
  /// @throws DdsError
  Reader(Participant& participant, std::string_view topic, std::string_view profile,
         DataCallback on_data, ReaderEvents events = {}, ReaderOptions options = {});
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  Reader(Reader&&) = delete;
  Reader& operator=(Reader&&) = delete;

  /// Number of matched writers.
  [[nodiscard]] int matchedCount() const;

  /// Blocks until at least `count` writers are matched or the timeout expires.
  /// @return true if matched in time.
  [[nodiscard]] bool waitForMatch(int count, std::chrono::milliseconds timeout) const;

  [[nodiscard]] const std::string& topic() const;

 private:
  std::unique_ptr<detail::ReaderCore> core_;
};

}  // namespace hrvo::dds
