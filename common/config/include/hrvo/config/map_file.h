// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

#include "hrvo/arena/static_map.h"
#include "hrvo/config/yaml_map.h"

namespace hrvo::config {

/// Loads a map file: the static part of a lab, given to every agent and to the simulator. A YAML
/// mapping with the scenario's keys `arena` (optional) and `obstacles` (optional), nothing else;
/// the polygons follow the scenario's rules (loadScenario). Errors as the scenario's:
/// "<file>: obstacles[0][2]: expected a sequence of 2 numbers [x, y] (got '[1]')".
/// @throws ConfigError
arena::StaticMap loadMapFile(const std::filesystem::path& file);

/// The same for YAML text in memory; `origin` names it in messages.
/// @throws ConfigError
arena::StaticMap parseMapFile(const std::string& yaml_text, const std::string& origin);

}  // namespace hrvo::config
