// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hrvo/dds/participant_config.h"

namespace hrvo::dds {

namespace detail {
class ParticipantImpl;
}  // namespace detail

/// One DDS domain participant, created from a participant profile of the QoS profiles XML.
/// Owns one publisher and one subscriber for all Writers and Readers made from it (and one more
/// per set of partitions that WriterOptions/ReaderOptions ask for); the endpoints must be
/// destroyed before it (checked: destroying it with live endpoints aborts).
class Participant {
 public:
  /// Loads config.profiles_file (once per process) and creates the participant of
  /// config.profile on config.domain_id. Apply applyEnvironment() first for the overrides. Its
  /// shared-memory segment is sized for config.largest_sample_bytes, and refused with one line
  /// (shmShortage) when /dev/shm has no room for it.
  /// @param name shown by DDS tools, e.g. "agent_3"; empty: the profile's name.
  /// @throws DdsError if the file does not load, the profile does not exist, /dev/shm is too
  /// small, or Fast DDS refuses.
  explicit Participant(const ParticipantConfig& config, std::string_view name = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) = delete;
  Participant& operator=(Participant&&) = delete;

  [[nodiscard]] int domainId() const;
  [[nodiscard]] const std::string& profile() const;
  [[nodiscard]] const std::filesystem::path& profilesFile() const;
  /// Whether DDS Security is on (config.security.enabled): then only participants of the same
  /// lab CA match, and each may write and read what its permissions grant.
  [[nodiscard]] bool secure() const;
  /// Names of the other participants on the domain discovered so far and not gone since
  /// (discovery takes a few hundred ms after creation).
  [[nodiscard]] std::vector<std::string> remoteParticipants() const;

  /// For Writer and Reader only.
  detail::ParticipantImpl& impl() { return *impl_; }

 private:
  std::unique_ptr<detail::ParticipantImpl> impl_;
};

/// [bytes] What a participant of `config` takes in /dev/shm (shmParticipantBytes of its sized
/// segment); nothing when its profile uses no shared-memory transport. Loads the profiles file.
/// @throws DdsError as Participant's constructor for the file and the profile
std::optional<std::uint64_t> sharedMemoryBytes(const ParticipantConfig& config);

}  // namespace hrvo::dds
