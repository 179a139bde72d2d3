// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

#include "hrvo/dds/participant_config.h"

namespace hrvo::lab {

/// DDS Security of a lab run (`security` of lab.yaml): every process gets its own identity of
/// one lab directory made by deploy/security/hrvo-security.
struct LabSecurity {
  bool enabled = false;
  /// The lab's security directory; empty: <out>/security, made by `tool` for the run.
  std::filesystem::path dir;
  /// deploy/security/hrvo-security; its `init` (idempotent) makes any identity the run lacks.
  std::filesystem::path tool;
};

/// How the simulated lab runs a scenario (config/lab/lab.yaml; keys in services/lab/README.md).
struct LabConfig {
  dds::ParticipantConfig dds;  ///< every process of the run uses this participant profile
  LabSecurity security;        ///< off by default
  /// Each service's settings file; the launcher replaces the scenario-specific parts.
  std::filesystem::path simulator_template;
  std::filesystem::path localization_template;
  std::filesystem::path bridge_template;
  std::filesystem::path agent_template;
  double startup_timeout = 60.0;   ///< [s] processes started, discovered and locked on
  double shutdown_timeout = 5.0;   ///< [s] from SIGTERM to SIGKILL
  double progress_period = 1.0;    ///< [s] between progress lines
  /// [s] A service silent on Health this long during the mission is taken for dead (it may be
  /// hidden behind a --prefix wrapper that keeps running): the run fails. Services publish ~1 Hz.
  double health_silence = 5.0;
  /// [s] A robot's telemetry older than this: its link is shown stale, whatever it last said.
  double telemetry_stale = 0.5;
  double figure_disc_period = 1.25;  ///< [s] between the discs of the trace figure (Fig. 6)
};

/// Loads a lab file strictly; relative paths are taken from the file's directory.
/// @throws config::ConfigError naming file, key and value
LabConfig loadLabConfig(const std::filesystem::path& file);

}  // namespace hrvo::lab
