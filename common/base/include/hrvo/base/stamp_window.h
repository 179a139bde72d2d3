// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "hrvo/base/time.h"

namespace hrvo {

/// How far a received sample's stamp may lie from the receiver's own clock. "Newer wins" alone
/// lets one sample stamped an hour ahead shut out every true sample for that hour; bounding each
/// stamp by the receiver's clock refuses it, and one inside the window is overtaken by true
/// samples within max_ahead, so the receiver recovers by itself.
struct StampWindow {
  double max_ahead = 0.25;  ///< [s] ahead of the clock by more than this: refused (>= 0)
  double max_behind = 2.0;  ///< [s] older than this: refused (> 0)

  enum class Verdict { kInside, kAhead, kBehind };

  /// Where `stamp` lies relative to the clock reading `now`. A window bound that is not a number
  /// lets nothing in.
  [[nodiscard]] Verdict judge(WallTime stamp, WallTime now) const {
    const double ahead = seconds(stamp - now);
    if (!(ahead <= max_ahead)) return Verdict::kAhead;
    if (!(-ahead <= max_behind)) return Verdict::kBehind;
    return Verdict::kInside;
  }
  [[nodiscard]] bool contains(WallTime stamp, WallTime now) const {
    return judge(stamp, now) == Verdict::kInside;
  }
};

}  // namespace hrvo
