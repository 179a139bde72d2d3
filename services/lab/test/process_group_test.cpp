// SPDX-License-Identifier: Apache-2.0
#include "process_group.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hrvo::lab {
namespace {

class ProcessGroupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // As in hrvo-lab: SIGCHLD queues until waited for.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
    dir_ = std::filesystem::temp_directory_path() /
           ("hrvo_lab_process_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
    std::filesystem::remove_all(dir_);
  }
  std::string log(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  sigset_t old_{};
  std::filesystem::path dir_;
};

TEST_F(ProcessGroupTest, OutputGoesToTheLogAndEnvironmentIsPassed) {
  ProcessGroup group;
  ChildProcess& child = group.start({"echo", {"sh", "-c", "echo out $HRVO_TEST_VALUE; echo err >&2"},
                                     dir_ / "echo.log", {{"HRVO_TEST_VALUE", "42"}}});
  ASSERT_TRUE(group.waitAll(10.0));
  EXPECT_TRUE(child.succeeded());
  EXPECT_EQ(log("echo.log"), "out 42\nerr\n");
}

TEST_F(ProcessGroupTest, AMissingBinaryIsReportedByTheStart) {
  ProcessGroup group;
  try {
    group.start({"ghost", {"/nonexistent/hrvo-ghost"}, dir_ / "ghost.log", {}});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "ghost: cannot run /nonexistent/hrvo-ghost: No such file or directory");
  }
  EXPECT_TRUE(group.children().empty());
}

TEST_F(ProcessGroupTest, StopAllTermsThenKillsWhatIgnoresSigterm) {
  ProcessGroup group;
  // The stubborn child traps SIGTERM and tells us through a FIFO when the trap is set.
  const std::filesystem::path fifo = dir_ / "ready";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  group.start({"stubborn",
               {"sh", "-c", "trap '' TERM; echo ready > " + fifo.string() + "; while :; do sleep 1; done"},
               dir_ / "stubborn.log", {}});
  group.start({"polite", {"sleep", "60"}, dir_ / "polite.log", {}});
  {
    std::ifstream ready(fifo);  // blocks until the child opens it for writing
    std::string word;
    ready >> word;
    ASSERT_EQ(word, "ready");
  }
  const std::vector<std::string> killed = group.stopAll({"polite"}, 0.3);
  ASSERT_EQ(killed, std::vector<std::string>{"stubborn"});
  EXPECT_EQ(group.find("stubborn")->describe(), "killed by SIGKILL");
  EXPECT_EQ(group.find("polite")->describe(), "killed by SIGTERM");
  EXPECT_FALSE(group.anyRunning());
}

TEST_F(ProcessGroupTest, ReapReportsExitStatus) {
  ProcessGroup group;
  ChildProcess& child = group.start({"three", {"sh", "-c", "exit 3"}, dir_ / "three.log", {}});
  ASSERT_TRUE(group.waitAll(10.0));
  EXPECT_EQ(child.describe(), "exit status 3");
  EXPECT_FALSE(child.succeeded());
  EXPECT_EQ(describeWaitStatus(0), "exit status 0");
}

TEST_F(ProcessGroupTest, ReapedChildrenKnowTheCpuTheyUsed) {
  ProcessGroup group;
  ChildProcess& idle = group.start({"idle", {"sh", "-c", "exit 0"}, dir_ / "idle.log", {}});
  EXPECT_FALSE(idle.cpuTime());
  ASSERT_TRUE(group.waitAll(60.0));
  ASSERT_TRUE(idle.cpuTime());
}

TEST_F(ProcessGroupTest, TheGroupKillsItsChildrenWhenDestroyed) {
  pid_t pid = 0;
  {
    ProcessGroup group;
    pid = group.start({"sleeper", {"sleep", "60"}, dir_ / "sleeper.log", {}}).pid();
  }
  // Reaped by the destructor: the pid is no longer our child.
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
}

}  // namespace
}  // namespace hrvo::lab
