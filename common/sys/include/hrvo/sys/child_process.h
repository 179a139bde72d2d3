// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hrvo/sys/unique_fd.h"

namespace hrvo::sys {

/// [s] CPU time a process used (with the children it waited for).
struct CpuTime {
  double user = 0.0;
  double system = 0.0;
};

/// What to start: argv[0] is a path or a name looked up in PATH.
struct ProcessSpec {
  std::string name;                ///< for messages, e.g. "agent_3" (empty: argv[0])
  std::vector<std::string> argv;
  /// stdout and stderr go here (truncated). Empty: both are inherited, unless capture_stdout.
  std::filesystem::path log_file;
  std::vector<std::pair<std::string, std::string>> environment;  ///< added to the parent's
  /// Added to the parent's nice value for the child (negative: more CPU; needs CAP_SYS_NICE,
  /// without it the child keeps the parent's: see ChildProcess::niceness).
  int nice_change = 0;
  /// stdout to a pipe read with ChildProcess::readLine (stderr inherited); only without log_file.
  bool capture_stdout = false;
};

/// One child process. It gets SIGTERM if the thread that started it dies (PR_SET_PDEATHSIG),
/// stdin from /dev/null, an empty signal mask and default signal dispositions. It is reaped by
/// wait(), reap() or stop(); one still running when the object is destroyed is killed (SIGKILL)
/// and reaped. Move-only.
class ChildProcess {
 public:
  using Duration = std::chrono::steady_clock::duration;

  /// fork + execve. Safe to call with other threads running: the child only calls
  /// async-signal-safe functions before exec.
  /// @throws std::runtime_error naming the process and the reason (e.g. the binary is missing:
  /// "NAME: cannot run PATH: No such file or directory", the exec error passed back through a
  /// close-on-exec pipe).
  static ChildProcess start(const ProcessSpec& spec);

  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool running() const { return pid_ > 0 && !wait_status_; }
  /// Sends `signal` if still running (not yet reaped).
  void signal(int signal) const;

  /// Reaps the child if it has exited, without blocking; true if it has (now or before).
  bool reap();
  /// Waits up to `timeout` for the child to exit and reaps it; true if it has exited.
  bool wait(Duration timeout);
  /// Waits as long as it takes for the child to exit, and reaps it.
  void wait();
  /// SIGTERM, up to `grace` for it to exit, then SIGKILL and reap. True if it exited within
  /// `grace` (or had before).
  bool stop(Duration grace);

  /// Waits up to `timeout` for the next line on the child's stdout (without the newline);
  /// nothing on timeout or once the child closed its stdout. Needs capture_stdout.
  std::optional<std::string> readLine(Duration timeout);

  /// The raw waitpid status once reaped.
  [[nodiscard]] const std::optional<int>& waitStatus() const { return wait_status_; }
  /// Once reaped: the exit status, or 128 + the signal that killed it (as a shell reports it).
  [[nodiscard]] std::optional<int> exitCode() const;
  /// True if it exited by itself with status 0.
  [[nodiscard]] bool succeeded() const;
  /// "running", "exit status 2", "killed by SIGKILL".
  [[nodiscard]] std::string describe() const;
  /// The child's nice value now (nullopt once it has exited).
  [[nodiscard]] std::optional<int> niceness() const;
  /// What it used, once reaped (a wrapper such as `podman run` counts only itself).
  [[nodiscard]] const std::optional<CpuTime>& cpuTime() const { return cpu_; }

 private:
  ChildProcess(std::string name, pid_t pid, UniqueFd pidfd, UniqueFd stdout_fd)
      : name_(std::move(name)), pid_(pid), pidfd_(std::move(pidfd)),
        stdout_fd_(std::move(stdout_fd)) {}
  // wait4 on the child with `options`; true if it was reaped.
  bool waitFor(int options);

  std::string name_;
  pid_t pid_ = -1;
  UniqueFd pidfd_;      // readable once the child exited
  UniqueFd stdout_fd_;  // the read end of its stdout with capture_stdout
  std::string buffer_;  // read from stdout_fd_, not yet returned as a line
  std::optional<int> wait_status_;
  std::optional<CpuTime> cpu_;
};

/// "exit status N" or "killed by SIGX" for a waitpid status.
std::string describeWaitStatus(int wait_status);

}  // namespace hrvo::sys
