// SPDX-License-Identifier: Apache-2.0
#include "hrvo/dds/participant_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <system_error>

#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/error.h"

namespace hrvo::dds {
namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& rule,
                       const std::string& value) {
  throw DdsConfigError(origin + ": " + key + ": " + rule + " (got '" + value + "')");
}

std::optional<int> parseDomainId(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end || value < 0 || value > kMaxDomainId) {
    return std::nullopt;
  }
  return value;
}

const std::string kDomainRule = "must be an integer in [0, 232]";
const std::string kIdentityRule = "must be letters, digits, '-' and '_' only";

bool isIdentityName(const std::string& name) {
  return !name.empty() && std::ranges::all_of(name, [](const char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_';
  });
}

std::filesystem::path fromBase(const config::YamlMap& map, const std::filesystem::path& path) {
  return path.is_relative() && !map.baseDirectory().empty() ? map.baseDirectory() / path : path;
}

SecurityConfig readSecurity(const config::YamlMap& security) {
  SecurityConfig config;
  config.enabled = security.boolean("enabled", false);
  // Off: dir and identity may stay in the file, so that one line switches security.
  const std::string dir = config.enabled ? security.string("dir") : security.string("dir", "");
  config.identity = config.enabled ? security.string("identity") : security.string("identity", "");
  if (!dir.empty()) config.dir = fromBase(security, dir);
  if (security.has("identity") && !isIdentityName(config.identity)) {
    security.fail("identity", kIdentityRule);
  }
  security.finish();
  return config;
}

}  // namespace

SecurityFiles securityFiles(const SecurityConfig& security) {
  const std::filesystem::path identity = security.dir / "identities" / security.identity;
  const std::filesystem::path ca = security.dir / "ca" / "ca.pem";
  return SecurityFiles{ca, identity / "cert.pem",           identity / "key.pem",
                       ca, security.dir / "governance.p7s", identity / "permissions.p7s"};
}

ParticipantConfig readParticipantConfig(const config::YamlMap& dds) {
  ParticipantConfig config;
  config.profiles_file = fromBase(dds, dds.string("profiles_file"));
  config.profile = dds.string("profile", config.profile);
  config.domain_id = dds.integerIn("domain_id", 0, kMaxDomainId, config.domain_id);
  if (const std::optional<config::YamlMap> security = dds.optionalMap("security")) {
    config.security = readSecurity(*security);
  }
  dds.finish();
  return config;
}

ParticipantConfig parseParticipantConfig(const YAML::Node& dds, const std::string& origin,
                                         const std::filesystem::path& base_dir) {
  try {
    return readParticipantConfig(config::YamlMap::fromNode(dds, origin, "dds", base_dir));
  } catch (const config::ConfigError& error) {
    throw DdsConfigError(error.what());
  }
}

std::optional<std::string> processEnv(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  return std::string(value);
}

ParticipantConfig applyEnvironment(ParticipantConfig config, const EnvLookup& env) {
  if (const auto file = env("HRVO_DDS_PROFILES_FILE")) {
    if (file->empty()) {
      fail("environment", "HRVO_DDS_PROFILES_FILE", "must be a non-empty path", *file);
    }
    config.profiles_file = *file;
  }
  if (const auto profile = env("HRVO_DDS_PROFILE")) {
    if (profile->empty()) {
      fail("environment", "HRVO_DDS_PROFILE", "must be a non-empty profile name", *profile);
    }
    config.profile = *profile;
  }
  if (const auto domain = env("HRVO_DDS_DOMAIN")) {
    const std::optional<int> value = parseDomainId(*domain);
    if (!value) {
      fail("environment", "HRVO_DDS_DOMAIN", kDomainRule, *domain);
    }
    config.domain_id = *value;
  }
  if (const auto dir = env("HRVO_DDS_SECURITY_DIR")) {
    if (dir->empty()) {
      fail("environment", "HRVO_DDS_SECURITY_DIR", "must be a non-empty path", *dir);
    }
    config.security.dir = *dir;
    config.security.enabled = true;
  }
  if (const auto identity = env("HRVO_DDS_IDENTITY")) {
    if (!isIdentityName(*identity)) {
      fail("environment", "HRVO_DDS_IDENTITY", kIdentityRule, *identity);
    }
    config.security.identity = *identity;
  }
  if (const auto enabled = env("HRVO_DDS_SECURITY")) {
    if (*enabled != "true" && *enabled != "false") {
      fail("environment", "HRVO_DDS_SECURITY", "must be true or false", *enabled);
    }
    config.security.enabled = *enabled == "true";
  }
  if (config.security.enabled && config.security.dir.empty()) {
    throw DdsConfigError(
        "environment: HRVO_DDS_SECURITY: security is on but has no directory (set "
        "dds.security.dir or HRVO_DDS_SECURITY_DIR)");
  }
  if (config.security.enabled && config.security.identity.empty()) {
    throw DdsConfigError(
        "environment: HRVO_DDS_SECURITY: security is on but has no identity (set "
        "dds.security.identity or HRVO_DDS_IDENTITY)");
  }
  return config;
}

}  // namespace hrvo::dds
