// SPDX-License-Identifier: Apache-2.0
// hrvo::sys: descriptor ownership, the atomic output file, free space and the install layout.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hrvo/sys/free_space.h"
#include "hrvo/sys/install_layout.h"
#include "hrvo/sys/output_file.h"
#include "hrvo/sys/unique_fd.h"

namespace hrvo::sys {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh directory under the temporary directory, removed at the end of the test.
class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hrvo_sys_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

TEST(UniqueFd, MoveTransfersOwnership) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  UniqueFd a(fds[0]);
  UniqueFd b(std::move(a));
  EXPECT_FALSE(a.valid());  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(b.get(), fds[0]);
  UniqueFd c(fds[1]);
  c = std::move(b);
  EXPECT_EQ(c.get(), fds[0]);
  EXPECT_EQ(fcntl(fds[1], F_GETFD), -1);  // closed by the assignment
}

TEST_F(OutputFile, ReplacesTheFileAndLeavesNoPartialOne) {
  const fs::path path = dir_ / "metrics.json";
  ASSERT_TRUE(writeFileAtomically(path, "old\n"));
  ASSERT_TRUE(writeFileAtomically(path, "new\n"));
  EXPECT_EQ(contents(path), "new\n");
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST_F(OutputFile, FailsWithoutTouchingAnythingWhenTheDirectoryIsMissing) {
  const fs::path path = dir_ / "missing" / "trace.csv";
  EXPECT_FALSE(writeFileAtomically(path, "t,id\n"));
  EXPECT_FALSE(fs::exists(path));
}

TEST(FreeSpace, OfADirectoryAndNothingForNoDirectory) {
  const auto free = freeBytes(::testing::TempDir());
  ASSERT_TRUE(free);
  EXPECT_GT(*free, 0u);
  EXPECT_FALSE(freeBytes("/no/such/directory/here"));
  std::error_code why;
  EXPECT_FALSE(freeBytes("/no/such/directory/here", &why));
  EXPECT_EQ(why, std::errc::no_such_file_or_directory) << why.message();
}

TEST(InstallLayout, InstalledConfigsAreInEtcHrvoOrUnderThePrefixAndNoneInTheBuildTree) {
  EXPECT_EQ(installedConfigDir("/usr/local/bin"), fs::path("/etc/hrvo"));
  EXPECT_EQ(installedConfigDir("/usr/bin/"), fs::path("/etc/hrvo"));
  EXPECT_EQ(installedConfigDir("/opt/hrvo/bin"), fs::path("/opt/hrvo/etc/hrvo"));
  EXPECT_EQ(installedConfigDir("/src/hrvo/build/services/lab"), std::nullopt);
  EXPECT_EQ(installedConfigDir(""), std::nullopt) << "/proc/self/exe unreadable";
  EXPECT_FALSE(executableDirectory().empty());
}

}  // namespace
}  // namespace hrvo::sys
