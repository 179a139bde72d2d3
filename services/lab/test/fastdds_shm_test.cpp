// SPDX-License-Identifier: Apache-2.0
#include "fastdds_shm.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace hrvo::lab {
namespace {

// A directory laid out as Fast DDS 2.9 leaves /dev/shm (names as `fastdds shm clean` expects).
class ShmDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("hrvo_shm_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void touch(const std::string& name) { std::ofstream(dir_ / name) << "x"; }
  bool exists(const std::string& name) { return std::filesystem::exists(dir_ / name); }
  std::filesystem::path dir_;
};

TEST_F(ShmDir, RemovesUnlockedSegmentsAndPortsKeepsLockedOnes) {
  touch("fastrtps_0123456789abcdef");     // zombie segment
  touch("fastrtps_0123456789abcdef_el");
  touch("fastrtps_fedcba9876543210");     // live segment (locked below)
  touch("fastrtps_fedcba9876543210_el");
  touch("fastrtps_port7411");             // zombie port
  touch("fastrtps_port7411_el");
  touch("sem.fastrtps_port7411_mutex");
  touch("unrelated_el");                  // not Fast DDS: never touched
  const int live = ::open((dir_ / "fastrtps_fedcba9876543210_el").c_str(), O_RDONLY);
  ASSERT_GE(live, 0);
  ASSERT_EQ(::flock(live, LOCK_SH), 0);  // a live participant holds its lock file

  EXPECT_EQ(fastddsShmFiles(dir_).size(), 7u);
  EXPECT_EQ(zombieShmFiles(dir_),
            (std::set<std::string>{"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el",
                                   "fastrtps_port7411", "fastrtps_port7411_el",
                                   "sem.fastrtps_port7411_mutex"}));
  EXPECT_EQ(removeZombieShmFiles(dir_), 5);
  EXPECT_FALSE(exists("fastrtps_0123456789abcdef"));
  EXPECT_FALSE(exists("fastrtps_0123456789abcdef_el"));
  EXPECT_FALSE(exists("fastrtps_port7411"));
  EXPECT_FALSE(exists("sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(exists("fastrtps_fedcba9876543210"));
  EXPECT_TRUE(exists("fastrtps_fedcba9876543210_el"));
  EXPECT_TRUE(exists("unrelated_el"));
  ::close(live);
  EXPECT_EQ(removeZombieShmFiles(dir_), 2);  // now nobody holds it
}

// A killed listener's port, once the other participants have closed it, is left as port and
// mutex without a lock file: a zombie when no process maps or holds it open, kept while one does.
TEST_F(ShmDir, PortsWithoutALockFileAreZombiesOnlyWhenNoProcessMapsThem) {
  touch("fastrtps_port7412");             // left by a killed listener
  touch("sem.fastrtps_port7412_mutex");
  touch("fastrtps_port7413");             // still mapped by a sender (this process)
  touch("sem.fastrtps_port7413_mutex");
  touch("sem.fastrtps_port7414_mutex");   // a mutex whose port is gone
  const int fd = ::open((dir_ / "fastrtps_port7413").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  void* mapped = ::mmap(nullptr, 1, PROT_READ, MAP_SHARED, fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  ::close(fd);  // the mapping alone keeps it in use

  EXPECT_EQ(zombieShmFiles(dir_),
            (std::set<std::string>{"fastrtps_port7412", "sem.fastrtps_port7412_mutex",
                                   "sem.fastrtps_port7414_mutex"}));
  EXPECT_EQ(removeZombieShmFiles(dir_), 3);
  EXPECT_TRUE(exists("fastrtps_port7413"));
  EXPECT_TRUE(exists("sem.fastrtps_port7413_mutex"));
  ::munmap(mapped, 1);
  EXPECT_EQ(removeZombieShmFiles(dir_), 2);
}

// A run deals with its own groups only: the filter sees group names.
TEST_F(ShmDir, TheFilterChoosesGroups) {
  touch("fastrtps_port7410");
  touch("fastrtps_port7660");
  touch("fastrtps_0123456789abcdef");
  touch("fastrtps_0123456789abcdef_el");
  const auto domain_1 = [](const std::string& group) { return shmPortDomain(group) == 1; };
  EXPECT_EQ(zombieShmFiles(dir_, domain_1), std::set<std::string>{"fastrtps_port7660"});
  EXPECT_EQ(removeZombieShmFiles(dir_, domain_1), 1);
  EXPECT_TRUE(exists("fastrtps_port7410"));
  EXPECT_TRUE(exists("fastrtps_0123456789abcdef"));
}

TEST(ShmNames, GroupsAndPortDomains) {
  EXPECT_EQ(shmGroupOf("fastrtps_port7411_el"), "fastrtps_port7411");
  EXPECT_EQ(shmGroupOf("sem.fastrtps_port7411_mutex"), "fastrtps_port7411");
  EXPECT_EQ(shmGroupOf("fastrtps_0123456789abcdef"), "fastrtps_0123456789abcdef");
  // 7400 + 250 d + offset: domain 0 from 7400, domain 199 from 57150.
  EXPECT_EQ(shmPortDomain("fastrtps_port7400"), 0);
  EXPECT_EQ(shmPortDomain("fastrtps_port7649"), 0);
  EXPECT_EQ(shmPortDomain("fastrtps_port57160"), 199);
  EXPECT_EQ(shmPortDomain("fastrtps_port7399"), std::nullopt);
  EXPECT_EQ(shmPortDomain("fastrtps_port7411x"), std::nullopt);
  EXPECT_EQ(shmPortDomain("fastrtps_0123456789abcdef"), std::nullopt);
  EXPECT_EQ(shmPortDomain("fastrtps_port65400"), 232);
  EXPECT_EQ(shmPortDomain("fastrtps_port65650"), std::nullopt);  // no domain 233
}

}  // namespace
}  // namespace hrvo::lab
