// SPDX-License-Identifier: Apache-2.0
#pragma once

// Plain copies of the DDS status a service reacts to, free of Fast DDS types.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/base/time.h"

namespace hrvo::dds {

enum class InstanceState {
  kAlive,      ///< at least one live writer, not disposed
  kDisposed,   ///< a writer disposed the instance
  kNoWriters,  ///< no live writer is left for the instance
};

/// What arrived with a sample (the DDS SampleInfo, reduced).
struct SampleInfo {
  WallTime source_timestamp;     ///< writer's clock at write()
  WallTime reception_timestamp;  ///< reader's clock at reception
  bool valid_data = true;        ///< false: only an instance state change; only key fields are set
  InstanceState instance_state = InstanceState::kAlive;
};

/// Matched or unmatched: the number of remote endpoints changed.
struct MatchedStatus {
  int current_count = 0;         ///< endpoints matched now
  int current_count_change = 0;  ///< +1 matched, -1 unmatched, since the last event
  int total_count = 0;           ///< ever matched
};

/// A deadline passed without a sample of some instance (reader: requested; writer: offered).
struct DeadlineMissedStatus {
  int total_count = 0;
  int total_count_change = 0;
};

/// Reader side: remote writers became alive or not alive.
struct LivelinessChangedStatus {
  int alive_count = 0;
  int not_alive_count = 0;
  int alive_count_change = 0;
  int not_alive_count_change = 0;  ///< > 0: a writer lost its liveliness (e.g. its process died)
};

/// Writer side: this writer failed to assert its liveliness within its lease.
struct LivelinessLostStatus {
  int total_count = 0;
  int total_count_change = 0;
};

/// Reader side: samples that never reached the reader.
struct SampleLostStatus {
  int total_count = 0;
  int total_count_change = 0;
};

/// A remote endpoint on the same topic could not match because of QoS.
struct IncompatibleQosStatus {
  int total_count = 0;
  int total_count_change = 0;
  std::string last_policy;  ///< e.g. "DURABILITY", "OWNERSHIP", "LIVELINESS"
  /// Every policy found incompatible since the previous event, in policy-id order (for one new
  /// remote endpoint: all the policies it fails on, e.g. {"OWNERSHIP", "LIVELINESS"}).
  std::vector<std::string> policies;
};

/// Optional callbacks of a Writer. They run on a Fast DDS thread, must be quick and must not throw.
struct WriterEvents {
  std::function<void(const MatchedStatus&)> on_matched;
  std::function<void(const DeadlineMissedStatus&)> on_deadline_missed;
  std::function<void(const LivelinessLostStatus&)> on_liveliness_lost;
  /// Unset: one line on stderr per event.
  std::function<void(const IncompatibleQosStatus&)> on_incompatible_qos;
};

/// Optional callbacks of a Reader. They run on a Fast DDS thread, must be quick and must not throw.
struct ReaderEvents {
  std::function<void(const MatchedStatus&)> on_matched;
  std::function<void(const DeadlineMissedStatus&)> on_deadline_missed;
  std::function<void(const LivelinessChangedStatus&)> on_liveliness_changed;
  std::function<void(const SampleLostStatus&)> on_sample_lost;
  /// Unset: one line on stderr per event.
  std::function<void(const IncompatibleQosStatus&)> on_incompatible_qos;
};

struct WriterOptions {
  /// Overrides the profile's ownership strength (exclusive-ownership topics: the strongest live
  /// writer of an instance wins).
  std::optional<std::uint32_t> ownership_strength;
  /// DDS partitions of the writer (its publisher's); empty: the default partition. A reader
  /// matches only if one of its partitions matches one of these (fnmatch wildcards allowed).
  std::vector<std::string> partitions;
};

struct ReaderOptions {
  /// Also call the data callback for samples without data (instance disposed / no writers).
  bool include_invalid_samples = false;
  /// DDS partitions of the reader (its subscriber's), e.g. {"robot_*"}; empty: the default one.
  std::vector<std::string> partitions;
  /// Only the samples whose id (the first member: robot_id, camera_id) is one of these; the
  /// others are dropped before they take a slot of the reader's history, so that a flood of
  /// other ids cannot crowd these out (types whose first member is an int32 key only). At
  /// least one id; nothing: every id.
  std::optional<std::vector<std::int32_t>> only_ids;
  /// Every id but these (the same types; not with only_ids): with a reader of only_ids beside it,
  /// the ids of only_ids have a lane of their own that the others cannot fill. Empty: every id.
  std::optional<std::vector<std::int32_t>> except_ids;
};

}  // namespace hrvo::dds
