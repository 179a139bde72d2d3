// SPDX-License-Identifier: Apache-2.0
#include "lab_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/inotify.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "child_process.h"
#include "hrvo/serial/unique_fd.h"
#include "fastdds_shm.h"
#include "hrvo/config/scenario.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/dds.h"
#include "hrvo/dds/shared_memory.h"
#include "hrvo/lab/trace_figure.h"
#include "hrvo/world/metrics.h"
#include "hrvo/world/output_file.h"
#include "lab_config.h"
#include "lab_metrics.h"
#include "lab_node.h"
#include "lab_plan.h"

namespace hrvo::lab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  if (!world::writeFileAtomically(path, text)) {
    throw std::runtime_error(path.string() + ": cannot write file");
  }
}

/// Copies `file` to dir/name (unless it is that file) and returns the copy's path.
fs::path copyInto(const fs::path& dir, const fs::path& file, const fs::path& name) {
  const fs::path copy = dir / name;
  std::error_code error;
  if (fs::exists(copy) && fs::equivalent(file, copy, error)) return copy;
  if (!fs::copy_file(file, copy, fs::copy_options::overwrite_existing, error)) {
    throw std::runtime_error(copy.string() + ": cannot copy " + file.string() + " there: " +
                             error.message());
  }
  return copy;
}

// [byte] What a run writes at most: per robot and frame (at most 30 Hz) a trace row, a frame-truth
// row and a command-log row (~60 bytes each, measured: four_corners 1085 trace rows, 56 kB), with
// room to spare, plus logs and the figure.
std::uintmax_t resultBytes(const config::Scenario& scenario, std::optional<double> soak_duration) {
  constexpr double kMaxFrameRate = 30.0;
  constexpr double kBytesPerRobotFrame = 256.0;
  constexpr std::uintmax_t kLogsAndFigure = 32u << 20;
  const double seconds = soak_duration.value_or(scenario.max_time);
  return kLogsAndFigure + static_cast<std::uintmax_t>(static_cast<double>(scenario.robots.size()) *
                                                      seconds * kMaxFrameRate *
                                                      kBytesPerRobotFrame);
}

// A full disk found at the end would lose the mission's results: refuse before it starts. `dir`
// need not exist yet (its nearest existing parent is asked).
void requireFreeSpace(const fs::path& dir, std::uintmax_t needed) {
  fs::path existing = dir;
  while (!fs::exists(existing) && existing.has_parent_path() && existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  std::error_code error;
  const fs::space_info space = fs::space(existing, error);
  if (error) throw std::runtime_error(dir.string() + ": cannot tell its free space: " + error.message());
  if (space.available < needed) {
    throw std::runtime_error(dir.string() + ": " + std::to_string(space.available >> 20) +
                             " MiB free, the run's results need up to " +
                             std::to_string((needed + (1u << 20) - 1) >> 20) +
                             " MiB: free some space or choose another --out");
  }
}

// Every participant of the run that maps its segment in this /dev/shm, together: each service
// checks its own, but they start at once and a SIGBUS or a refusal halfway would leave a broken
// run. A service behind a --prefix wrapper may have its own /dev/shm (hrvo-netns gives each
// namespace one) and checks it itself.
void requireSharedMemory(const dds::ParticipantConfig& dds, const simulator::CameraConfig& camera,
                         const std::map<std::string, std::vector<std::string>>& prefixes,
                         int agents) {
  const auto small = dds::sharedMemoryBytes(dds);
  if (!small) return;  // the profile uses no shared memory
  dds::ParticipantConfig frames = dds;
  frames.largest_sample_bytes = simulator::cameraFrameBytes(camera);
  std::uint64_t needed = *small;  // the launcher's own
  int participants = 1;
  const auto add = [&](const std::string& service, std::uint64_t bytes, int count) {
    if (prefixes.count(service) != 0) return;
    needed += bytes * static_cast<std::uint64_t>(count);
    participants += count;
  };
  add("simulator", dds::sharedMemoryBytes(frames).value_or(*small), 1);
  add("localization", *small, 1);
  add("bridge", *small, 1);
  add("agent", *small, agents);
  const auto free = dds::freeBytes(dds::kShmDir);
  if (!free) return;  // no /dev/shm: Fast DDS will say
  const std::string who = "the lab's " + std::to_string(participants) + " DDS participants";
  if (const auto shortage = dds::shmShortage(needed, *free, who)) throw std::runtime_error(*shortage);
}

// One lab per DDS domain: a second one would hear the first's states and goals and both would
// collide. On this machine the domain is claimed with a lock file held for the run; across
// machines, a lab's participants already on the domain are found by discovery.
serial::UniqueFd claimDomain(int domain) {
  const fs::path lock_file =
      fs::temp_directory_path() / ("hrvo-lab-domain-" + std::to_string(domain) + ".lock");
  serial::UniqueFd fd(::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644));
  if (!fd) throw std::runtime_error(lock_file.string() + ": cannot open the domain's lock file");
  if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) {
    std::ifstream holder(lock_file);
    std::string pid;
    holder >> pid;
    throw std::runtime_error("domain " + std::to_string(domain) +
                             " is in use by another hrvo-lab on this machine (pid " +
                             (pid.empty() ? "?" : pid) + "): choose another --domain");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd.get(), 0) != 0 || ::write(fd.get(), pid.data(), pid.size()) < 0) {
    // The lock is what counts; the pid is only for the message.
  }
  return fd;
}

// The names the lab's own processes give their participants (agents: agent_<id>).
bool isLabParticipant(const std::string& name) {
  return name == "lab_launcher" || name == "simulator" || name == "localization" ||
         name == "bridge" || name.starts_with("agent_");
}

// [s] How long the launcher listens for another lab's participants before it starts: discovery
// on one host or LAN answers within a few hundred ms (SPDP's initial announcements).
constexpr double kDomainListen = 1.5;

void requireNoOtherLab(dds::ParticipantConfig config, int domain) {
  config.security.enabled = false;  // discovery announcements are readable without it
  const dds::Participant listener(config, "lab_preflight");
  const Clock::time_point start = Clock::now();
  while (secondsSince(start) < kDomainListen) {
    for (const std::string& name : listener.remoteParticipants()) {
      if (isLabParticipant(name)) {
        throw std::runtime_error("domain " + std::to_string(domain) +
                                 " is in use: another lab's participant '" + name +
                                 "' is on it: choose another --domain");
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling the discovery window
  }
}

YAML::Node loadYaml(const fs::path& path) {
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::Exception& error) {
    throw config::ConfigError(path.string() + ": " + error.what());
  }
}

// A service binary: in bin_dir if given, else next to hrvo-lab (installed) or in its sibling
// build directory (build/services/<service>/hrvo-<service>).
fs::path findBinary(const std::string& name, const fs::path& bin_dir) {
  std::vector<fs::path> candidates;
  if (!bin_dir.empty()) {
    candidates.push_back(bin_dir / name);
  } else {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error).parent_path();
    candidates.push_back(self / name);
    candidates.push_back(self / ".." / name.substr(std::string("hrvo-").size()) / name);
  }
  for (const fs::path& candidate : candidates) {
    if (::access(candidate.c_str(), X_OK) == 0) return fs::absolute(candidate).lexically_normal();
  }
  throw config::ConfigError(name + ": not found (looked at " + candidates.front().string() +
                            (candidates.size() > 1 ? ", " + candidates.back().string() : "") +
                            "; --bin-dir DIR names the services' directory)");
}

class SignalFd {
 public:
  SignalFd() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    fd_.reset(::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC));
    if (!fd_) throw std::runtime_error("signalfd failed");
  }
  [[nodiscard]] int fd() const { return fd_.get(); }
  /// Drains the queue; true if SIGINT or SIGTERM was among the signals.
  bool interrupted() const {
    bool stop = false;
    signalfd_siginfo info{};
    while (::read(fd_.get(), &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
      stop = stop || info.ssi_signo == SIGINT || info.ssi_signo == SIGTERM;
    }
    return stop;
  }

 private:
  serial::UniqueFd fd_;
};

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The services started but the lab never became ready (waitUntilReady).
class NotReady : public RunFailed {
 public:
  using RunFailed::RunFailed;
};

// LabRun::run(): a secured start that never became ready, to be tried again from scratch.
constexpr int kExitStartAgain = -1;
// Nice values the simulator (the world) runs below the launcher and the services.
constexpr int kWorldPriority = 10;
// Starts of a secured run at most: Fast DDS 2.9 with DDS Security now and then leaves one pair
// of endpoints unmatched for good (a bridge that never hears an agent, an agent that never hears
// the localization); measured on this machine: 5 of 24 back-to-back runs on one domain, 0 of 10
// on fresh domains. A new start makes new participants.
constexpr int kSecuredStartAttempts = 3;

class LabRun {
 public:
  /// `may_start_again`: a secured start that never gets ready returns kExitStartAgain (after
  /// stopping every process, without a report) instead of failing.
  /// `first_start`: listen for another lab on the domain (a start again would hear its own
  /// last start's participants until their leases end).
  LabRun(const LabOptions& options, bool may_start_again, bool first_start)
      : options_(options), may_start_again_(may_start_again), first_start_(first_start) {}

  int run();

 private:
  void prepare();
  void startSimulator();
  void startServices();
  void waitUntilReady();
  void runMission();
  void runSoak();
  void printProgress(double t) const;
  // Throws RunFailed if a service that published Health has gone silent (health_silence).
  void checkHealthSilence() const;
  void sampleMemory(double t);
  void writeSoakReport(const YAML::Node& metrics) const;
  void shutdown();
  int report();

  /// Waits for any of: a signal, a DDS update, `extra_fd` readable, or `seconds`.
  /// Throws Interrupted on SIGINT/SIGTERM, RunFailed if a child died that should not have.
  void waitForEvents(double seconds, int extra_fd = -1);
  void checkChildren();
  void progress(const std::string& line) const;
  /// `argv` behind the service's prefix (LabOptions::prefixes), placeholders filled in.
  [[nodiscard]] std::vector<std::string> wrapped(const std::string& service,
                                                 const std::string& name, const std::string& id,
                                                 std::vector<std::string> argv) const;
  [[nodiscard]] RunPlan plan() const { return {scenario_, scenario_file_, run_dir_, lab_.dds}; }

  LabOptions options_;
  LabConfig lab_;
  config::Scenario scenario_;
  fs::path out_, run_dir_, config_dir_, log_dir_;
  fs::path scenario_file_;
  YAML::Node simulator_template_;  // read once: its settings and its camera id and link model
  std::unique_ptr<SignalFd> signals_;
  ProcessGroup processes_;
  std::set<std::string> expected_exits_;  // planned kills
  std::unique_ptr<LabNode> node_;
  std::optional<Clock::time_point> mission_start_;
  std::vector<std::string> services_order_;  // stop order
  std::string failure_;
  bool interrupted_ = false;
  bool not_ready_ = false;
  bool may_start_again_ = false;
  bool first_start_ = true;
  int shm_files_left_ = 0;
  int shm_files_removed_ = 0;
  std::set<std::string> shm_groups_before_;  // Fast DDS SHM groups that were there before the run
  serial::UniqueFd domain_claim_;  // the domain's lock file, held for the run
  std::vector<StateSample> node_states_;
  ForeignStates foreign_states_;
  // Soak run: goals reached per robot, memory samples per process, health at the end.
  std::map<int, int> legs_;
  std::map<std::string, std::vector<std::pair<double, long>>> rss_kb_;  // (mission t, VmRSS)
  std::map<std::string, HealthView> start_health_, final_health_;
  double soak_time_ = 0.0;
};

/// The launcher's view of arrival: the robot's estimate within its goal radius of `target_W`,
/// plus 2 cm for the estimate's noise (the world judges arrival on the truth).
bool estimateReached(const RobotView& view, const config::RobotSpec& spec,
                     const Eigen::Vector2d& target_W) {
  return std::hypot(view.x - target_W.x(), view.y - target_W.y()) <= spec.goal_radius + 0.02;
}

/// VmRSS [kB] of a process, or -1 if it cannot be read (the process is gone).
long residentKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  return -1;
}

void LabRun::progress(const std::string& line) const {
  if (options_.quiet) return;
  std::printf("hrvo-lab: %s\n", line.c_str());
  std::fflush(stdout);
}

std::vector<std::string> LabRun::wrapped(const std::string& service, const std::string& name,
                                         const std::string& id,
                                         std::vector<std::string> argv) const {
  const auto prefix = options_.prefixes.find(service);
  if (prefix == options_.prefixes.end()) return argv;
  const std::pair<std::string, std::string> placeholders[] = {
      {"{id}", id}, {"{name}", name}, {"{out}", out_.string()}};
  std::vector<std::string> command;
  for (std::string word : prefix->second) {
    for (const auto& [placeholder, value] : placeholders) {
      for (std::size_t at = 0; (at = word.find(placeholder, at)) != std::string::npos;
           at += value.size()) {
        word.replace(at, placeholder.size(), value);
      }
    }
    command.push_back(word);
  }
  command.insert(command.end(), argv.begin(), argv.end());
  return command;
}

void LabRun::prepare() {
  lab_ = loadLabConfig(options_.config);
  if (options_.secure) {
    if (lab_.security.tool.empty()) {
      throw config::ConfigError(options_.config.string() +
                                ": security.tool: missing required key (--secure needs it)");
    }
    lab_.security.enabled = true;
  }
  if (options_.domain_id) lab_.dds.domain_id = *options_.domain_id;
  lab_.dds = dds::applyEnvironment(lab_.dds);
  if (options_.domain_id) lab_.dds.domain_id = *options_.domain_id;
  scenario_file_ = fs::absolute(options_.scenario);
  scenario_ = config::loadScenario(scenario_file_);
  requireLabScenario(scenario_, scenario_file_);
  for (const auto& [robot_id, at] : options_.kill_agents) {
    const auto robot = std::find_if(scenario_.robots.begin(), scenario_.robots.end(),
                                    [&](const config::RobotSpec& r) { return r.id == robot_id; });
    if (robot == scenario_.robots.end() || !robot->goal_W) {
      throw config::ConfigError("--kill-agent: robot " + std::to_string(robot_id) +
                                " has no agent in " + scenario_file_.string());
    }
  }
  const LabScene scene = loadLabScene(lab_);
  requireLabScene(scenario_, scenario_file_, scene, options_.simulator_faults);
  requireSharedMemory(lab_.dds, scene.simulator.camera, options_.prefixes,
                      static_cast<int>(std::count_if(
                          scenario_.robots.begin(), scenario_.robots.end(),
                          [](const config::RobotSpec& robot) { return robot.goal_W.has_value(); })));
  domain_claim_ = claimDomain(lab_.dds.domain_id);
  if (first_start_) requireNoOtherLab(lab_.dds, lab_.dds.domain_id);
  out_ = fs::absolute(options_.out_dir);
  run_dir_ = out_ / "run";
  config_dir_ = out_ / "config";
  log_dir_ = out_ / "logs";
  requireFreeSpace(out_, resultBytes(scenario_, options_.soak_duration));
  for (const fs::path& dir : {out_, run_dir_, config_dir_, log_dir_}) fs::create_directories(dir);
  if (lab_.security.enabled) {
    // Every process its own identity (deploy/security/hrvo-security): made under the output
    // directory unless the lab file names a lab's own; existing identities are kept.
    const fs::path security_dir = securityDir(lab_.security, out_);
    const fs::path tool_log = log_dir_ / "hrvo-security.log";
    const ChildProcess tool = ChildProcess::start(
        {"hrvo-security", securityInitCommand(lab_.security, security_dir, scenario_), tool_log,
         {}});
    int status = 0;
    if (::waitpid(tool.pid(), &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      throw std::runtime_error("hrvo-security init failed: see " + tool_log.string());
    }
    lab_.dds = securedParticipant(lab_.dds, security_dir, kLauncherIdentity);
    progress("DDS Security on: identities in " + security_dir.string());
  } else {
    // Said even with --quiet: without Security anything on the domain is obeyed silently.
    std::fprintf(stderr,
                 "hrvo-lab: DDS Security off: any participant on domain %d can read this lab, "
                 "command its robots and stop it (--secure closes it)\n",
                 lab_.dds.domain_id);
  }
  // The run's inputs go beside its outputs, so that a service needs only the output directory
  // (in a container, in a namespace) and the run can be repeated from it.
  scenario_file_ = copyInto(config_dir_, scenario_file_, "scenario.yaml");
  lab_.dds.profiles_file =
      copyInto(config_dir_, lab_.dds.profiles_file, lab_.dds.profiles_file.filename());
  // Outputs of an earlier run in the same place must not pass for this run's.
  for (const fs::path& old : {out_ / "trace.csv", out_ / "metrics.json", out_ / "trace.png",
                              run_dir_ / "ports.yaml", run_dir_ / "camera.yaml",
                              run_dir_ / "frame_truth.csv", run_dir_ / "commands.csv",
                              run_dir_ / "simulator_metrics.json"}) {
    fs::remove(old);
  }
  simulator_template_ = loadYaml(lab_.simulator_template);
  writeFile(config_dir_ / "simulator.yaml", simulatorSettings(plan(), simulator_template_));
  writeFile(config_dir_ / "ctl.yaml", ctlSettings(plan()));
  for (const std::string& file : fastddsShmFiles()) shm_groups_before_.insert(shmGroupOf(file));
}

void LabRun::startSimulator() {
  signals_ = std::make_unique<SignalFd>();
  node_ = std::make_unique<LabNode>(lab_.dds, scenario_);
  std::vector<std::string> argv = {findBinary("hrvo-simulator", options_.bin_dir).string(),
                                   "--config", (config_dir_ / "simulator.yaml").string(),
                                   "--start-on-goals",
                                   "--trace", (out_ / "trace.csv").string(),
                                   "--metrics", (run_dir_ / "simulator_metrics.json").string()};
  // A soak run measures the processes' memory: no measurement logs, which grow in memory
  // until the process exits (the frame truth here, the command log in the bridge).
  if (options_.soak_duration) {
    argv.push_back("--endless");
  } else {
    argv.insert(argv.end(), {"--frame-truth", (run_dir_ / "frame_truth.csv").string()});
  }
  for (const std::string& fault : options_.simulator_faults) {
    argv.push_back("--fault");
    argv.push_back(fault);
  }
  // inotify before the start, so the ports file cannot appear unseen.
  const serial::UniqueFd inotify(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC));
  if (!inotify) throw std::runtime_error("inotify_init1 failed");
  ::inotify_add_watch(inotify.get(), run_dir_.c_str(), IN_MOVED_TO | IN_CLOSE_WRITE);
  // The simulator is the world: in a real lab the world keeps time however busy the computers
  // are, so it gets CPU before the services under test where the launcher may give it.
  ProcessSpec world{"simulator", wrapped("simulator", "simulator", "", argv),
                    log_dir_ / "simulator.log", {}};
  world.nice_change = -kWorldPriority;
  errno = 0;
  const int launcher_nice = ::getpriority(PRIO_PROCESS, 0);
  const bool known = errno == 0;
  const ChildProcess& simulator = processes_.start(world);
  progress("started the simulator (log " + (log_dir_ / "simulator.log").string() + ")");
  if (const auto nice = simulator.niceness();
      known && nice && *nice > launcher_nice - kWorldPriority) {
    progress("the simulator runs at the launcher's CPU priority (raising it needs CAP_SYS_NICE): "
             "on a busy host the world stands still while starved");
  }
  const Clock::time_point start = Clock::now();
  while (!fs::exists(run_dir_ / "ports.yaml")) {
    if (secondsSince(start) > lab_.startup_timeout) {
      throw RunFailed("the simulator did not open its ports within " +
                      std::to_string(lab_.startup_timeout) + " s");
    }
    waitForEvents(lab_.startup_timeout, inotify.get());
    char buffer[4096];
    while (::read(inotify.get(), buffer, sizeof buffer) > 0) {
    }
  }
}

void LabRun::startServices() {
  const YAML::Node& simulator_template = simulator_template_;
  const YAML::Node camera_view = loadYaml(run_dir_ / "camera.yaml");
  const int camera_id = simulator_template["camera"] && simulator_template["camera"]["id"]
                            ? simulator_template["camera"]["id"].as<int>()
                            : 0;
  const std::string link_model = simulator_template["link"] && simulator_template["link"]["model"]
                                     ? simulator_template["link"]["model"].as<std::string>()
                                     : "create1";
  writeFile(config_dir_ / "localization.yaml",
            localizationSettings(plan(), loadYaml(lab_.localization_template), camera_view, camera_id));
  writeFile(config_dir_ / "bridge.yaml",
            bridgeSettings(plan(), loadYaml(lab_.bridge_template), link_model));
  const YAML::Node agent_template = loadYaml(lab_.agent_template);

  processes_.start({"localization",
                    wrapped("localization", "localization", "",
                            {findBinary("hrvo-localization", options_.bin_dir).string(),
                             "--config", (config_dir_ / "localization.yaml").string()}),
                    log_dir_ / "localization.log",
                    {}});
  std::vector<std::string> bridge = {findBinary("hrvo-bridge", options_.bin_dir).string(),
                                     "--config", (config_dir_ / "bridge.yaml").string()};
  if (!options_.soak_duration) {
    bridge.insert(bridge.end(), {"--command-log", (run_dir_ / "commands.csv").string()});
  }
  processes_.start({"bridge",
                    wrapped("bridge", "bridge", "", bridge),
                    log_dir_ / "bridge.log",
                    {}});
  const fs::path agent_binary = findBinary("hrvo-agent", options_.bin_dir);
  for (const config::RobotSpec& robot : scenario_.robots) {
    if (!robot.goal_W) continue;
    const std::string id = std::to_string(robot.id);
    const fs::path settings = config_dir_ / ("agent_" + id + ".yaml");
    writeFile(settings, agentSettings(plan(), agent_template, robot));
    const std::string name = agentInstance(robot.id);
    processes_.start({name,
                      wrapped("agent", name, id,
                              {agent_binary.string(), "--robot-id", id, "--config",
                               settings.string()}),
                      log_dir_ / (name + ".log"),
                      {}});
    services_order_.push_back(name);
  }
  services_order_.insert(services_order_.end(), {"bridge", "localization", "simulator"});
  if (options_.soak_duration) {
    // The robots are moving when a soak run ends: the world stops first, so that nothing
    // happens in it after the measured time.
    services_order_.pop_back();
    services_order_.insert(services_order_.begin(), "simulator");
  }
  progress("started localization, bridge and " +
           std::to_string(services_order_.size() - 3) + " agents (logs in " + log_dir_.string() +
           ")");
}

void LabRun::waitUntilReady() {
  int agents = 0;
  for (const config::RobotSpec& robot : scenario_.robots) agents += robot.goal_W ? 1 : 0;
  const Clock::time_point start = Clock::now();
  Clock::time_point last_progress = start;
  for (;;) {
    const std::string missing = node_->missing(agents + 1);
    if (missing.empty()) break;
    if (secondsSince(start) > lab_.startup_timeout) {
      throw NotReady("the lab was not ready within " + std::to_string(lab_.startup_timeout) +
                      " s; still waiting for " + missing);
    }
    if (secondsSince(last_progress) >= lab_.progress_period) {
      last_progress = Clock::now();
      progress("waiting for " + missing);
    }
    waitForEvents(lab_.progress_period);
    node_->clearEvents();
  }
  if (!node_->publishGoals()) throw RunFailed("DDS refused a Goal");
  mission_start_ = Clock::now();
  char line[128];
  std::snprintf(line, sizeof line, "ready after %.2f s: goals published, mission starts",
                secondsSince(start));
  progress(line);
}

void LabRun::printProgress(double t) const {
  const std::map<int, RobotView> robots = node_->robots();
  int arrived = 0, with_goal = 0, links_up = 0, legs = 0;
  std::uint64_t states = 0, commands = 0;
  double closest = INFINITY;
  std::string link_notes;
  for (const config::RobotSpec& a : scenario_.robots) {
    const RobotView& view = robots.at(a.id);
    states += view.states;
    for (const config::RobotSpec& b : scenario_.robots) {
      if (b.id <= a.id) continue;
      const RobotView& other = robots.at(b.id);
      closest =
          std::min(closest, std::hypot(view.x - other.x, view.y - other.y) - a.radius - b.radius);
    }
    if (!a.goal_W) continue;
    ++with_goal;
    commands += view.commands;
    // A link counts as up only on fresh telemetry: a dead bridge's last word was "up".
    const double telemetry_age = view.telemetry_arrival
                                     ? secondsSince(*view.telemetry_arrival)
                                     : std::numeric_limits<double>::infinity();
    char note[64];
    if (telemetry_age > lab_.telemetry_stale) {
      std::snprintf(note, sizeof note, "  robot %d: telemetry %.1f s old", a.id, telemetry_age);
      link_notes += note;
    } else if (view.link_state == hrvo_msgs::msg::RobotTelemetry_Constants::LINK_NOT_OBEYING) {
      std::snprintf(note, sizeof note, "  robot %d: NOT OBEYING", a.id);
      link_notes += note;
    } else if (view.link_state == hrvo_msgs::msg::RobotTelemetry_Constants::LINK_UP) {
      ++links_up;
    }
    arrived += estimateReached(view, a, *a.goal_W);
    if (legs_.count(a.id) != 0) legs += legs_.at(a.id);
  }
  char line[240];
  if (options_.soak_duration) {
    std::snprintf(line, sizeof line,
                  "[%7.1f s of %.0f] goals reached %d  closest gap %.2f m  links up %d/%d  "
                  "states %llu  commands %llu",
                  t, *options_.soak_duration, legs, closest, links_up, with_goal,
                  static_cast<unsigned long long>(states),
                  static_cast<unsigned long long>(commands));
  } else {
    std::snprintf(line, sizeof line,
                  "[%6.1f s] arrived %d/%d  closest gap %.2f m  links up %d/%d  states %llu  "
                  "commands %llu",
                  t, arrived, with_goal, closest, links_up, with_goal,
                  static_cast<unsigned long long>(states),
                  static_cast<unsigned long long>(commands));
  }
  const ForeignStates foreign = node_->foreignStates();
  if (foreign.count > 0) {
    char note[96];
    std::snprintf(note, sizeof note, "  %llu states of ids not in the lab (last: %d)",
                  static_cast<unsigned long long>(foreign.count), foreign.last_id);
    link_notes += note;
  }
  progress(line + link_notes);
}

void LabRun::checkHealthSilence() const {
  for (const auto& [instance, view] : node_->health()) {
    if (expected_exits_.count(instance) != 0) continue;
    const double silent = secondsSince(view.arrival);
    if (silent > lab_.health_silence) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "%s has published no Health for %.1f s: dead or hung (a --prefix wrapper "
                    "may hide its exit)", instance.c_str(), silent);
      throw RunFailed(line);
    }
  }
}

void LabRun::runMission() {
  if (options_.soak_duration) {
    runSoak();
    return;
  }
  Clock::time_point last_progress = Clock::now();
  std::map<int, bool> killed;
  while (processes_.find("simulator")->running()) {
    const double t = secondsSince(*mission_start_);
    for (const auto& [robot_id, at] : options_.kill_agents) {
      if (t < at || killed[robot_id]) continue;
      killed[robot_id] = true;
      const std::string name = agentInstance(robot_id);
      expected_exits_.insert(name);
      processes_.find(name)->signal(SIGKILL);
      char line[96];
      std::snprintf(line, sizeof line, "[%6.1f s] fault: SIGKILL to %s", t, name.c_str());
      progress(line);
    }
    if (t > scenario_.max_time + lab_.startup_timeout) {
      throw RunFailed("the simulator did not end the run by max_time");
    }
    checkHealthSilence();
    if (secondsSince(last_progress) >= lab_.progress_period) {
      last_progress = Clock::now();
      printProgress(t);
    }
    double next = lab_.progress_period - secondsSince(last_progress);
    for (const auto& [robot_id, at] : options_.kill_agents) {
      if (!killed[robot_id]) next = std::min(next, at - t);
    }
    waitForEvents(std::max(0.001, next));
    node_->clearEvents();
  }
}

void LabRun::sampleMemory(double t) {
  for (const ChildProcess& child : processes_.children()) {
    if (!child.running()) continue;
    const long kb = residentKb(child.pid());
    if (kb >= 0) rss_kb_[child.name()].emplace_back(t, kb);
  }
}

// Every robot shuttles between its start and its goal: on reaching one (estimateReached), it
// gets the other as its new goal. The simulator (--endless) moves the goal in the world too and
// never ends the run itself: the launcher stops it after the duration.
void LabRun::runSoak() {
  const double duration = *options_.soak_duration;
  const double progress_period = std::max(lab_.progress_period, 10.0);
  std::map<int, bool> to_goal;
  for (const config::RobotSpec& spec : scenario_.robots) {
    if (!spec.goal_W) continue;
    to_goal[spec.id] = true;
    legs_[spec.id] = 0;
  }
  sampleMemory(0.0);
  start_health_ = node_->health();
  Clock::time_point last_progress = Clock::now();
  double next_sample = options_.soak_sample_period;
  while (processes_.find("simulator")->running()) {
    const double t = secondsSince(*mission_start_);
    soak_time_ = t;
    if (t >= duration) break;
    checkHealthSilence();
    const std::map<int, RobotView> robots = node_->robots();
    for (const config::RobotSpec& spec : scenario_.robots) {
      if (!spec.goal_W) continue;
      const Eigen::Vector2d target = to_goal[spec.id] ? *spec.goal_W : spec.start_W;
      const RobotView& view = robots.at(spec.id);
      if (!estimateReached(view, spec, target)) continue;
      const Eigen::Vector2d next = to_goal[spec.id] ? spec.start_W : *spec.goal_W;
      if (!node_->publishGoal(spec.id, next.x(), next.y())) throw RunFailed("DDS refused a Goal");
      to_goal[spec.id] = !to_goal[spec.id];
      ++legs_[spec.id];
    }
    if (t >= next_sample) {
      sampleMemory(t);
      next_sample += options_.soak_sample_period;
    }
    if (secondsSince(last_progress) >= progress_period) {
      last_progress = Clock::now();
      printProgress(t);
    }
    const double wait = std::min({progress_period - secondsSince(last_progress), next_sample - t,
                                  duration - t});
    waitForEvents(std::max(0.001, wait));
    node_->clearEvents();
  }
  sampleMemory(soak_time_);
  final_health_ = node_->health();
}

void LabRun::writeSoakReport(const YAML::Node& metrics) const {
  std::ostringstream json;
  json.precision(6);
  json << "{\n  \"scenario\": " << world::jsonString(scenario_.name) << ",\n  \"duration_s\": " << soak_time_
       << ",\n  \"collisions\": " << metrics["collisions"].as<int>()
       << ",\n  \"min_clearance_m\": " << metrics["min_clearance_m"].as<double>()
       << ",\n  \"goals_reached\": {";
  int total_legs = 0;
  for (auto it = legs_.begin(); it != legs_.end(); ++it) {
    json << (it == legs_.begin() ? "" : ", ") << "\"" << it->first << "\": " << it->second;
    total_legs += it->second;
  }
  json << "},\n  \"goals_reached_total\": " << total_legs << ",\n  \"memory_kb\": {";
  // Growth is measured from the first sample after a warm-up of a tenth of the run (at least
  // one sample period): start-up allocations (DDS discovery, first frames) are not a leak.
  const double warm_up = std::max(options_.soak_sample_period, 0.1 * soak_time_);
  bool first = true;
  std::printf("hrvo-lab: soak %.0f s: %d goals reached, %d collisions, min clearance %.3f m\n",
              soak_time_, total_legs, metrics["collisions"].as<int>(),
              metrics["min_clearance_m"].as<double>());
  std::printf("hrvo-lab: %-14s %10s %10s %10s %10s %12s\n", "process", "start kB", "warm kB",
              "end kB", "max kB", "growth kB/h");
  for (const auto& [name, samples] : rss_kb_) {
    if (samples.empty()) continue;
    const auto warm = std::find_if(samples.begin(), samples.end(),
                                   [&](const auto& sample) { return sample.first >= warm_up; });
    const auto& [warm_t, warm_kb] = warm != samples.end() ? *warm : samples.back();
    const auto& [end_t, end_kb] = samples.back();
    long max_kb = 0;
    for (const auto& sample : samples) max_kb = std::max(max_kb, sample.second);
    const double growth_per_hour =
        end_t > warm_t ? 3600.0 * static_cast<double>(end_kb - warm_kb) / (end_t - warm_t) : 0.0;
    json << (first ? "\n" : ",\n") << "    \"" << name << "\": {\"start\": " << samples.front().second
         << ", \"warm\": " << warm_kb << ", \"end\": " << end_kb << ", \"max\": " << max_kb
         << ", \"growth_kb_per_hour\": " << world::jsonNumber(growth_per_hour)
         << ", \"samples\": " << samples.size() << "}";
    first = false;
    std::printf("hrvo-lab: %-14s %10ld %10ld %10ld %10ld %12.0f\n", name.c_str(),
                samples.front().second, warm_kb, end_kb, max_kb, growth_per_hour);
  }
  // Counters over the soak: the last Health minus the one at its start (start-up, before
  // every service locked on, is the lab run's business).
  json << "\n  },\n  \"health\": {";
  first = true;
  std::printf("hrvo-lab: %-14s %12s %10s %10s %10s\n", "instance", "received", "dropped", "lost",
              "deadline");
  for (const auto& [instance, last] : final_health_) {
    HealthView health = last;
    const auto start = start_health_.find(instance);
    if (start != start_health_.end()) {
      health.samples_received -= start->second.samples_received;
      health.dropped -= start->second.dropped;
      health.samples_lost -= start->second.samples_lost;
      health.deadline_misses -= start->second.deadline_misses;
    }
    json << (first ? "\n" : ",\n") << "    \"" << instance << "\": {\"service\": \""
         << health.service << "\", \"samples_received\": " << health.samples_received
         << ", \"dropped\": " << health.dropped << ", \"samples_lost\": " << health.samples_lost
         << ", \"deadline_misses\": " << health.deadline_misses << "}";
    first = false;
    std::printf("hrvo-lab: %-14s %12llu %10llu %10llu %10llu\n", instance.c_str(),
                static_cast<unsigned long long>(health.samples_received),
                static_cast<unsigned long long>(health.dropped),
                static_cast<unsigned long long>(health.samples_lost),
                static_cast<unsigned long long>(health.deadline_misses));
  }
  json << "\n  }\n}\n";
  writeFile(out_ / "soak.json", json.str());
  std::printf("hrvo-lab: wrote %s\n", (out_ / "soak.json").c_str());
}

void LabRun::waitForEvents(double seconds, int extra_fd) {
  std::vector<pollfd> fds = {{signals_->fd(), POLLIN, 0}};
  if (node_) fds.push_back({node_->eventFd(), POLLIN, 0});
  if (extra_fd >= 0) fds.push_back({extra_fd, POLLIN, 0});
  const int timeout_ms = static_cast<int>(std::ceil(std::clamp(seconds, 0.0, 3600.0) * 1000.0));
  ::poll(fds.data(), fds.size(), timeout_ms);
  if (signals_->interrupted()) throw Interrupted();
  checkChildren();
}

void LabRun::checkChildren() {
  for (ChildProcess* child : processes_.reap()) {
    // The simulator ends a run; it ends a soak run only by failing.
    if (child->name() == "simulator" && mission_start_ && !options_.soak_duration) continue;
    if (expected_exits_.count(child->name()) != 0) continue;
    throw RunFailed(child->name() + " exited unexpectedly (" + child->describe() + "); see " +
                    (log_dir_ / (child->name() + ".log")).string());
  }
}

void LabRun::shutdown() {
  const std::vector<std::string> killed = processes_.stopAll(services_order_, lab_.shutdown_timeout);
  for (const std::string& name : killed) {
    std::fprintf(stderr, "hrvo-lab: %s did not stop within %.1f s: killed\n", name.c_str(),
                 lab_.shutdown_timeout);
  }
  node_.reset();
  // Ctrl-C while the services stop: they are let finish stopping (the bridge stops the robots),
  // and the run still ends as interrupted.
  if (signals_ && signals_->interrupted()) interrupted_ = true;
  // Files of a process that was killed stay behind; a process that stopped cleanly removed its
  // own. Every process of the run has exited now: the run's files (new since it started, or
  // ports of its domain) that nobody holds are its leftovers.
  const int domain = lab_.dds.domain_id;
  const ShmGroupFilter runs_own = [&](const std::string& group) {
    return shm_groups_before_.count(group) == 0 || shmPortDomain(group) == domain;
  };
  // node_ is gone: the launcher holds no participant any more.
  shm_files_removed_ = removeZombieShmFiles("/dev/shm", runs_own, ShmCaller::kHoldsNoParticipant);
  shm_files_left_ = static_cast<int>(
      zombieShmFiles("/dev/shm", runs_own, ShmCaller::kHoldsNoParticipant).size());
}

int LabRun::report() {
  // Every service must have stopped cleanly on SIGTERM, except the agents killed on purpose.
  for (const ChildProcess& child : processes_.children()) {
    if (child.name() == "simulator" || expected_exits_.count(child.name()) != 0) continue;
    if (!child.succeeded() && failure_.empty()) {
      failure_ = child.name() + " did not stop cleanly (" + child.describe() + ")";
    }
  }
  const ChildProcess* simulator = processes_.find("simulator");
  if (!mission_start_) {
    // Nothing ran: the simulator's trace holds only the start poses, and no result may pass for
    // a mission's.
    std::error_code ignored;
    fs::remove(out_ / "trace.csv", ignored);
    std::fprintf(stderr, "hrvo-lab: the mission never started: no results written (logs in %s)\n",
                 log_dir_.c_str());
    if (shm_files_left_ > 0) {
      std::fprintf(stderr, "hrvo-lab: %d Fast DDS files of this run could not be removed from "
                   "/dev/shm\n", shm_files_left_);
    }
    return interrupted_ ? kExitInterrupted : kExitRunFailed;
  }
  const fs::path simulator_metrics = run_dir_ / "simulator_metrics.json";
  if (!fs::exists(simulator_metrics) || !fs::exists(out_ / "trace.csv")) {
    std::fprintf(stderr, "hrvo-lab: %s\n",
                 (failure_.empty() ? "the simulator wrote no metrics" : failure_).c_str());
    return interrupted_ ? kExitInterrupted : kExitRunFailed;
  }
  std::vector<std::pair<std::string, std::string>> fields;
  const std::string truth = fs::exists(run_dir_ / "frame_truth.csv")
                                ? readFile(run_dir_ / "frame_truth.csv")
                                : std::string(kFrameTruthHeader) + "\n";
  const std::string truth_origin = (run_dir_ / "frame_truth.csv").string();
  const Distribution localization = localizationError(truth, truth_origin, node_states_);
  const std::string commands = fs::exists(run_dir_ / "commands.csv")
                                   ? readFile(run_dir_ / "commands.csv")
                                   : std::string(kCommandLogHeader) + "\n";
  // No mission frame (the run never started): no command is the mission's.
  const std::int64_t first_frame = firstCaptureNs(truth, truth_origin);
  const std::int64_t since =
      first_frame > 0 ? first_frame : std::numeric_limits<std::int64_t>::max();
  const CommandLatency command_latency =
      commandLatency(commands, (run_dir_ / "commands.csv").string(), since);
  const Distribution& latency = command_latency.to_bridge;
  const Distribution state_latency = stateLatency(node_states_, since);
  fields.emplace_back("localization_error_p50_m", world::jsonNumber(localization.p50));
  fields.emplace_back("localization_error_p95_m", world::jsonNumber(localization.p95));
  fields.emplace_back("localization_error_max_m", world::jsonNumber(localization.max));
  fields.emplace_back("localization_samples", std::to_string(localization.samples));
  fields.emplace_back("state_latency_p50_ms", world::jsonNumber(1e3 * state_latency.p50));
  fields.emplace_back("state_latency_p99_ms", world::jsonNumber(1e3 * state_latency.p99));
  fields.emplace_back("command_latency_p50_ms",
                      world::jsonNumber(1e3 * command_latency.to_command.p50));
  fields.emplace_back("command_latency_p99_ms",
                      world::jsonNumber(1e3 * command_latency.to_command.p99));
  fields.emplace_back("e2e_latency_p50_ms", world::jsonNumber(1e3 * latency.p50));
  fields.emplace_back("e2e_latency_p99_ms", world::jsonNumber(1e3 * latency.p99));
  fields.emplace_back("e2e_latency_max_ms", world::jsonNumber(1e3 * latency.max));
  fields.emplace_back("latency_samples", std::to_string(latency.samples));
  fields.emplace_back("shm_zombie_files_removed", std::to_string(shm_files_removed_));
  fields.emplace_back("shm_zombie_files_left", std::to_string(shm_files_left_));
  fields.emplace_back("interrupted", interrupted_ ? "true" : "false");
  fields.emplace_back("foreign_states", std::to_string(foreign_states_.count));
  std::string processes = "{";
  for (const ChildProcess& child : processes_.children()) {
    processes += (processes.size() > 1 ? ", \"" : "\"") + child.name() + "\": \"" +
                 child.describe() + "\"";
  }
  fields.emplace_back("processes", processes + "}");
  const std::string metrics = appendJsonFields(readFile(simulator_metrics), fields);
  writeFile(out_ / "metrics.json", metrics);

  const std::vector<TraceRow> rows = [&] {
    std::ifstream trace(out_ / "trace.csv");
    return parseTraceCsv(trace, (out_ / "trace.csv").string());
  }();
  FigureOptions figure;
  figure.disc_period = lab_.figure_disc_period;
  writeTraceFigure(out_ / "trace.png", scenario_, rows, figure);

  const YAML::Node m = YAML::Load(metrics);
  const bool arrived = m["all_reached"].as<bool>();
  const int collisions = m["collisions"].as<int>();
  if (options_.soak_duration) {
    writeSoakReport(m);
  } else {
    std::printf(
        "hrvo-lab: %s: %s, %d collisions, min clearance %.3f m, makespan %.1f s, time ratio "
        "%.2f, path ratio %.3f, oscillations/robot %.2f\n"
        "hrvo-lab: localization error p50 %.1f mm, p95 %.1f mm (%zu states); end-to-end "
        "latency capture -> bridge p50 %.1f ms, p99 %.1f ms (%zu commands)\n"
        "hrvo-lab: latency stages p50 / p99: capture -> state %.1f / %.1f ms, -> agent's "
        "command %.1f / %.1f ms\n",
        scenario_.name.c_str(), arrived ? "all arrived" : "NOT all arrived", collisions,
        m["min_clearance_m"].as<double>(), m["makespan_s"].as<double>(),
        m["mean_time_ratio"].as<double>(), m["mean_path_ratio"].as<double>(),
        m["oscillations_per_robot"].as<double>(), 1e3 * localization.p50,
        1e3 * localization.p95, localization.samples, 1e3 * latency.p50, 1e3 * latency.p99,
        latency.samples, 1e3 * state_latency.p50, 1e3 * state_latency.p99,
        1e3 * command_latency.to_command.p50, 1e3 * command_latency.to_command.p99);
  }
  std::printf("hrvo-lab: wrote %s, %s, %s\n", (out_ / "trace.csv").c_str(),
              (out_ / "metrics.json").c_str(), (out_ / "trace.png").c_str());
  if (shm_files_left_ > 0) {
    std::fprintf(stderr, "hrvo-lab: %d Fast DDS files of this run could not be removed from "
                 "/dev/shm\n", shm_files_left_);
  }
  std::fflush(stdout);
  if (interrupted_) return kExitInterrupted;
  if (!failure_.empty()) {
    std::fprintf(stderr, "hrvo-lab: %s\n", failure_.c_str());
    return kExitRunFailed;
  }
  // A soak run's robots are between goals when it stops: what must hold is safety.
  const bool success = (arrived || options_.soak_duration) && collisions == 0 &&
                       simulator != nullptr && simulator->succeeded() && shm_files_left_ == 0;
  return success ? kExitSuccess : kExitRunFailed;
}

int LabRun::run() {
  try {
    prepare();
  } catch (const std::exception& error) {  // bad input, or an output directory it cannot use
    std::fprintf(stderr, "hrvo-lab: %s\n", error.what());
    return kExitBadInput;
  }
  try {
    startSimulator();
    startServices();
    waitUntilReady();
    runMission();
  } catch (const Interrupted&) {
    interrupted_ = true;
    std::fprintf(stderr, "hrvo-lab: interrupted: stopping every process\n");
  } catch (const NotReady& error) {
    failure_ = error.what();
    not_ready_ = true;
  } catch (const config::ConfigError& error) {
    failure_ = error.what();
  } catch (const std::exception& error) {
    failure_ = error.what();
  }
  if (!failure_.empty()) std::fprintf(stderr, "hrvo-lab: %s: stopping every process\n", failure_.c_str());
  if (node_) {
    node_states_ = node_->states();
    foreign_states_ = node_->foreignStates();
  }
  shutdown();
  if (not_ready_ && may_start_again_ && lab_.security.enabled) return kExitStartAgain;
  try {
    return report();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "hrvo-lab: %s\n", error.what());
    return kExitRunFailed;
  }
}

}  // namespace

int runLab(const LabOptions& options) {
  for (int attempt = 1;; ++attempt) {
    const int code = LabRun(options, attempt < kSecuredStartAttempts, attempt == 1).run();
    if (code != kExitStartAgain) return code;
    // The failed start's logs are kept beside the next one's.
    const fs::path logs = fs::absolute(options.out_dir) / "logs";
    const fs::path kept = logs.string() + ".start" + std::to_string(attempt);
    std::error_code ignored;
    fs::remove_all(kept, ignored);
    fs::rename(logs, kept, ignored);
    std::fprintf(stderr, "hrvo-lab: starting every process again (start %d of %d; the failed "
                 "start's logs are in %s)\n", attempt + 1, kSecuredStartAttempts, kept.c_str());
  }
}

}  // namespace hrvo::lab
