// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace hrvo::lab {

/// [s] CPU time a process used (with the children it waited for).
struct CpuTime {
  double user = 0.0;
  double system = 0.0;
};

/// What to start: argv[0] is a path or a name looked up in PATH.
struct ProcessSpec {
  std::string name;                ///< for messages, e.g. "agent_3"
  std::vector<std::string> argv;
  std::filesystem::path log_file;  ///< stdout and stderr (truncated); stdin is /dev/null
  std::vector<std::pair<std::string, std::string>> environment;  ///< added to the launcher's
  /// Added to the launcher's nice value for the child (negative: more CPU; needs CAP_SYS_NICE,
  /// without it the child keeps the launcher's: see ChildProcess::niceness).
  int nice_change = 0;
};

/// One child of the launcher. The child gets SIGTERM if the launcher dies (PR_SET_PDEATHSIG), an
/// empty signal mask and default signal dispositions. Reaping is the owner's job (waitpid on
/// SIGCHLD, wait4), reported back with setExited().
class ChildProcess {
 public:
  /// fork + execve. Safe to call with other threads running: the child only calls
  /// async-signal-safe functions before exec.
  /// @throws std::runtime_error naming the process and the reason (e.g. the binary is missing:
  /// the exec error is passed back through a close-on-exec pipe).
  static ChildProcess start(const ProcessSpec& spec);

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool running() const { return !wait_status_; }
  /// Sends `signal` if still running.
  void signal(int signal) const;
  void setExited(int wait_status, const CpuTime& cpu) {
    wait_status_ = wait_status;
    cpu_ = cpu;
  }
  /// The raw waitpid status once exited.
  [[nodiscard]] const std::optional<int>& waitStatus() const { return wait_status_; }
  /// True if it exited by itself with status 0.
  [[nodiscard]] bool succeeded() const;
  /// "running", "exit status 2", "killed by SIGKILL".
  [[nodiscard]] std::string describe() const;
  /// The child's nice value now (nullopt once it has exited).
  [[nodiscard]] std::optional<int> niceness() const;
  /// What it used, once exited (a wrapper such as `podman run` counts only itself).
  [[nodiscard]] const std::optional<CpuTime>& cpuTime() const { return cpu_; }

 private:
  ChildProcess(std::string name, pid_t pid) : name_(std::move(name)), pid_(pid) {}

  std::string name_;
  pid_t pid_ = -1;
  std::optional<int> wait_status_;
  std::optional<CpuTime> cpu_;
};

/// The launcher's children. The caller blocks SIGCHLD (so it queues until waited for).
class ProcessGroup {
 public:
  ProcessGroup() = default;
  /// Kills (SIGKILL) and reaps whatever still runs: no child outlives the group.
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// @throws std::runtime_error (see ChildProcess::start)
  ChildProcess& start(const ProcessSpec& spec);
  /// Reaps every exited child without blocking; returns the ones that exited now.
  std::vector<ChildProcess*> reap();
  /// SIGTERM to every running child in `order` of names first (then the rest), waits up to
  /// `grace` for all to exit, then SIGKILL. Returns the names that had to be killed.
  std::vector<std::string> stopAll(const std::vector<std::string>& order, double grace);
  /// Waits up to `seconds` for every child to exit by itself; true if all did.
  bool waitAll(double seconds);
  [[nodiscard]] bool anyRunning() const;
  [[nodiscard]] ChildProcess* find(const std::string& name);
  [[nodiscard]] const ChildProcess* find(const std::string& name) const;
  [[nodiscard]] const std::deque<ChildProcess>& children() const { return children_; }

 private:
  // Waits for SIGCHLD up to `seconds` (returns early on one).
  static void waitForChild(double seconds);

  std::deque<ChildProcess> children_;  // deque: references stay valid
};

/// "exit status N" or "killed by SIGX" for a waitpid status.
std::string describeWaitStatus(int wait_status);

}  // namespace hrvo::lab
