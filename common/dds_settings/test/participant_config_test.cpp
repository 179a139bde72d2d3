// SPDX-License-Identifier: Apache-2.0
#include "hrvo/dds/participant_config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "hrvo/dds/error.h"

namespace hrvo::dds {
namespace {

ParticipantConfig parse(const std::string& yaml) {
  return parseParticipantConfig(YAML::Load(yaml)["dds"], "agent.yaml", "/etc/hrvo");
}

std::string parseError(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const DdsConfigError& error) {
    return error.what();
  }
  return "no error";
}

EnvLookup fakeEnv(std::map<std::string, std::string> values) {
  return [values = std::move(values)](const char* name) -> std::optional<std::string> {
    const auto found = values.find(name);
    if (found == values.end()) {
      return std::nullopt;
    }
    return found->second;
  };
}

TEST(DdsParticipantConfig, ReadsAllKeys) {
  const ParticipantConfig config =
      parse("dds: {profiles_file: qos.xml, profile: hrvo_unicast_peers, domain_id: 42}");
  EXPECT_EQ(config.profiles_file, "/etc/hrvo/qos.xml");
  EXPECT_EQ(config.profile, "hrvo_unicast_peers");
  EXPECT_EQ(config.domain_id, 42);
}

TEST(DdsParticipantConfig, DefaultsProfileAndDomain) {
  const ParticipantConfig config = parse("dds: {profiles_file: /abs/qos.xml}");
  EXPECT_EQ(config.profiles_file, "/abs/qos.xml");
  EXPECT_EQ(config.profile, "hrvo_default");
  EXPECT_EQ(config.domain_id, 0);
}

TEST(DdsParticipantConfig, RejectsUnknownKey) {
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, domain: 3}"),
            "agent.yaml: dds.domain: unknown key (got '3')");
}

TEST(DdsParticipantConfig, RejectsDomainOutOfRange) {
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, domain_id: 233}"),
            "agent.yaml: dds.domain_id: must be an integer in [0, 232] (got '233')");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, domain_id: -1}"),
            "agent.yaml: dds.domain_id: must be an integer in [0, 232] (got '-1')");
}

TEST(DdsParticipantConfig, RejectsDomainOfWrongType) {
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, domain_id: 2.5}"),
            "agent.yaml: dds.domain_id: must be an integer in [0, 232] (got '2.5')");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, domain_id: [1]}"),
            "agent.yaml: dds.domain_id: must be an integer in [0, 232] (got '[1]')");
}

TEST(DdsParticipantConfig, RequiresProfilesFile) {
  EXPECT_EQ(parseError("dds: {domain_id: 1}"),
            "agent.yaml: dds.profiles_file: missing required key");
}

TEST(DdsParticipantConfig, RejectsEmptyProfile) {
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, profile: ''}"),
            "agent.yaml: dds.profile: must not be empty");
}

TEST(DdsParticipantConfig, RejectsMissingSection) {
  EXPECT_EQ(parseError("other: 1"), "agent.yaml: dds: missing required key");
  EXPECT_EQ(parseError("dds: [1]"), "agent.yaml: dds: expected a mapping (got '[1]')");
}

TEST(DdsParticipantConfig, SecurityIsOffByDefault) {
  const ParticipantConfig config = parse("dds: {profiles_file: q.xml}");
  EXPECT_FALSE(config.security.enabled);
}

TEST(DdsParticipantConfig, ReadsSecurityRelativeToTheFile) {
  const ParticipantConfig config =
      parse("dds: {profiles_file: q.xml, security: {enabled: true, dir: sec, identity: agent-3}}");
  EXPECT_TRUE(config.security.enabled);
  EXPECT_EQ(config.security.dir, "/etc/hrvo/sec");
  EXPECT_EQ(config.security.identity, "agent-3");
  const SecurityFiles files = securityFiles(config.security);
  EXPECT_EQ(files.identity_ca, "/etc/hrvo/sec/ca/ca.pem");
  EXPECT_EQ(files.permissions_ca, "/etc/hrvo/sec/ca/ca.pem");
  EXPECT_EQ(files.identity_certificate, "/etc/hrvo/sec/identities/agent-3/cert.pem");
  EXPECT_EQ(files.private_key, "/etc/hrvo/sec/identities/agent-3/key.pem");
  EXPECT_EQ(files.governance, "/etc/hrvo/sec/governance.p7s");
  EXPECT_EQ(files.permissions, "/etc/hrvo/sec/identities/agent-3/permissions.p7s");
}

TEST(DdsParticipantConfig, SecurityOffMayKeepItsFiles) {
  const ParticipantConfig config =
      parse("dds: {profiles_file: q.xml, security: {enabled: false, dir: /s, identity: bridge}}");
  EXPECT_FALSE(config.security.enabled);
  EXPECT_EQ(config.security.dir, "/s");
}

TEST(DdsParticipantConfig, RejectsBadSecurity) {
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, security: {enabled: true, identity: a}}"),
            "agent.yaml: dds.security.dir: missing required key");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, security: {enabled: true, dir: s}}"),
            "agent.yaml: dds.security.identity: missing required key");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, security: {enabled: yes, dir: s}}"),
            "agent.yaml: dds.security.enabled: expected true or false (got 'yes')");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, security: {enabled: true, dir: s, "
                       "identity: ../ca}}"),
            "agent.yaml: dds.security.identity: must be letters, digits, '-' and '_' only (got "
            "'../ca')");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, security: {governance: g.p7s}}"),
            "agent.yaml: dds.security.governance: unknown key (got 'g.p7s')");
  EXPECT_EQ(parseError("dds: {profiles_file: q.xml, security: true}"),
            "agent.yaml: dds.security: expected a mapping (got 'true')");
}

TEST(DdsParticipantConfigEnvironment, TurnsSecurityOn) {
  const ParticipantConfig config = applyEnvironment(
      ParticipantConfig{"/a.xml", "hrvo_default", 1},
      fakeEnv({{"HRVO_DDS_SECURITY_DIR", "/etc/hrvo/security"}, {"HRVO_DDS_IDENTITY", "bridge"}}));
  EXPECT_TRUE(config.security.enabled);
  EXPECT_EQ(config.security.dir, "/etc/hrvo/security");
  EXPECT_EQ(config.security.identity, "bridge");
}

TEST(DdsParticipantConfigEnvironment, TurnsSecurityOff) {
  ParticipantConfig yaml{"/a.xml", "hrvo_default", 1};
  yaml.security = SecurityConfig{true, "/s", "bridge"};
  EXPECT_FALSE(applyEnvironment(yaml, fakeEnv({{"HRVO_DDS_SECURITY", "false"}})).security.enabled);
}

std::string envError(const std::map<std::string, std::string>& values) {
  try {
    applyEnvironment(ParticipantConfig{}, fakeEnv(values));
  } catch (const DdsConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(DdsParticipantConfigEnvironment, RejectsIncompleteSecurity) {
  EXPECT_EQ(envError({{"HRVO_DDS_SECURITY", "on"}}),
            "environment: HRVO_DDS_SECURITY: must be true or false (got 'on')");
  EXPECT_EQ(envError({{"HRVO_DDS_SECURITY", "true"}, {"HRVO_DDS_IDENTITY", "lab"}}),
            "environment: HRVO_DDS_SECURITY: security is on but has no directory (set "
            "dds.security.dir or HRVO_DDS_SECURITY_DIR)");
  EXPECT_EQ(envError({{"HRVO_DDS_SECURITY_DIR", "/s"}}),
            "environment: HRVO_DDS_SECURITY: security is on but has no identity (set "
            "dds.security.identity or HRVO_DDS_IDENTITY)");
  EXPECT_EQ(envError({{"HRVO_DDS_SECURITY_DIR", ""}}),
            "environment: HRVO_DDS_SECURITY_DIR: must be a non-empty path (got '')");
  EXPECT_EQ(envError({{"HRVO_DDS_SECURITY_DIR", "/s"}, {"HRVO_DDS_IDENTITY", "a b"}}),
            "environment: HRVO_DDS_IDENTITY: must be letters, digits, '-' and '_' only (got 'a "
            "b')");
}

TEST(DdsParticipantConfigEnvironment, OverridesEveryField) {
  const ParticipantConfig config = applyEnvironment(ParticipantConfig{"/a.xml", "hrvo_default", 1},
                                                    fakeEnv({{"HRVO_DDS_PROFILES_FILE", "/b.xml"},
                                                             {"HRVO_DDS_PROFILE", "hrvo_udp_only"},
                                                             {"HRVO_DDS_DOMAIN", "7"}}));
  EXPECT_EQ(config.profiles_file, "/b.xml");
  EXPECT_EQ(config.profile, "hrvo_udp_only");
  EXPECT_EQ(config.domain_id, 7);
}

TEST(DdsParticipantConfigEnvironment, KeepsFieldsWithoutVariables) {
  const ParticipantConfig config =
      applyEnvironment(ParticipantConfig{"/a.xml", "p", 3}, fakeEnv({}));
  EXPECT_EQ(config.profiles_file, "/a.xml");
  EXPECT_EQ(config.profile, "p");
  EXPECT_EQ(config.domain_id, 3);
}

TEST(DdsParticipantConfigEnvironment, RejectsBadDomain) {
  try {
    applyEnvironment(ParticipantConfig{}, fakeEnv({{"HRVO_DDS_DOMAIN", "12x"}}));
    FAIL() << "no error";
  } catch (const DdsConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "environment: HRVO_DDS_DOMAIN: must be an integer in [0, 232] (got '12x')");
  }
}

TEST(DdsParticipantConfigEnvironment, RejectsEmptyProfile) {
  try {
    applyEnvironment(ParticipantConfig{}, fakeEnv({{"HRVO_DDS_PROFILE", ""}}));
    FAIL() << "no error";
  } catch (const DdsConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "environment: HRVO_DDS_PROFILE: must be a non-empty profile name (got '')");
  }
}

}  // namespace
}  // namespace hrvo::dds
