// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <builtin_interfaces/msg/Time.h>

#include <cstdint>

#include "hrvo/dds/status.h"

namespace hrvo::dds {

/// A wall-clock time as a message stamp (ROS 2 builtin_interfaces/Time layout).
builtin_interfaces::msg::Time toStamp(WallTime time);

/// A message stamp as wall-clock time. Does not check validity (see isSet()).
WallTime fromStamp(const builtin_interfaces::msg::Time& stamp);

/// The current wall-clock time as a stamp.
builtin_interfaces::msg::Time nowStamp();

/// False for the all-zero "unset" stamp or a nanosec field out of [0, 1e9).
bool isValidStamp(const builtin_interfaces::msg::Time& stamp);

}  // namespace hrvo::dds
