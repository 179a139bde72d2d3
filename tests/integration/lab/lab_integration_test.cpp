// SPDX-License-Identifier: Apache-2.0
// hrvo-lab end to end: every lab scenario through the real processes, the fault cases, Ctrl-C
// and bad input. Checks the launcher's outputs against the simulator's ground truth.

#include <gtest/gtest.h>
#include <sys/inotify.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process_group.h"
#include "hrvo/dds/dds.h"
#include "fastdds_shm.h"
#include "hrvo/config/scenario.h"
#include "hrvo/lab/trace_csv.h"

namespace hrvo::lab {
namespace {

// [m] trace.csv has positions to 5 decimals: a distance read from it is off by up to 7.1e-6 m.
constexpr double kTraceResolution = 1e-5;

namespace fs = std::filesystem;

// Concatenation without `"literal" + std::string` (GCC 12 warns falsely, -Wrestrict, on that).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

int domainFor(int offset) {
  const char* base = std::getenv("HRVO_LAB_TEST_DOMAIN_BASE");
  return (base != nullptr ? std::atoi(base) : 150) + offset;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every process whose command line mentions `needle` (the run's directory).
std::vector<std::string> processesMentioning(const std::string& needle) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = readText(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(needle) != std::string::npos) found.push_back(cat(pid, ": ", cmdline));
  }
  return found;
}

// Waits for a file to appear in a directory (inotify), watched from before the process that makes
// it starts, so that the appearance cannot be missed.
class FileWatch {
 public:
  FileWatch(const fs::path& dir, std::uint32_t events)
      : dir_(dir), fd_(::inotify_init1(IN_CLOEXEC)) {
    if (fd_ >= 0) ::inotify_add_watch(fd_, dir.c_str(), events);
  }
  ~FileWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  /// True once dir/name exists; false if the watch failed.
  [[nodiscard]] bool waitFor(const std::string& name) const {
    while (!fs::exists(dir_ / name)) {
      char buffer[4096];
      if (fd_ < 0 || ::read(fd_, buffer, sizeof buffer) <= 0) return false;
    }
    return true;
  }

 private:
  fs::path dir_;
  int fd_;
};

class LabRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    pthread_sigmask(SIG_BLOCK, &set, &old_mask_);
    out_ = fs::path(HRVO_LAB_TEST_OUT) /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(out_);
    fs::create_directories(out_);
    for (const std::string& file : fastddsShmFiles()) shm_groups_before_.insert(shmGroupOf(file));
  }
  void TearDown() override { pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr); }

  // Runs hrvo-lab to the end (as `prefix`... hrvo-lab ..., e.g. under nice); returns its exit
  // status.
  int runLab(const fs::path& scenario, int domain, const std::vector<std::string>& extra = {},
             const std::vector<std::string>& prefix = {}, double timeout = 220.0) {
    return launch("run", scenario, domain, extra, prefix, timeout);
  }

  // hrvo-lab `command` (run or soak) to the end.
  int launch(
      const std::string& command, const fs::path& scenario, int domain,
      // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): arguments after, wrapper before.
      const std::vector<std::string>& extra = {}, const std::vector<std::string>& prefix = {},
      double timeout = 220.0) {
    domain_ = domain;
    std::vector<std::string> argv = prefix;
    argv.insert(argv.end(), {HRVO_LAB_PATH, command, scenario.string(), "--out", out_.string(),
                             "--domain", std::to_string(domain)});
    argv.insert(argv.end(), extra.begin(), extra.end());
    ProcessGroup group;
    ChildProcess& lab = group.start({"hrvo-lab", argv, out_ / "hrvo-lab.log", {}});
    EXPECT_TRUE(group.waitAll(timeout)) << "hrvo-lab did not finish";
    group.stopAll({}, 5.0);
    log_ = readText(out_ / "hrvo-lab.log");
    const int status = *lab.waitStatus();
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  [[nodiscard]] YAML::Node metrics() const {
    return YAML::LoadFile((out_ / "metrics.json").string());
  }

  // Final ground-truth row of every robot.
  [[nodiscard]] std::map<int, TraceRow> finalRows() const {
    std::ifstream trace(out_ / "trace.csv");
    std::map<int, TraceRow> last;
    for (const TraceRow& row : parseTraceCsv(trace, (out_ / "trace.csv").string())) {
      last[row.id] = row;
    }
    return last;
  }

  [[nodiscard]] std::vector<TraceRow> rows() const {
    std::ifstream trace(out_ / "trace.csv");
    return parseTraceCsv(trace, (out_ / "trace.csv").string());
  }

  // The run left nothing behind: no process of it, no unused Fast DDS files (of the groups made
  // since the test began: killed processes' segments and ports included).
  void expectNothingLeft() const {
    EXPECT_EQ(processesMentioning(cat(out_.string(), "/")), std::vector<std::string>{});
    EXPECT_EQ(metrics()["shm_zombie_files_left"].as<int>(), 0);
    EXPECT_EQ(newZombieShmFiles(), std::set<std::string>{});
  }

  // Ports of other domains belong to labs that other tests run beside this one (ctest -j): one
  // that is shutting down has ports nobody holds for a moment.
  [[nodiscard]] std::set<std::string> newZombieShmFiles() const {
    return zombieShmFiles("/dev/shm", [this](const std::string& group) {
      const std::optional<int> port_domain = shmPortDomain(group);
      return !shm_groups_before_.contains(group) && (!port_domain || *port_domain == domain_);
    });
  }

  fs::path out_;
  std::string log_;
  sigset_t old_mask_{};
  std::set<std::string> shm_groups_before_;
  int domain_ = -1;  // of the last launch
};

double speedOf(const TraceRow& row) { return std::hypot(row.vx, row.vy); }

struct LabCase {
  const char* scenario;
  int domain_offset;
  const char* lab_config = HRVO_LAB_CONFIG;
  // Heading reversals per robot (metrics' oscillations_per_robot). Estimates carry noise, so a
  // lab run reverses more than an exact batch run (1 on four_corners); dense circles queue.
  // Measured on 2 loaded cores: 4-robot scenes 0.7-7.3, circle_8 5-15, circle_16 30-44.
  double max_oscillations = 15.0;
  double max_path_ratio = 1.15;  // circle_16 measured 1.07-1.11
};

void PrintTo(const LabCase& lab_case, std::ostream* out) { *out << lab_case.scenario; }

class LabScenarioTest : public LabRunTest, public ::testing::WithParamInterface<LabCase> {};

TEST_P(LabScenarioTest, AllArriveWithoutCollisionThroughTheWholePipeline) {
  const fs::path scenario = fs::path(HRVO_SCENARIO_DIR) / (std::string(GetParam().scenario) + ".yaml");
  ASSERT_EQ(runLab(scenario, domainFor(GetParam().domain_offset), {"--config", GetParam().lab_config}),
            0)
      << log_;
  const YAML::Node m = metrics();
  EXPECT_TRUE(m["all_reached"].as<bool>());
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_EQ(m["wall_collisions"].as<int>(), 0);  // nor a wall, where the scenario has some
  EXPECT_GT(m["min_clearance_m"].as<double>(), 0.0);
  // Smooth, direct paths (the paper's result): few heading reversals, little detour.
  EXPECT_LT(m["oscillations_per_robot"].as<double>(), GetParam().max_oscillations);
  EXPECT_LT(m["mean_path_ratio"].as<double>(), GetParam().max_path_ratio);
  // Localization against ground truth at the same frames.
  EXPECT_GT(m["localization_samples"].as<int>(), 100);
  EXPECT_LT(m["localization_error_p95_m"].as<double>(), 0.005);
  // Every state led to a command at the bridge, well within a camera period.
  EXPECT_GT(m["latency_samples"].as<int>(), 100);
  EXPECT_GT(m["e2e_latency_p50_ms"].as<double>(), 0.0);
  EXPECT_LT(m["e2e_latency_p50_ms"].as<double>(), 67.0);
  for (const auto& process : m["processes"]) {
    EXPECT_EQ(process.second.as<std::string>(), "exit status 0") << process.first.as<std::string>();
  }
  // Ground truth: every robot ends at its goal.
  const config::Scenario spec = config::loadScenario(scenario);
  const std::map<int, TraceRow> last = finalRows();
  for (const config::RobotSpec& robot : spec.robots) {
    if (!robot.goal_W) continue;
    ASSERT_EQ(last.count(robot.id), 1u);
    EXPECT_LE(std::hypot(last.at(robot.id).x - robot.goal_W->x(), last.at(robot.id).y - robot.goal_W->y()),
              robot.goal_radius + kTraceResolution)
        << "robot " << robot.id;
  }
  // The figure: a PNG.
  const std::string png = readText(out_ / "trace.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  expectNothingLeft();
}

INSTANTIATE_TEST_SUITE_P(Scenarios, LabScenarioTest,
                         ::testing::Values(LabCase{"four_corners", 0}, LabCase{"moving_obstacle", 1},
                                           LabCase{"four_corners_5hz", 2},
                                           LabCase{"circle_8", 3, HRVO_LAB_CONFIG, 30.0},
                                           // More than Fast DDS's default 10 instances per topic.
                                           LabCase{"circle_16", 9, HRVO_LAB_HD_CONFIG, 80.0, 1.3},
                                           // Walls and a table; eight robots queue at a door one
                                           // robot wide. Measured on 2 loaded cores (5 runs each):
                                           // lab_room 4.7-31 reversals, path ratio 1.07-1.92;
                                           // doorway 53-73, 1.34-1.60 (domains 195, 196).
                                           LabCase{"lab_room", 45, HRVO_LAB_CONFIG, 60.0, 2.5},
                                           LabCase{"doorway", 46, HRVO_LAB_CONFIG, 120.0, 2.2}),
                         [](const auto& test) { return std::string(test.param.scenario); });

// The lab starved of CPU: hrvo-lab and every process it starts at nice 10 beside busy loops at
// nice 0 (three loops on the two cores: ~7 % of a core per lab process while they all run). It
// may start late and arrive late; it must start, never collide, and stop cleanly.
struct OverloadCase {
  const char* scenario;
  int domain_offset;
  const char* lab_config;
  int spinners = 3;
  int nice = 10;
};

void PrintTo(const OverloadCase& overload, std::ostream* out) { *out << overload.scenario; }

class LabOverloadTest : public LabRunTest, public ::testing::WithParamInterface<OverloadCase> {
 protected:
  // Debian's Fast DDS 2.9 keeps its asserts, and one of them sometimes fires in a starved process
  // while the other participants leave at shutdown ("PDP.cpp:1140: ...
  // check_remote_participant_liveliness ...: Assertion `GUID_t::unknown() !=
  // remote_participant->m_guid' failed": 2 of 18 starved circle_16 runs, once in the bridge, once
  // in the localization). A library fault after the mission, not the lab's: only that abort, only
  // while the launcher was stopping the process, is let through (and recorded).
  [[nodiscard]] bool knownFastDdsShutdownAbort(const std::string& name,
                                               const std::string& end) const {
    return end == "killed by SIGABRT" &&
           log_.find(cat(name, " did not stop cleanly (killed by SIGABRT)")) != std::string::npos &&
           readText(out_ / "logs" / cat(name, ".log")).find("check_remote_participant_liveliness") !=
               std::string::npos;
  }
};

TEST_P(LabOverloadTest, AStarvedLabStartsLateAndSlowsButNeverCollides) {
  const OverloadCase& overload = GetParam();
  ProcessGroup spinners;
  for (int i = 0; i < overload.spinners; ++i) {
    spinners.start({cat("spinner_", i), {"/bin/sh", "-c", "while :; do :; done"},
                    out_ / cat("spinner_", i, ".log"), {}});
  }
  const fs::path scenario = fs::path(HRVO_SCENARIO_DIR) / (std::string(overload.scenario) + ".yaml");
  const int status =
      runLab(scenario, domainFor(overload.domain_offset), {"--config", overload.lab_config},
             {"nice", "-n", std::to_string(overload.nice)}, 560.0);
  spinners.stopAll({}, 2.0);
  ASSERT_TRUE(fs::exists(out_ / "metrics.json")) << "the mission never ran:\n" << log_;
  // 0: all arrived; 1: some did not within max_time (late is allowed, a collision is not).
  EXPECT_TRUE(status == 0 || status == 1) << log_;
  const YAML::Node m = metrics();
  EXPECT_EQ(m["collisions"].as<int>(), 0) << log_;
  EXPECT_GT(m["min_clearance_m"].as<double>(), 0.0);
  for (const auto& process : m["processes"]) {
    const auto name = process.first.as<std::string>();
    const auto end = process.second.as<std::string>();
    if (end != "exit status 0" && knownFastDdsShutdownAbort(name, end)) {
      RecordProperty("fast_dds_shutdown_abort", name);
      std::cout << name << ": Fast DDS 2.9 assertion at shutdown (known library fault)\n";
      continue;
    }
    EXPECT_EQ(end, "exit status 0") << name;
  }
  const std::string ready = log_.substr(0, log_.find("mission starts"));
  RecordProperty("ready_line", ready.substr(ready.rfind("ready after")));
  RecordProperty("all_reached", m["all_reached"].as<bool>() ? "true" : "false");
  RecordProperty("makespan_s", m["makespan_s"].as<std::string>());
  RecordProperty("e2e_p50_p99_ms", cat(m["e2e_latency_p50_ms"].as<double>(), " / ",
                                       m["e2e_latency_p99_ms"].as<double>()));
  RecordProperty("min_clearance_m", m["min_clearance_m"].as<std::string>());
  expectNothingLeft();
}

INSTANTIATE_TEST_SUITE_P(Starved, LabOverloadTest,
                         ::testing::Values(OverloadCase{"circle_8", 14, HRVO_LAB_CONFIG},
                                           OverloadCase{"circle_16", 15, HRVO_LAB_HD_CONFIG}),
                         [](const auto& test) { return std::string(test.param.scenario); });

// A short soak through the whole lab: the robots shuttle between start and goal; soak.json
// reports every process's memory and every service's Health over the soak; nothing collides.
TEST_F(LabRunTest, ASoakShuttlesTheRobotsAndReportsMemoryAndHealth) {
  // Domain 194 (offset 44): 170-179 belong to the simulator's tests.
  ASSERT_EQ(launch("soak", fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(44),
                   {"--duration", "45", "--sample-period", "5"}),
            0)
      << log_;
  const YAML::Node soak = YAML::LoadFile((out_ / "soak.json").string());
  EXPECT_EQ(soak["scenario"].as<std::string>(), "four_corners");
  EXPECT_GE(soak["duration_s"].as<double>(), 45.0);
  EXPECT_EQ(soak["collisions"].as<int>(), 0);
  EXPECT_GT(soak["min_clearance_m"].as<double>(), 0.0);
  int legs = 0;
  for (const char* robot : {"1", "2", "3", "4"}) {
    // Each robot reached its goal at least once (four_corners takes ~18 s one way).
    EXPECT_GE(soak["goals_reached"][robot].as<int>(), 1) << "robot " << robot;
    legs += soak["goals_reached"][robot].as<int>();
  }
  EXPECT_EQ(soak["goals_reached_total"].as<int>(), legs);
  for (const char* process :
       {"simulator", "localization", "bridge", "agent_1", "agent_2", "agent_3", "agent_4"}) {
    const YAML::Node memory = soak["memory_kb"][process];
    ASSERT_TRUE(memory) << process;
    EXPECT_GE(memory["samples"].as<int>(), 9) << process << ": at 0, every 5 s and at the end";
    EXPECT_GT(memory["start"].as<long>(), 1000) << process;
    EXPECT_GE(memory["max"].as<long>(), memory["end"].as<long>()) << process;
  }
  for (const char* instance : {"localization", "bridge", "agent_1", "agent_4"}) {
    EXPECT_GT(soak["health"][instance]["samples_received"].as<long>(), 0) << instance;
  }
  // A soak keeps no command log: no latency, said as null rather than 0 ms.
  const YAML::Node m = metrics();
  EXPECT_EQ(m["latency_samples"].as<int>(), 0);
  EXPECT_TRUE(m["e2e_latency_p50_ms"].IsNull());
  expectNothingLeft();
}

// A robot's tag hidden from the camera (a person's arm, glare) while the others cross where it
// stands: its agent stops it (its own state goes stale), the localization keeps publishing it
// where it was last seen, and every agent avoids the disc it could have reached since.
TEST_F(LabRunTest, AHiddenRobotIsStillAvoided) {
  ASSERT_EQ(runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(16),
                   {"--fault", "tag_hidden:1:5:4"}),
            0)
      << log_;
  const YAML::Node m = metrics();
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_GT(m["min_clearance_m"].as<double>(), 0.0);
  EXPECT_TRUE(m["all_reached"].as<bool>());
  // Robot 1 stood still while hidden, from its agent's stale_after (0.5 s) and the radio's 50 ms.
  double moving_hidden = 0.0;
  for (const TraceRow& row : rows()) {
    if (row.id == 1 && row.t > 5.75 && row.t < 9.0) moving_hidden = std::max(moving_hidden, speedOf(row));
  }
  EXPECT_LT(moving_hidden, 1e-9);
  EXPECT_NE(readText(out_ / "logs" / "localization.log").find("robot 1 unseen for"),
            std::string::npos);
  expectNothingLeft();
}

// A robot standing where two others cross, its tag hidden for 12 s while they pass: still there
// for them (grown by the 0.5 m it could have moved before its agent stopped it), they go around
// it, sliding along its grown disc.
TEST_F(LabRunTest, AHiddenStandingRobotIsGoneAround) {
  const fs::path scenario = out_ / "crossing_a_standing_robot.yaml";
  std::ofstream(scenario) << "name: crossing_a_standing_robot\n"
                             "time_step: 0.0666667\nmax_time: 40.0\nkinematics: differential_drive\n"
                             "defaults: {radius: 0.17, pref_speed: 0.25, max_speed: 0.5, "
                             "wheel_base: 0.26, goal_radius: 0.05, neighbor_dist: 5.0, "
                             "max_neighbors: 10}\n"
                             "robots:\n"
                             "  - {id: 1, start: [-1.5, 0.05, 0.0], goal: [1.5, 0.05]}\n"
                             "  - {id: 2, start: [1.5, -0.05, 3.141593], goal: [-1.5, -0.05]}\n"
                             "  - {id: 3, start: [0.0, 0.0, 1.570796], goal: [0.0, 0.0]}\n";
  ASSERT_EQ(runLab(scenario, domainFor(18), {"--fault", "tag_hidden:3:2:12"}), 0) << log_;
  const YAML::Node m = metrics();
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_GT(m["min_clearance_m"].as<double>(), 0.0);
  EXPECT_TRUE(m["all_reached"].as<bool>());
  // Robots 1 and 2 passed robot 3's place while its tag was hidden.
  bool passed_hidden = false;
  for (const TraceRow& row : rows()) {
    if (row.id != 3 && row.t > 2.5 && row.t < 14.0 && std::abs(row.x) < 0.1) passed_hidden = true;
  }
  EXPECT_TRUE(passed_hidden);
  expectNothingLeft();
}

// The moving obstacle (it does not react and keeps its velocity) hidden for 2 s while it crosses
// the robots' paths: predicted, and grown by how far it could have gone, it is still avoided.
// (Longer, its growing disc can push a robot out of the camera's view, where it is lost and
// stopped: safe, but it may not arrive until an arena keeps the robots in view.)
TEST_F(LabRunTest, AHiddenMovingObstacleIsStillAvoided) {
  const int status = runLab(fs::path(HRVO_SCENARIO_DIR) / "moving_obstacle.yaml", domainFor(17),
                            {"--fault", "tag_hidden:4:3.5:2"});
  EXPECT_EQ(status, 0) << log_;
  const YAML::Node m = metrics();
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_GT(m["min_clearance_m"].as<double>(), 0.0);
  expectNothingLeft();
}

TEST_F(LabRunTest, WithDdsSecurityEveryProcessHasItsIdentityAndAllArrive) {
  ASSERT_EQ(runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(13), {"--secure"}),
            0)
      << log_;
  const YAML::Node m = metrics();
  EXPECT_TRUE(m["all_reached"].as<bool>());
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_GT(m["latency_samples"].as<int>(), 100);
  for (const auto& process : m["processes"]) {
    EXPECT_EQ(process.second.as<std::string>(), "exit status 0") << process.first.as<std::string>();
  }
  // Each service ran with its own identity from the run's security directory.
  const std::pair<const char*, const char*> identities[] = {
      {"simulator.yaml", "simulator"}, {"localization.yaml", "localization"},
      {"bridge.yaml", "bridge"},       {"agent_1.yaml", "agent-1"}, {"agent_4.yaml", "agent-4"}};
  for (const auto& [file, identity] : identities) {
    const YAML::Node security = YAML::LoadFile((out_ / "config" / file).string())["dds"]["security"];
    ASSERT_TRUE(security) << file;
    EXPECT_TRUE(security["enabled"].as<bool>()) << file;
    EXPECT_EQ(security["identity"].as<std::string>(), identity) << file;
    EXPECT_EQ(fs::path(security["dir"].as<std::string>()), out_ / "security") << file;
    EXPECT_TRUE(fs::exists(out_ / "security" / "identities" / identity)) << identity;
  }
  expectNothingLeft();
}

// four_corners with a shorter max_time, for the runs in which a robot cannot arrive.
fs::path shortFourCorners(const fs::path& dir) {
  std::string text = readText(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml");
  const std::string key = "max_time: 60.0";
  text.replace(text.find(key), key.size(), "max_time: 25.0");
  fs::path path = dir / "four_corners_25s.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST_F(LabRunTest, AKilledAgentsRobotIsStoppedAndTheOthersStillArrive) {
  constexpr double kKillAt = 4.0;
  const int status = runLab(shortFourCorners(out_), domainFor(4),
                            {"--kill-agent", cat("2:", kKillAt)});
  EXPECT_EQ(status, 1) << log_;  // robot 2 cannot arrive
  const YAML::Node m = metrics();
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_EQ(m["processes"]["agent_2"].as<std::string>(), "killed by SIGKILL");
  EXPECT_EQ(m["processes"]["bridge"].as<std::string>(), "exit status 0");
  // Robot 2 drives until the kill, then the bridge stops it: its 3-period staleness (0.2 s) plus
  // the radio's 50 ms, plus the gap between the launcher's and the simulator's mission clocks.
  bool moved = false;
  for (const TraceRow& row : rows()) {
    if (row.id != 2) continue;
    if (row.t > 1.0 && row.t < kKillAt) moved = moved || speedOf(row) > 0.1;
    if (row.t > kKillAt + 0.6) {
      EXPECT_LT(speedOf(row), 1e-9) << "t = " << row.t;
    }
  }
  EXPECT_TRUE(moved);
  const config::Scenario spec = config::loadScenario(shortFourCorners(out_));
  const std::map<int, TraceRow> last = finalRows();
  for (const config::RobotSpec& robot : spec.robots) {
    if (robot.id == 2) continue;
    EXPECT_LE(std::hypot(last.at(robot.id).x - robot.goal_W->x(), last.at(robot.id).y - robot.goal_W->y()),
              robot.goal_radius + kTraceResolution)
        << "robot " << robot.id;
  }
  expectNothingLeft();
}

TEST_F(LabRunTest, ACameraStallStopsTheRobotsAndTheyResume) {
  ASSERT_EQ(runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(5),
                   {"--fault", "camera_stall:5:1"}),
            0)
      << log_;
  EXPECT_EQ(metrics()["collisions"].as<int>(), 0);
  // Agents stop a robot whose state is older than stale_after (0.5 s): by 5.6 s + the radio's
  // 50 ms all stand still until the camera is back at 6 s.
  double moving_in_stall = 0.0, moving_after = 0.0;
  for (const TraceRow& row : rows()) {
    if (row.t > 5.75 && row.t < 6.0) moving_in_stall = std::max(moving_in_stall, speedOf(row));
    if (row.t > 6.5 && row.t < 7.0) moving_after = std::max(moving_after, speedOf(row));
  }
  EXPECT_LT(moving_in_stall, 1e-9);
  EXPECT_GT(moving_after, 0.1);
  expectNothingLeft();
}

TEST_F(LabRunTest, ADroppedSerialLinkIsReconnectedAndTheRunContinues) {
  ASSERT_EQ(runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(6),
                   {"--fault", "link_drop:3:5:1"}),
            0)
      << log_;
  EXPECT_EQ(metrics()["collisions"].as<int>(), 0);
  EXPECT_NE(readText(out_ / "logs" / "bridge.log").find("robot 3: link lost"), std::string::npos);
  expectNothingLeft();
}

TEST_F(LabRunTest, CtrlCStopsEveryProcessAndLeavesNothingBehind) {
  const fs::path run_dir = out_ / "run";
  fs::create_directories(run_dir);
  const FileWatch watch(run_dir, IN_MOVED_TO);
  ProcessGroup group;
  ChildProcess& lab = group.start(
      {"hrvo-lab",
       {HRVO_LAB_PATH, "run", (fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml").string(),
        "--out", out_.string(), "--domain", std::to_string(domainFor(7))},
       out_ / "hrvo-lab.log",
       {}});
  // The simulator's ports file appears once it runs; then the user presses Ctrl-C.
  ASSERT_TRUE(watch.waitFor("ports.yaml"));
  lab.signal(SIGINT);
  ASSERT_TRUE(group.waitAll(30.0));
  const std::string log = readText(out_ / "hrvo-lab.log");
  EXPECT_EQ(lab.describe(), "exit status 130") << log;
  EXPECT_EQ(processesMentioning(cat(out_.string(), "/")), std::vector<std::string>{});
  EXPECT_EQ(newZombieShmFiles(), std::set<std::string>{});
  // No mission ran: no results that could pass for one.
  EXPECT_NE(log.find("the mission never started: no results written"), std::string::npos) << log;
  for (const char* result : {"metrics.json", "trace.csv", "trace.png"}) {
    EXPECT_FALSE(fs::exists(out_ / result)) << result;
  }
}

// Ctrl-C while the services stop after a finished mission still ends as interrupted (130), and
// the services still stop cleanly. The localization stops slowly here: a wrapper notes its
// SIGTERM in a file and passes it on 2 s later; the Ctrl-C follows that file.
TEST_F(LabRunTest, CtrlCWhileStoppingEndsInterrupted) {
  const fs::path wrapper = out_ / "slow_stop.sh";
  std::ofstream(wrapper) << "#!/bin/bash\n"
                         << "out=$1; shift\n"
                         << "\"$@\" & child=$!\n"
                         << "trap 'touch \"$out/stopping\"; sleep 2; kill -TERM $child' TERM\n"
                         << "wait $child; wait $child\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  const FileWatch watch(out_, IN_CREATE);
  ProcessGroup group;
  ChildProcess& lab = group.start(
      {"hrvo-lab",
       {HRVO_LAB_PATH, "run", (fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml").string(),
        "--out", out_.string(), "--domain", std::to_string(domainFor(19)), "--prefix",
        cat("localization=", wrapper.string(), " {out}")},
       out_ / "hrvo-lab.log",
       {}});
  // The launcher stops the services once the mission is over; then the user presses Ctrl-C.
  ASSERT_TRUE(watch.waitFor("stopping"));
  lab.signal(SIGINT);
  ASSERT_TRUE(group.waitAll(60.0));
  const std::string log = readText(out_ / "hrvo-lab.log");
  EXPECT_EQ(lab.describe(), "exit status 130") << log;
  // The mission ran: its results are written, and say it was interrupted.
  EXPECT_TRUE(metrics()["interrupted"].as<bool>());
  EXPECT_EQ(metrics()["processes"]["localization"].as<std::string>(), "exit status 0");
  EXPECT_EQ(processesMentioning(cat(out_.string(), "/")), std::vector<std::string>{});
}

// The bridge dies behind a --prefix wrapper that keeps running (so no SIGCHLD tells the
// launcher): its Health falls silent, and the launcher fails the run within health_silence (5 s)
// instead of printing "links up" from the bridge's last telemetry while the robots drive on.
TEST_F(LabRunTest, ADeadBridgeHiddenBehindAWrapperIsNoticed) {
  const fs::path wrapper = out_ / "hide_death.sh";
  std::ofstream(wrapper) << "#!/bin/bash\n"
                         << "log=$1; shift\n"
                         << "\"$@\" & child=$!\n"
                         << "until grep -q 'mission starts' \"$log\"; do sleep 0.1; done\n"
                         << "sleep 2; kill -KILL $child\n"
                         << "trap 'exit 0' TERM; while true; do sleep 1; done\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  const int status =
      runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(10),
             {"--prefix", cat("bridge=", wrapper.string(), " ", (out_ / "hrvo-lab.log").string())});
  EXPECT_EQ(status, 1) << log_;
  EXPECT_NE(log_.find("bridge has published no Health for"), std::string::npos) << log_;
  EXPECT_NE(log_.find("telemetry"), std::string::npos) << log_;  // the progress line said so
  EXPECT_EQ(processesMentioning(cat(out_.string(), "/")), std::vector<std::string>{});
}

// A second lab on the domain of a running one is refused before it starts anything: on the same
// machine by the domain's lock, on another (here: its own TMPDIR) by the first lab's participants
// it hears. The first lab is not disturbed.
TEST_F(LabRunTest, ASecondLabOnTheSameDomainIsRefused) {
  const int domain = domainFor(11);
  const fs::path run_dir = out_ / "first" / "run";
  fs::create_directories(run_dir);
  const FileWatch watch(run_dir, IN_MOVED_TO);
  ProcessGroup group;
  ChildProcess& first = group.start(
      {"first",
       {HRVO_LAB_PATH, "run", (fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml").string(),
        "--out", (out_ / "first").string(), "--domain", std::to_string(domain)},
       out_ / "first.log",
       {}});
  // The first lab's simulator runs (its participant is up) once its ports file appears.
  ASSERT_TRUE(watch.waitFor("ports.yaml"));
  const fs::path own_tmp = out_ / "tmp";
  fs::create_directories(own_tmp);
  for (const bool same_machine : {true, false}) {
    const fs::path second_out = out_ / (same_machine ? "second" : "third");
    ProcessGroup second_group;
    std::vector<std::pair<std::string, std::string>> env;
    if (!same_machine) env.emplace_back("TMPDIR", own_tmp.string());
    ChildProcess& second = second_group.start(
        {"second",
         {HRVO_LAB_PATH, "run", (fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml").string(),
          "--out", second_out.string(), "--domain", std::to_string(domain)},
         out_ / (same_machine ? "second.log" : "third.log"),
         env});
    ASSERT_TRUE(second_group.waitAll(30.0));
    const std::string log = readText(out_ / (same_machine ? "second.log" : "third.log"));
    EXPECT_EQ(second.describe(), "exit status 2") << log;
    const std::string expected =
        same_machine ? cat("hrvo-lab: domain ", domain, " is in use by another hrvo-lab on this machine")
                     : cat("hrvo-lab: domain ", domain, " is in use: another lab's participant '");
    EXPECT_EQ(log.rfind(expected, 0), 0U) << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_FALSE(fs::exists(second_out / "logs")) << "nothing started";
  }
  first.signal(SIGINT);
  ASSERT_TRUE(group.waitAll(30.0));
  EXPECT_EQ(first.describe(), "exit status 130");
}

// A stranger on the domain publishes RobotStates and Goals for 1024 ids the lab does not have,
// from before the lab starts until its robots have arrived (as many ids as a reader holds
// instances): the lab's own robots still get through their readers of their own. It starts, every
// robot arrives, and the strangers are counted.
TEST_F(LabRunTest, AFloodOfStrangeIdsDoesNotStopTheLab) {
  const int domain = domainFor(12);
  struct Stranger {
    explicit Stranger(int domain)
        : participant(dds::ParticipantConfig{HRVO_DDS_QOS_FILE, "hrvo_default", domain},
                      "stranger"),
          states(participant),
          goals(participant) {}
    dds::Participant participant;
    dds::Writer<hrvo_msgs::msg::RobotState> states;
    dds::Writer<hrvo_msgs::msg::Goal> goals;
  };
  std::optional<Stranger> stranger(std::in_place, domain);
  std::mutex mutex;
  std::condition_variable stopped;
  // Checked before every write: once the lab's readers are gone a reliable write may block for
  // its max_blocking_time, and 2,048 of them outlasted the test's timeout once (CI).
  std::atomic<bool> stop{false};
  // The stranger stops and leaves 10 s into the mission, well before the lab's participants do
  // (four_corners takes at least 17 s: 4.24 m at 0.25 m/s): writing on while they left
  // deadlocked Fast DDS 2.9 in this process once (a write against
  // PDP::remove_remote_participant), and an agent stopping beside the stranger once aborted in
  // Fast DDS's lease check (PDP::check_remote_participant_liveliness).
  const fs::path lab_log = out_ / "hrvo-lab.log";
  std::optional<std::chrono::steady_clock::time_point> mission_start;
  const auto flood_is_over = [&] {
    if (!mission_start && readText(lab_log).find("mission starts") != std::string::npos) {
      mission_start = std::chrono::steady_clock::now();
    }
    return mission_start &&
           std::chrono::steady_clock::now() - *mission_start > std::chrono::seconds(10);
  };
  std::thread flood([&] {
    hrvo_msgs::msg::RobotState state;
    state.radius(0.17);
    state.cooperative(true);
    hrvo_msgs::msg::Goal goal;
    goal.preferred_speed(0.25);
    std::unique_lock lock(mutex);
    while (!stop) {
      lock.unlock();
      for (std::int32_t id = 1000; id < 2024 && !stop.load(); ++id) {
        // Far from the lab (100 m away), so that they are no neighbour of anyone.
        state.robot_id(id);
        state.x(100.0 + id % 32);
        // NOLINTNEXTLINE(bugprone-integer-division): the row of a 32-wide grid, on purpose.
        state.y(100.0 + id / 32);
        state.capture_stamp(dds::nowStamp());
        state.last_seen_stamp(state.capture_stamp());
        stranger->states.write(state);
        goal.robot_id(id);
        goal.x(100.0);
        goal.y(100.0);
        goal.stamp(state.capture_stamp());
        stranger->goals.write(goal);
      }
      if (flood_is_over()) {
        stranger.reset();
        break;
      }
      lock.lock();
      stopped.wait_for(lock, std::chrono::milliseconds(500),
                       [&] { return stop.load(); });  // pacing
    }
  });
  const int status = runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domain);
  {
    const std::lock_guard lock(mutex);
    stop.store(true);
  }
  stopped.notify_all();
  flood.join();
  ASSERT_EQ(status, 0) << log_;
  const YAML::Node m = metrics();
  EXPECT_TRUE(m["all_reached"].as<bool>());
  EXPECT_EQ(m["collisions"].as<int>(), 0);
  EXPECT_GT(m["foreign_states"].as<long>(), 1024) << "the strangers were counted";
}

TEST_F(LabRunTest, BadInputExitsTwoWithOneClearLine) {
  EXPECT_EQ(runLab(out_ / "missing.yaml", domainFor(8)), 2);
  EXPECT_EQ(log_, cat("hrvo-lab: ", (out_ / "missing.yaml").string(), ": cannot open file\n"));

  const fs::path holonomic = fs::path(HRVO_SCENARIO_DIR) / "crowd_1024.yaml";
  EXPECT_EQ(runLab(holonomic, domainFor(8)), 2);
  EXPECT_EQ(log_, cat("hrvo-lab: ", holonomic.string(),
                      ": kinematics: the lab drives Create robots and needs differential_drive "
                      "(got 'holonomic')\n"));

  // The shipped lab file with one bad value, its relative paths made absolute.
  std::string lab = readText(HRVO_LAB_CONFIG);
  lab.replace(lab.find("startup_timeout: 60.0"), 21, "startup_timeout: -1");
  const std::string config_dir = cat(" ", fs::path(HRVO_LAB_CONFIG).parent_path().parent_path().string(), "/");
  for (std::size_t at; (at = lab.find(" ../")) != std::string::npos;) lab.replace(at, 4, config_dir);
  std::ofstream(out_ / "lab.yaml") << lab;
  EXPECT_EQ(runLab(fs::path(HRVO_SCENARIO_DIR) / "four_corners.yaml", domainFor(8),
                   {"--config", (out_ / "lab.yaml").string()}),
            2);
  EXPECT_EQ(log_, cat("hrvo-lab: ", (out_ / "lab.yaml").string(),
                      ": startup_timeout: must be > 0 (got '-1')\n"));
  EXPECT_FALSE(fs::exists(out_ / "metrics.json"));
}

}  // namespace
}  // namespace hrvo::lab
