// SPDX-License-Identifier: Apache-2.0
#pragma once

// Remote endpoints that do not match because of QoS, said the same way by every service. DDS
// drops such a pair silently on the data path (no sample, no error); only the
// requested/offered-incompatible-QoS status tells, and idl/README.md says what a foreign endpoint
// must request or offer on each topic.

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hrvo/dds/status.h"

namespace hrvo::dds {

/// Which kind of remote endpoint failed to match a local one.
enum class RemoteEndpointKind {
  kReader,  ///< a remote reader, refused by a local writer (offered incompatible QoS)
  kWriter,  ///< a remote writer, refused by a local reader (requested incompatible QoS)
};

/// One line naming the topic, the kind of remote endpoint and every incompatible policy, e.g.
/// "rt/hrvo/wheel_command: a remote writer does not match: incompatible QoS OWNERSHIP, LIVELINESS
/// (what it must offer: idl/README.md)". `count` > 1 says that many remote endpoints.
std::string incompatibleQosMessage(std::string_view topic, RemoteEndpointKind remote,
                                   const IncompatibleQosStatus& status, int count = 1);

/// Collects the incompatible-QoS events of a service's endpoints into one message per remote
/// endpoint, for the service to log and put on its Health.
///
/// Fast DDS 2.9 raises the status once for each remote endpoint it discovers (and again only if
/// that endpoint's QoS changes), but does not say which endpoint it was: a message is made each
/// time the highest count of any endpoint watched on the same topic and side grows, so that the
/// bridge's per-partition readers (DDS Security), which all see the same remote writer, say it
/// once. Thread-safe; must outlive the endpoints it watches.
class IncompatibleQosLog {
 public:
  /// `wake` is called on a Fast DDS thread after a message was queued (quick, must not throw;
  /// empty: nobody is woken, the owner polls take()).
  explicit IncompatibleQosLog(std::function<void()> wake = {}) : wake_(std::move(wake)) {}
  IncompatibleQosLog(const IncompatibleQosLog&) = delete;
  IncompatibleQosLog& operator=(const IncompatibleQosLog&) = delete;

  /// Routes the incompatible-QoS events of a reader on `topic` here (sets
  /// events.on_incompatible_qos; call before creating the reader).
  void watch(ReaderEvents& events, std::string_view topic);
  /// The same for a writer on `topic`.
  void watch(WriterEvents& events, std::string_view topic);

  /// The messages queued since the last call, oldest first.
  std::vector<std::string> take();

  /// Remote endpoints reported so far.
  [[nodiscard]] std::uint64_t reported() const;

  /// What watch() installs, callable directly (tests).
  void onEvent(std::string_view topic, RemoteEndpointKind remote,
               const IncompatibleQosStatus& status);

 private:
  std::function<void()> wake_;
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, RemoteEndpointKind>, int> highest_count_;
  std::vector<std::string> pending_;
  std::uint64_t reported_ = 0;
};

}  // namespace hrvo::dds
