// SPDX-License-Identifier: Apache-2.0
#pragma once

// The lighting report: per tag, the decision margins and border contrast seen over a period, and
// whether the light is enough. For a person setting up the camera; printed by hrvo-localization
// every few seconds and by hrvo-localization-calibrate once. Pure: sightings in, lines out.

#include <map>
#include <string>
#include <vector>

#include "localization_core.h"

namespace hrvo::localization {

/// [grey] Below this border contrast a tag is reported as too dim: on rendered lab frames (tags
/// ~27 px) the detector itself starts missing tags there once the sensor noise is 4 grey or more,
/// and the fixed margin of 30 grey used before would have dropped every tag.
inline constexpr double kDimContrast = 50.0;
/// [grey] The fixed minimum decision margin of earlier versions (reported against).
inline constexpr double kFixedMarginBefore = 30.0;

/// One tag's statistics over a report period.
struct TagLighting {
  int tag_id = 0;
  int detections = 0;          ///< detections of the tag (one per frame at most, normally)
  int accepted = 0;            ///< of those, whose margin passed (judgeMargin)
  int refused = 0;             ///< of those, refused for their margin
  int used = 0;                ///< fused (margin, hamming, uniqueness and pose all fine)
  double margin_median = 0.0;  ///< [grey]
  double margin_min = 0.0;
  double margin_max = 0.0;
  double contrast_median = 0.0;  ///< [grey] of the detections whose contrast was measured
  int measured = 0;              ///< detections whose contrast was measured
};

/// Accumulates TagSightings frame by frame and makes one line per tag.
class LightingReport {
 public:
  explicit LightingReport(const DetectionRules& rules) : rules_(rules) {}

  /// The sightings of one frame (FrameResult::sightings).
  void add(const std::vector<TagSighting>& sightings);

  /// The statistics of every tag seen since the last clear().
  [[nodiscard]] std::vector<TagLighting> summary() const;

  /// One line per tag of `tag_ids` (in that order), e.g. "tag 3: decision margin 72 (min 65,
  /// max 80), contrast 180 grey, 150 of 150 accepted: ok", or one ending in a warning ("too dim,
  /// add light or exposure ...", "... refused ..."); a tag not seen: "tag 5: not seen".
  /// `warning[i]` tells whether line i is a warning.
  [[nodiscard]] std::vector<std::string> lines(const std::vector<int>& tag_ids,
                                               std::vector<bool>* warning = nullptr) const;

  /// The line of one tag's statistics (see lines()); sets `*warning`.
  [[nodiscard]] std::string line(const TagLighting& tag, bool* warning = nullptr) const;

  void clear() { samples_.clear(); }
  [[nodiscard]] bool empty() const { return samples_.empty(); }

 private:
  struct Samples {
    std::vector<double> margins;
    std::vector<double> contrasts;
    int accepted = 0;
    int refused = 0;
    int used = 0;
  };
  DetectionRules rules_;
  std::map<int, Samples> samples_;
};

}  // namespace hrvo::localization
