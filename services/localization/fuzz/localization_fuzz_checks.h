// SPDX-License-Identifier: Apache-2.0
#pragma once

// Fuzz checks of hrvo-localization, shared by the seeded random test (test/localization_fuzz_test.cpp)
// and the libFuzzer targets (fuzz/*_fuzz.cpp).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hrvo/fuzz/checks.h"

namespace hrvo::localization::fuzz {

/// The input is the text of a localization YAML: parseLocalizationSettings() returns or throws
/// config::ConfigError / dds::DdsConfigError naming the file; nothing else.
hrvo::fuzz::Problem checkLocalizationConfigText(std::span<const std::uint8_t> input);

/// The input is a sequence of frames for the LocalizationCore of config/localization/
/// four_corners.yaml (tags 1..4): detections (known and unknown tag ids, plausible corners or
/// NaN/inf/huge ones, any hamming and margin, a border contrast per detection that a true tag
/// would show, one that makes the margin too small, hostile numbers, or none measured) with
/// capture times a frame later, equal, in the past, far in the future or not finite, and frame
/// buffers that do not match the camera.
/// Invariants: a frame with a bad stamp or image is dropped, counted and changes no track; every
/// detection is used or counted as dropped, and only a valid one (hamming, finite corners, margin
/// enough for its contrast: the rule restated here) that is alone with its id in the frame is
/// fused; every detection of a known tag has its sighting with the rule's verdict; every
/// published state is of a known robot, in id order, finite, with a symmetric positive
/// semi-definite covariance.
hrvo::fuzz::Problem checkLocalizationSamples(std::span<const std::uint8_t> input);

/// config/localization/four_corners.yaml.
std::vector<std::string> localizationConfigSeeds();

}  // namespace hrvo::localization::fuzz
