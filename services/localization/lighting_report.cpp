// SPDX-License-Identifier: Apache-2.0
#include "lighting_report.h"

#include <algorithm>
#include <cstdio>

namespace hrvo::localization {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

void LightingReport::add(const std::vector<TagSighting>& sightings) {
  for (const TagSighting& s : sightings) {
    Samples& samples = samples_[s.tag_id];
    samples.margins.push_back(s.decision_margin);
    if (s.contrast) samples.contrasts.push_back(s.contrast->contrast());
    if (s.verdict == MarginVerdict::kAccepted) {
      ++samples.accepted;
    } else {
      ++samples.refused;
    }
    if (s.used) ++samples.used;
  }
}

std::vector<TagLighting> LightingReport::summary() const {
  std::vector<TagLighting> out;
  for (const auto& [id, samples] : samples_) {
    TagLighting tag;
    tag.tag_id = id;
    tag.detections = static_cast<int>(samples.margins.size());
    tag.accepted = samples.accepted;
    tag.refused = samples.refused;
    tag.used = samples.used;
    tag.margin_median = median(samples.margins);
    const auto [low, high] = std::minmax_element(samples.margins.begin(), samples.margins.end());
    tag.margin_min = *low;
    tag.margin_max = *high;
    tag.measured = static_cast<int>(samples.contrasts.size());
    tag.contrast_median = median(samples.contrasts);
    out.push_back(tag);
  }
  return out;
}

std::string LightingReport::line(const TagLighting& tag, bool* warning) const {
  char text[512];
  int n = std::snprintf(text, sizeof text, "tag %d: decision margin %.0f (min %.0f, max %.0f), ",
                        tag.tag_id, tag.margin_median, tag.margin_min, tag.margin_max);
  const auto append = [&](const char* format, auto... args) {
    if (n >= 0 && n < static_cast<int>(sizeof text)) {
      n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), format, args...);
    }
  };
  if (tag.measured > 0) {
    append("contrast %.0f grey, ", tag.contrast_median);
  } else {
    append("%s", "contrast not measured, ");
  }
  append("%d of %d accepted", tag.accepted, tag.detections);
  const double required = requiredMargin(
      rules_, tag.measured > 0 ? std::optional<double>(tag.contrast_median) : std::nullopt);
  bool warn = true;
  if (tag.measured > 0 && tag.contrast_median < kDimContrast) {
    append(": too dim, add light or exposure (contrast below %.0f grey)", kDimContrast);
    if (tag.refused > 0) {
      append("; %d refused, margin below %.0f", tag.refused, required);
    } else if (tag.margin_median < kFixedMarginBefore) {
      append(
          "; accepted only because the margin is judged against the contrast (needs %.0f; "
          "a fixed margin of %.0f would drop it)",
          required, kFixedMarginBefore);
    }
  } else if (tag.refused > 0) {
    append(
        ": %d refused, margin below %.0f (max(%.0f, %.2f x contrast)): glare, a faded or dirty "
        "print, blur or a partly covered tag",
        tag.refused, required, rules_.min_decision_margin, rules_.min_relative_margin);
  } else {
    append("%s", ": ok");
    warn = false;
  }
  if (warning != nullptr) *warning = warn;
  return text;
}

std::vector<std::string> LightingReport::lines(const std::vector<int>& tag_ids,
                                               std::vector<bool>* warning) const {
  const std::vector<TagLighting> tags = summary();
  std::vector<std::string> out;
  if (warning != nullptr) warning->clear();
  for (const int id : tag_ids) {
    const auto found = std::find_if(tags.begin(), tags.end(),
                                    [&](const TagLighting& tag) { return tag.tag_id == id; });
    bool warn = false;
    if (found == tags.end()) {
      out.push_back("tag " + std::to_string(id) + ": not seen");
    } else {
      out.push_back(line(*found, &warn));
    }
    if (warning != nullptr) warning->push_back(warn);
  }
  return out;
}

}  // namespace hrvo::localization
