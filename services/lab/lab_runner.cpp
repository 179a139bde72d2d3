// SPDX-License-Identifier: Apache-2.0
#include "lab_runner.h"

#include <poll.h>
#include <sys/inotify.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "fastdds_shm.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/config/scenario.h"
#include "hrvo/dds/dds.h"
#include "hrvo/dds/shared_memory.h"
#include "hrvo/lab/trace_figure.h"
#include "hrvo/sys/free_space.h"
#include "hrvo/sys/unique_fd.h"
#include "lab_config.h"
#include "lab_metrics.h"
#include "lab_node.h"
#include "lab_plan.h"
#include "lab_report.h"
#include "lab_staging.h"
#include "mission_loop.h"
#include "process_group.h"
#include "simulator_core.h"

namespace hrvo::lab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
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

// Every participant together: each service checks its own, but they start at once and a SIGBUS
// or a refusal halfway would leave a broken run. The profile's segment is Fast DDS's reading of
// the QoS XML, hence here and not in lab_core.
void requireSharedMemory(const dds::ParticipantConfig& dds, const simulator::CameraConfig& camera,
                         const std::map<std::string, std::vector<std::string>>& prefixes,
                         int agents) {
  const auto small = dds::sharedMemoryBytes(dds);
  if (!small) return;  // the profile uses no shared memory
  dds::ParticipantConfig frames = dds;
  frames.largest_sample_bytes = simulator::cameraFrameBytes(camera);
  const SharedMemoryNeed need =
      sharedMemoryNeed(*small, dds::sharedMemoryBytes(frames).value_or(*small), prefixes, agents);
  const auto free = sys::freeBytes(dds::kShmDir);
  if (!free) return;  // no /dev/shm: Fast DDS will say
  const std::string who = "the lab's " + std::to_string(need.participants) + " DDS participants";
  if (const auto shortage = dds::shmShortage(need.bytes, *free, who)) {
    throw std::runtime_error(*shortage);
  }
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
  [[nodiscard]] bool interrupted() const {
    bool stop = false;
    signalfd_siginfo info{};
    while (::read(fd_.get(), &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
      stop = stop || info.ssi_signo == SIGINT || info.ssi_signo == SIGTERM;
    }
    return stop;
  }

 private:
  sys::UniqueFd fd_;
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
      : options_(options),
        may_start_again_(may_start_again),
        first_start_(first_start),
        soak_(options.soak_sample_period) {}

  int run();

 private:
  void prepare();
  void startSimulator();
  void startServices();
  void waitUntilReady();
  void runMission();
  /// Updates `lab` to now (in the nodes it has: called on every DDS wake).
  void takeSnapshot(LabSnapshot& lab) const;
  void sampleMemory(double t);
  void shutdown();
  int report();

  /// Waits for any of: a signal, a DDS update, `extra_fd` readable, or `seconds`.
  /// Throws Interrupted on SIGINT/SIGTERM, RunFailed if a child died that should not have.
  void waitForEvents(double seconds, int extra_fd = -1);
  void checkChildren();
  void progress(const std::string& line) const;
  /// `argv` with the launcher's --log-level (if it was given), behind the service's prefix
  /// (LabOptions::prefixes), placeholders filled in.
  [[nodiscard]] std::vector<std::string> wrapped(const std::string& service,
                                                 const std::string& name, const std::string& id,
                                                 std::vector<std::string> argv) const;
  [[nodiscard]] RunPlan plan() const {
    return {scenario_, scenario_file_, run_dir_, lab_.dds, map_file_};
  }

  LabOptions options_;
  LabConfig lab_;
  config::Scenario scenario_;
  fs::path out_, run_dir_, config_dir_, log_dir_;
  fs::path scenario_file_;
  arena::StaticMap agent_map_;     // agentMap(): what the agents avoid
  fs::path map_file_;              // agent_map_'s file, relative to their settings; empty: none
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
  sys::UniqueFd domain_claim_;  // the domain's lock file, held for the run
  std::vector<StateSample> node_states_;
  ForeignStates foreign_states_;
  SoakRecord soak_;  // the mission's legs and time; a soak's memory and health too
};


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

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): service, instance, id, as logged.
std::vector<std::string> LabRun::wrapped(const std::string& service, const std::string& name,
                                         const std::string& id,
                                         std::vector<std::string> argv) const {
  if (options_.log_level) {
    argv.insert(argv.end(), {"--log-level", std::string(log::levelName(*options_.log_level))});
  }
  const auto prefix = options_.prefixes.find(service);
  return wrapCommand(prefix != options_.prefixes.end() ? &prefix->second : nullptr, id, name, out_,
                     std::move(argv));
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
    const auto robot =
        std::find_if(scenario_.robots.begin(), scenario_.robots.end(),
                     [id = robot_id](const config::RobotSpec& r) { return r.id == id; });
    if (robot == scenario_.robots.end() || !robot->goal_W) {
      throw config::ConfigError("--kill-agent: robot " + std::to_string(robot_id) +
                                " has no agent in " + scenario_file_.string());
    }
  }
  const LabScene scene = loadLabScene(lab_);
  requireLabScene(scenario_, scenario_file_, scene, options_.simulator_faults);
  agent_map_ = agentMap(scenario_, simulator::makeCamera(scenario_, scene.simulator.camera),
                        scene.simulator.appearance.robot_height);
  if (!agent_map_.arena) {
    // agentMap's two reasons: the view does not see the whole floor plane, or shrunk by the
    // radius it leaves a start or goal against its edge.
    progress("no arena: " + scenario_file_.string() +
             " names none, and the camera's view gives none (it does not see the whole floor, or "
             "shrunk by the robot radius it does not hold every start and goal); nothing keeps a "
             "robot that swerves inside the view");
  }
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
    ChildProcess tool = ChildProcess::start(
        {"hrvo-security", securityInitCommand(lab_.security, security_dir, scenario_), tool_log,
         {}});
    tool.wait();
    if (!tool.succeeded()) {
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
  for (const fs::path& old : earlierOutputs(out_, run_dir_)) fs::remove(old);
  simulator_template_ = loadYaml(lab_.simulator_template);
  writeFile(config_dir_ / "simulator.yaml", simulatorSettings(plan(), simulator_template_));
  writeFile(config_dir_ / "ctl.yaml", ctlSettings(plan()));
  // The simulator reads the static map from the scenario (its copy above); the agents read
  // theirs (the scenario's, or the camera's view as the arena) from one file beside their
  // settings.
  map_file_ = stageAgentMap(config_dir_, agent_map_, scenario_.name);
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
    argv.emplace_back("--endless");
  } else {
    argv.insert(argv.end(), {"--frame-truth", (run_dir_ / "frame_truth.csv").string()});
  }
  for (const std::string& fault : options_.simulator_faults) {
    argv.emplace_back("--fault");
    argv.push_back(fault);
  }
  // inotify before the start, so the ports file cannot appear unseen.
  const sys::UniqueFd inotify(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC));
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
                            {findBinary("hrvo-localization", options_.bin_dir).string(), "--config",
                             (config_dir_ / "localization.yaml").string()}),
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
    processes_.start(
        {name,
         wrapped("agent", name, id,
                 {agent_binary.string(), "--robot-id", id, "--config", settings.string()}),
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

void LabRun::takeSnapshot(LabSnapshot& lab) const {
  lab.now = Clock::now();
  lab.t = std::chrono::duration<double>(lab.now - *mission_start_).count();
  lab.simulator_running = processes_.find("simulator")->running();
  node_->copyViewsInto(lab);
}

void LabRun::runMission() {
  MissionSettings settings;
  settings.max_time = scenario_.max_time;
  settings.end_grace = lab_.startup_timeout;
  settings.progress_period = lab_.progress_period;
  settings.health_silence = lab_.health_silence;
  settings.telemetry_stale = lab_.telemetry_stale;
  settings.kill_agents = options_.kill_agents;
  settings.soak_duration = options_.soak_duration;
  settings.soak_sample_period = options_.soak_sample_period;
  MissionLoop loop(scenario_, settings);
  if (options_.soak_duration) {
    sampleMemory(0.0);
    soak_.start_health = node_->health();
  }
  LabSnapshot lab;  // one for the mission: each wake copies into the nodes of its maps
  for (;;) {
    takeSnapshot(lab);
    const MissionStep step = loop.step(lab);
    soak_.duration = lab.t;
    for (const int robot_id : step.kill_agents) {
      const std::string name = agentInstance(robot_id);
      expected_exits_.insert(name);
      processes_.find(name)->signal(SIGKILL);
      char line[96];
      std::snprintf(line, sizeof line, "[%6.1f s] fault: SIGKILL to %s", lab.t, name.c_str());
      progress(line);
    }
    for (const GoalOrder& goal : step.goals) {
      if (!node_->publishGoal(goal.robot_id, goal.goal_W.x(), goal.goal_W.y())) {
        throw RunFailed("DDS refused a Goal");
      }
    }
    if (step.sample_memory) sampleMemory(lab.t);
    if (step.progress) progress(*step.progress);
    if (step.failure) throw RunFailed(*step.failure);
    if (step.done) break;
    waitForEvents(step.wait);
    node_->clearEvents();
  }
  soak_.legs = loop.legs();
  if (options_.soak_duration) {
    sampleMemory(soak_.duration);
    soak_.final_health = node_->health();
  }
}

void LabRun::sampleMemory(double t) {
  for (const ChildProcess& child : processes_.children()) {
    if (!child.running()) continue;
    const long kb = residentKb(child.pid());
    if (kb >= 0) soak_.rss_kb[child.name()].emplace_back(t, kb);
  }
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a timeout in s, then a descriptor.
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
    if (expected_exits_.contains(child->name())) continue;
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
    return !shm_groups_before_.contains(group) || shmPortDomain(group) == domain;
  };
  // node_ is gone: the launcher holds no participant any more.
  shm_files_removed_ = removeZombieShmFiles("/dev/shm", runs_own, ShmCaller::kHoldsNoParticipant);
  shm_files_left_ = static_cast<int>(
      zombieShmFiles("/dev/shm", runs_own, ShmCaller::kHoldsNoParticipant).size());
}

int LabRun::report() {
  // Every service must have stopped cleanly on SIGTERM, except the agents killed on purpose.
  for (const ChildProcess& child : processes_.children()) {
    if (child.name() == "simulator" || expected_exits_.contains(child.name())) continue;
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
  LabMeasurements measured;
  const std::string truth = fs::exists(run_dir_ / "frame_truth.csv")
                                ? readFile(run_dir_ / "frame_truth.csv")
                                : std::string(kFrameTruthHeader) + "\n";
  const std::string truth_origin = (run_dir_ / "frame_truth.csv").string();
  measured.localization = localizationError(truth, truth_origin, node_states_);
  const std::string commands = fs::exists(run_dir_ / "commands.csv")
                                   ? readFile(run_dir_ / "commands.csv")
                                   : std::string(kCommandLogHeader) + "\n";
  // No mission frame (the run never started): no command is the mission's.
  const std::optional<WallTime> since = firstCapture(truth, truth_origin);
  measured.command_latency = commandLatency(commands, (run_dir_ / "commands.csv").string(), since);
  measured.state_latency = stateLatency(node_states_, since);
  measured.shm_files_removed = shm_files_removed_;
  measured.shm_files_left = shm_files_left_;
  measured.interrupted = interrupted_;
  measured.foreign_states = foreign_states_.count;
  for (const ChildProcess& child : processes_.children()) {
    measured.processes.push_back({child.name(), child.describe(), child.cpuTime()});
  }
  const nlohmann::ordered_json metrics =
      labMetrics(readFile(simulator_metrics), simulator_metrics.string(), measured);
  writeFile(out_ / "metrics.json", metrics.dump(2) + "\n");

  const std::vector<TraceRow> rows = [&] {
    std::ifstream trace(out_ / "trace.csv");
    return parseTraceCsv(trace, (out_ / "trace.csv").string());
  }();
  FigureOptions figure;
  figure.disc_period = lab_.figure_disc_period;
  writeTraceFigure(out_ / "trace.png", scenario_, rows, figure);

  const bool arrived = metrics.value("all_reached", false);
  const int collisions = metrics.value("collisions", 0);
  if (options_.soak_duration) {
    const nlohmann::ordered_json soak = soakReport(scenario_.name, metrics, soak_);
    writeFile(out_ / "soak.json", soak.dump(2) + "\n");
    std::printf("%shrvo-lab: wrote %s\n", soakSummary(soak).c_str(), (out_ / "soak.json").c_str());
  } else {
    std::printf("%s", missionSummary(metrics).c_str());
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
    return cli::kExitBadArguments;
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
