// SPDX-License-Identifier: Apache-2.0
#pragma once

// The listed ids' own lane of a topic: one reader of only those ids (ReaderOptions::only_ids)
// and a second reader of every other id (except_ids), so that a flood of strange ids fills the
// second reader's history and instances, never the first's.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "hrvo/dds/participant.h"
#include "hrvo/dds/reader.h"
#include "hrvo/dds/status.h"

namespace hrvo::dds {

/// Both lanes of a topic whose first member is an int32 id (the types of ReaderOptions::only_ids).
/// Callbacks run as Reader's do: on a Fast DDS thread, one at a time per lane (so two at once,
/// one per lane), quick, never throwing. Destroying it waits for running callbacks.
template <typename T>
class IdLanes {
 public:
  /// `listed`: whether the sample came through the listed ids' lane.
  using DataCallback = std::function<void(const T& sample, const SampleInfo& info, bool listed)>;

  /// `listed_ids`: the ids with a lane of their own (at least one); nothing: one reader of every
  /// id, whose samples are all unlisted. `events` are the listed lane's (or the one reader's);
  /// the other lane tells only its lost samples, the rest (writers, deadlines, QoS) being the
  /// same news. `options` apply to both readers, their ids aside.
  /// @throws DdsError as Reader does.
  IdLanes(Participant& participant, std::optional<std::vector<std::int32_t>> listed_ids,
          DataCallback on_data, ReaderEvents events = {}, ReaderOptions options = {}) {
    const bool has_lanes = listed_ids.has_value();
    const auto lane = [on_data](bool listed) {
      return [on_data, listed](const T& sample, const SampleInfo& info) {
        on_data(sample, info, listed);
      };
    };
    ReaderOptions others = options;
    others.except_ids = listed_ids;
    options.only_ids = std::move(listed_ids);
    ReaderEvents other_events;
    other_events.on_sample_lost = events.on_sample_lost;
    other_events.on_incompatible_qos = [](const IncompatibleQosStatus&) {};
    listed_ = std::make_unique<Reader<T>>(participant, lane(has_lanes), std::move(events),
                                          std::move(options));
    if (has_lanes) {
      others_ = std::make_unique<Reader<T>>(participant, lane(false), std::move(other_events),
                                            std::move(others));
    }
  }

 private:
  std::unique_ptr<Reader<T>> listed_;
  std::unique_ptr<Reader<T>> others_;
};

}  // namespace hrvo::dds
