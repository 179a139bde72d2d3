// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "hrvo/agent/agent_core.h"
#include "hrvo/dds/participant_config.h"

namespace hrvo::agent {

/// Everything an hrvo-agent process reads from its YAML.
struct AgentSettings {
  AgentConfig core;
  dds::ParticipantConfig dds;
  double command_period = 1.0 / 15.0;   ///< [s] a command at least this often (the bridge's deadline)
  double health_period = 1.0;           ///< [s]
  std::uint32_t ownership_strength = 10;  ///< exclusive ownership of the robot's WheelCommand
  /// The ids of the lab's robots and moving obstacles (its localization's tags): their states
  /// come through a reader of their own that states of other ids cannot fill (a flood of
  /// strange ids); other ids still arrive, through a second reader. Nothing: one reader for all.
  std::optional<std::vector<std::int32_t>> lab_ids;
};

/// Reads the agent YAML strictly (see services/agent/README.md for the keys). The robot id comes
/// from the command line.
/// @throws config::ConfigError or dds::DdsConfigError with one line naming file, key and value.
AgentSettings loadAgentSettings(const std::filesystem::path& file, int robot_id);

}  // namespace hrvo::agent
