// SPDX-License-Identifier: Apache-2.0
// What a run checks and stages before it starts a process.
#include "lab_staging.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>
#include <stdexcept>

#include "hrvo/config/scenario.h"

namespace hrvo::lab {
namespace {

namespace fs = std::filesystem;

class StagingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hrvo_lab_staging_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(WrapCommand, FillsThePlaceholdersOfEveryWordOfThePrefix) {
  const std::vector<std::string> prefix = {"hrvo-netns",  "exec",    "--host", "{id}", "--name",
                                           "{name}-{id}", "--mount", "{out}",  "--"};
  EXPECT_EQ(
      wrapCommand(&prefix, "7", "agent_7", "/tmp/out", {"hrvo-agent", "--robot-id", "7"}),
      (std::vector<std::string>{"hrvo-netns", "exec", "--host", "7", "--name", "agent_7-7",
                                "--mount", "/tmp/out", "--", "hrvo-agent", "--robot-id", "7"}));
  EXPECT_EQ(wrapCommand(nullptr, "7", "agent_7", "/tmp/out", {"hrvo-agent"}),
            std::vector<std::string>{"hrvo-agent"});
  // A value holding a placeholder's text is not expanded again.
  const std::vector<std::string> twice = {"{name}"};
  EXPECT_EQ(wrapCommand(&twice, "", "{name}", "/o", {}), std::vector<std::string>{"{name}"});
}

TEST(SharedMemoryNeed, CountsEveryParticipantNotBehindAPrefix) {
  const SharedMemoryNeed all = sharedMemoryNeed(512, 8192, {}, 4);
  EXPECT_EQ(all.participants, 1 + 1 + 1 + 1 + 4);
  EXPECT_EQ(all.bytes, 512u * 7 + 8192u);
  // Agents in network namespaces have their own /dev/shm.
  const SharedMemoryNeed netns = sharedMemoryNeed(512, 8192, {{"agent", {"wrap"}}}, 4);
  EXPECT_EQ(netns.participants, 4);
  EXPECT_EQ(netns.bytes, 512u * 3 + 8192u);
}

TEST_F(StagingTest, NotEnoughRoomForTheResultsIsRefusedUpFront) {
  config::Scenario scenario;
  scenario.max_time = 60.0;
  scenario.robots.resize(4);
  EXPECT_GT(resultBytes(scenario, 3600.0), resultBytes(scenario, std::nullopt));
  EXPECT_NO_THROW(requireFreeSpace(dir_ / "not" / "yet", 1));
  try {
    requireFreeSpace(dir_ / "out", std::numeric_limits<std::uintmax_t>::max() / 2);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    const std::string text = error.what();
    EXPECT_EQ(text.rfind((dir_ / "out").string() + ": ", 0), 0u) << text;
    EXPECT_NE(text.find(" MiB free, the run's results need up to "), std::string::npos) << text;
    EXPECT_NE(text.find("choose another --out"), std::string::npos) << text;
  }
}

TEST(ClaimDomain, ASecondClaimOfTheSameDomainNamesTheHolder) {
  const int domain = 229;  // a domain no test uses
  sys::UniqueFd first = claimDomain(domain);
  ASSERT_TRUE(first);
  try {
    claimDomain(domain);
    FAIL() << "claimed twice";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "domain 229 is in use by another hrvo-lab on this machine (pid " +
                  std::to_string(::getpid()) + "): choose another --domain");
  }
  first.reset();
  EXPECT_TRUE(claimDomain(domain)) << "free again once released";
}

TEST_F(StagingTest, AMissingBinaryNamesWhereItLookedAndTheFlag) {
  try {
    findBinary("hrvo-nothing", dir_);
    FAIL() << "found";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), "hrvo-nothing: not found (looked at " +
                                             (dir_ / "hrvo-nothing").string() +
                                             "; --bin-dir DIR names the services' directory)");
  }
  const fs::path tool = dir_ / "hrvo-tool";
  std::ofstream(tool) << "#!/bin/sh\n";
  fs::permissions(tool, fs::perms::owner_all);
  EXPECT_EQ(findBinary("hrvo-tool", dir_), tool);
}

TEST(DefaultLabConfig, InstalledReadsTheInstalledConfigsAndTheBuildTreeTheSourceTree) {
  const fs::path source = "/src/hrvo/config/lab/lab.yaml";
  EXPECT_EQ(defaultLabConfig("/usr/local/bin", source), "/etc/hrvo/lab/lab.yaml");
  EXPECT_EQ(defaultLabConfig("/opt/hrvo/bin", source), "/opt/hrvo/etc/hrvo/lab/lab.yaml");
  EXPECT_EQ(defaultLabConfig("/src/hrvo/build/services/lab", source), source);
}

TEST_F(StagingTest, FilesAreCopiedBesideTheRunAndEarlierOutputsNamed) {
  const fs::path original = dir_ / "scenario_source.yaml";
  std::ofstream(original) << "name: x\n";
  fs::create_directories(dir_ / "config");
  const fs::path copy = copyInto(dir_ / "config", original, "scenario.yaml");
  EXPECT_EQ(readFile(copy), "name: x\n");
  EXPECT_EQ(copyInto(dir_ / "config", copy, "scenario.yaml"), copy) << "already there";
  writeFile(dir_ / "config" / "a.yaml", "a: 1\n");
  EXPECT_EQ(loadYaml(dir_ / "config" / "a.yaml")["a"].as<int>(), 1);
  EXPECT_THROW(readFile(dir_ / "missing"), std::runtime_error);
  std::ofstream(dir_ / "bad.yaml") << "a: [1\n";
  EXPECT_THROW(loadYaml(dir_ / "bad.yaml"), config::ConfigError);
  const auto outputs = earlierOutputs(dir_, dir_ / "run");
  for (const char* name : {"trace.csv", "metrics.json", "trace.png", "soak.json"}) {
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), dir_ / name), outputs.end()) << name;
  }
}

}  // namespace
}  // namespace hrvo::lab
