// SPDX-License-Identifier: Apache-2.0
// hrvo::sys::ChildProcess on real processes (/bin/sh). Synchronisation is by waiting on the
// child or its stdout with a timeout, never by sleeping.

#include "hrvo/sys/child_process.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hrvo::sys {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// A generous bound for what a loaded machine needs to start and end /bin/sh.
constexpr auto kPatience = 30s;

ProcessSpec shell(const std::string& script) {
  ProcessSpec spec;
  spec.name = "sh";
  spec.argv = {"/bin/sh", "-c", script};
  spec.capture_stdout = true;
  return spec;
}

TEST(ChildProcess, ReportsTheExitCode) {
  ChildProcess child = ChildProcess::start(shell("exit 3"));
  EXPECT_TRUE(child.running());
  ASSERT_TRUE(child.wait(kPatience));
  EXPECT_FALSE(child.running());
  EXPECT_EQ(child.exitCode(), 3);
  EXPECT_FALSE(child.succeeded());
  EXPECT_EQ(child.describe(), "exit status 3");
  ASSERT_TRUE(child.cpuTime());
}

TEST(ChildProcess, ReadsLinesFromStdoutWithTheEnvironmentPassed) {
  ProcessSpec spec = shell("echo one $HRVO_TEST_VALUE; printf 'two\\nthree'");
  spec.environment = {{"HRVO_TEST_VALUE", "42"}};
  ChildProcess child = ChildProcess::start(spec);
  EXPECT_EQ(child.readLine(kPatience), "one 42");
  EXPECT_EQ(child.readLine(kPatience), "two");
  EXPECT_EQ(child.readLine(kPatience), std::nullopt) << "no newline: not a line";
  ASSERT_TRUE(child.wait(kPatience));
  EXPECT_TRUE(child.succeeded());
}

TEST(ChildProcess, ReadLineTimesOutOnASilentChild) {
  // One line, then nothing until it is killed.
  ChildProcess child = ChildProcess::start(shell("echo ready; exec sleep 60"));
  ASSERT_EQ(child.readLine(kPatience), "ready");
  const auto before = std::chrono::steady_clock::now();
  EXPECT_EQ(child.readLine(50ms), std::nullopt);
  EXPECT_GE(std::chrono::steady_clock::now() - before, 50ms);
  EXPECT_FALSE(child.wait(10ms)) << "still running";
  EXPECT_TRUE(child.running());
}

TEST(ChildProcess, ASignalEndsItAndIsReported) {
  ChildProcess child = ChildProcess::start(shell("echo ready; exec sleep 60"));
  ASSERT_EQ(child.readLine(kPatience), "ready");
  child.signal(SIGTERM);
  ASSERT_TRUE(child.wait(kPatience));
  EXPECT_EQ(child.describe(), "killed by SIGTERM");
  EXPECT_EQ(child.exitCode(), 128 + SIGTERM);
  EXPECT_EQ(describeWaitStatus(0), "exit status 0");
}

TEST(ChildProcess, StopKillsWhatIgnoresSigterm) {
  ChildProcess child =
      ChildProcess::start(shell("trap '' TERM; echo ready; while :; do sleep 1; done"));
  ASSERT_EQ(child.readLine(kPatience), "ready");  // the trap is set
  EXPECT_FALSE(child.stop(200ms));
  EXPECT_EQ(child.describe(), "killed by SIGKILL");
}

// What start() throws for `spec` ("" if it starts).
std::string startError(const ProcessSpec& spec) {
  try {
    ChildProcess::start(spec);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(ChildProcess, AMissingBinaryIsAnErrorNamingIt) {
  EXPECT_EQ(startError({"ghost", {"/nonexistent/hrvo-ghost"}, {}, {}}),
            "ghost: cannot run /nonexistent/hrvo-ghost: No such file or directory");
  EXPECT_EQ(startError({"", {"hrvo-no-such-tool"}, {}, {}}),
            "hrvo-no-such-tool: cannot run hrvo-no-such-tool: No such file or directory");
}

TEST(ChildProcess, OutputAndErrorsGoToTheLogFile) {
  const fs::path log = fs::temp_directory_path() /
                       ("hrvo_sys_child_" + std::to_string(::getpid()) + ".log");
  {
    ChildProcess child = ChildProcess::start(
        {"echo", {"sh", "-c", "echo out; echo err >&2"}, log, {}});
    ASSERT_TRUE(child.wait(kPatience));
    EXPECT_TRUE(child.succeeded());
  }
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "out\nerr\n");
  fs::remove(log);
}

TEST(ChildProcess, TheCpuItUsedIsKnownOnceReaped) {
  // 200,000 turns of a shell loop: ~0.7 s of CPU here, whatever the wall time under load.
  ChildProcess busy = ChildProcess::start(
      {"busy", {"bash", "-c", "i=0; while [ $i -lt 200000 ]; do i=$((i+1)); done"}, {}, {}});
  EXPECT_FALSE(busy.cpuTime());
  busy.wait();
  ASSERT_TRUE(busy.cpuTime());
  EXPECT_GT(busy.cpuTime()->user, 0.1);
  EXPECT_LT(busy.cpuTime()->user + busy.cpuTime()->system, 30.0);
}

TEST(ChildProcess, ADestroyedOrMovedFromObjectLeavesNoChild) {
  pid_t pid = 0;
  {
    ChildProcess first = ChildProcess::start(shell("exec sleep 60"));
    pid = first.pid();
    ChildProcess second = std::move(first);
    EXPECT_EQ(second.pid(), pid);
    EXPECT_TRUE(second.running());
  }
  // Killed and reaped by the destructor: the pid is no longer our child.
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
}

}  // namespace
}  // namespace hrvo::sys
