// SPDX-License-Identifier: Apache-2.0
#pragma once

// A participant's settings as read from a service's `dds:` section and the environment: plain
// structs and no Fast DDS (target hrvo::dds_settings), so that a core which only reads settings
// does not link it. hrvo::dds creates the participant from them.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace YAML {
class Node;
}  // namespace YAML

namespace hrvo::config {
class YamlMap;
}  // namespace hrvo::config

namespace hrvo::dds {

/// Participant profiles of hrvo_qos.xml.
inline constexpr std::string_view kDefaultParticipantProfile = "hrvo_default";
inline constexpr std::string_view kDiscoveryClientParticipantProfile = "hrvo_discovery_client";
inline constexpr std::string_view kUnicastPeersParticipantProfile = "hrvo_unicast_peers";
inline constexpr std::string_view kShmOnlyParticipantProfile = "hrvo_shm_only";
inline constexpr std::string_view kUdpOnlyParticipantProfile = "hrvo_udp_only";

/// Highest domain id whose well-known UDP ports fit below 65536 (RTPS port mapping).
inline constexpr int kMaxDomainId = 232;

/// DDS Security of a participant (Fast DDS's built-in plugins PKI-DH, Access-Permissions,
/// AES-GCM-GMAC). The files come from a directory made by deploy/security/hrvo-security and the
/// name of one identity in it; securityFiles() derives their paths.
struct SecurityConfig {
  bool enabled = false;
  std::filesystem::path dir;  ///< the lab's security directory (ca/, governance.p7s, identities/)
  std::string identity;       ///< e.g. "bridge", "agent-3": identities/<identity>/ of `dir`
};

/// The six files of one secured participant (the dds.sec.* properties of Fast DDS).
struct SecurityFiles {
  std::filesystem::path identity_ca;           ///< dir/ca/ca.pem
  std::filesystem::path identity_certificate;  ///< dir/identities/<identity>/cert.pem
  std::filesystem::path private_key;           ///< dir/identities/<identity>/key.pem
  std::filesystem::path permissions_ca;        ///< dir/ca/ca.pem (one CA signs both)
  std::filesystem::path governance;            ///< dir/governance.p7s
  std::filesystem::path permissions;           ///< dir/identities/<identity>/permissions.p7s
};

/// The files of `security` (whether they exist is checked when the participant is created).
SecurityFiles securityFiles(const SecurityConfig& security);

/// What a service needs to create its participant.
struct ParticipantConfig {
  ParticipantConfig() = default;
  /// The brace form `{profiles_file, profile, domain_id}` of tools and tests; security off.
  ParticipantConfig(std::filesystem::path profiles_file_in, std::string profile_in,
                    int domain_id_in)
      : profiles_file(std::move(profiles_file_in)),
        profile(std::move(profile_in)),
        domain_id(domain_id_in) {}

  std::filesystem::path profiles_file;                            ///< the QoS profiles XML
  std::string profile = std::string(kDefaultParticipantProfile);  ///< participant profile in it
  int domain_id = 0;                                              ///< [0, kMaxDomainId]
  SecurityConfig security;                                        ///< off by default
  /// [bytes] The largest sample this participant writes (a camera frame), 0 for small samples
  /// only: sizes its shared-memory segment (shmSegmentBytes). Set by code, not read from YAML.
  std::uint64_t largest_sample_bytes = 0;
};

/// Reads the `dds` mapping of a service's YAML, read strictly with config::YamlMap (the messages of
/// every service's configuration: "<file>: dds.domain_id: must be an integer in [0, 232] (got
/// '300')"). Keys: `profiles_file` (required; relative to the file's directory), `profile` (default
/// hrvo_default), `domain_id` (integer in [0, 232], default 0), `security` (optional mapping:
/// `enabled` (true/false, default false), `dir` (relative to the file's directory) and `identity`
/// (letters, digits, '-', '_'), both required when enabled).
/// @throws config::ConfigError
ParticipantConfig readParticipantConfig(const config::YamlMap& dds);

/// Reads the `dds` mapping of a service's YAML strictly. Keys: `profiles_file` (string, required;
/// a relative path is taken relative to `base_dir`), `profile` (string, default hrvo_default),
/// `domain_id` (integer in [0, 232], default 0), `security` (as readParticipantConfig; `dir`
/// relative to `base_dir`). Unknown keys, wrong types and out-of-range values are errors.
/// @param origin names the file in messages, e.g. "agent.yaml"; keys are reported as "dds.<key>".
/// @throws DdsConfigError
ParticipantConfig parseParticipantConfig(const YAML::Node& dds, const std::string& origin,
                                         const std::filesystem::path& base_dir = {});

/// Looks an environment variable up; returns nothing when it is unset.
using EnvLookup = std::function<std::optional<std::string>(const char* name)>;

/// The process environment.
std::optional<std::string> processEnv(const char* name);

/// Environment overrides, applied after the YAML: HRVO_DDS_PROFILES_FILE, HRVO_DDS_PROFILE,
/// HRVO_DDS_DOMAIN (integer in [0, 232]); security: HRVO_DDS_SECURITY_DIR (sets the directory and
/// turns security on), HRVO_DDS_IDENTITY (the identity name), HRVO_DDS_SECURITY (true or false:
/// on or off whatever the YAML says). Empty values are errors, not "unset"; so is security on
/// without a directory or an identity.
/// @throws DdsConfigError naming the variable, e.g. "environment: HRVO_DDS_DOMAIN: must be an
/// integer in
///         [0, 232] (got 'x')".
ParticipantConfig applyEnvironment(ParticipantConfig config, const EnvLookup& env = processEnv);

}  // namespace hrvo::dds
