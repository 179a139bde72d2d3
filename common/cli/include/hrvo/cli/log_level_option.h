// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <CLI/CLI.hpp>

#include "hrvo/log/log.h"

namespace hrvo::cli {

/// Adds --log-level trace|debug|info|warn|error|off, which sets `level` (left as it is when the
/// option is not given; every service starts at info).
CLI::Option* addLogLevelOption(CLI::App& app, log::Level& level);

}  // namespace hrvo::cli
