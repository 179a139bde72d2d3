// SPDX-License-Identifier: Apache-2.0
#include "child_process.h"

#include <algorithm>
#include <utility>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace hrvo::lab {
namespace {

// argv[0] as execve needs it: names without a slash are looked up in PATH (in the parent,
// since the child may only do async-signal-safe things).
std::string resolveExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string candidate = dirs.substr(begin, end - begin) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return name;  // execve fails with ENOENT and the parent says so
}

}  // namespace

ChildProcess ChildProcess::start(const ProcessSpec& spec) {
  if (spec.argv.empty()) throw std::runtime_error(spec.name + ": nothing to run");
  const std::string executable = resolveExecutable(spec.argv.front());
  std::vector<char*> argv;
  for (const std::string& arg : spec.argv) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const auto& [name, value] : spec.environment) overridden = overridden || name == key;
    if (!overridden) env_strings.push_back(entry);
  }
  for (const auto& [name, value] : spec.environment) env_strings.push_back(name + "=" + value);
  std::vector<char*> envp;
  for (std::string& entry : env_strings) envp.push_back(entry.data());
  envp.push_back(nullptr);

  const int log_fd = ::open(spec.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    throw std::runtime_error(spec.name + ": cannot open log " + spec.log_file.string() + ": " +
                             std::strerror(errno));
  }
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw std::runtime_error(spec.name + ": pipe: " + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  errno = 0;
  const int launcher_nice = ::getpriority(PRIO_PROCESS, 0);
  const int child_nice = errno == 0 ? launcher_nice + spec.nice_change : launcher_nice;
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(log_fd);
    ::close(error_pipe[0]);
    ::close(error_pipe[1]);
    throw std::runtime_error(spec.name + ": fork: " + std::strerror(error));
  }
  if (pid == 0) {
    // Child: async-signal-safe calls only.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the launcher died before prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGPIPE, SIG_DFL);
    // Failing (no CAP_SYS_NICE for a lower value) leaves the launcher's: the caller checks.
    if (spec.nice_change != 0) ::setpriority(PRIO_PROCESS, 0, child_nice);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execve(executable.c_str(), argv.data(), envp.data());
    const int error = errno;
    [[maybe_unused]] const ssize_t n = ::write(error_pipe[1], &error, sizeof error);
    ::_exit(127);
  }
  ::close(log_fd);
  ::close(error_pipe[1]);
  int exec_error = 0;
  ssize_t n;
  do {
    n = ::read(error_pipe[0], &exec_error, sizeof exec_error);
  } while (n < 0 && errno == EINTR);
  ::close(error_pipe[0]);
  ChildProcess child(spec.name, pid);
  if (n == static_cast<ssize_t>(sizeof exec_error)) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    throw std::runtime_error(spec.name + ": cannot run " + executable + ": " +
                             std::strerror(exec_error));
  }
  return child;
}

void ChildProcess::signal(int signal) const {
  if (running()) ::kill(pid_, signal);
}

bool ChildProcess::succeeded() const {
  return wait_status_ && WIFEXITED(*wait_status_) && WEXITSTATUS(*wait_status_) == 0;
}

std::optional<int> ChildProcess::niceness() const {
  if (!running()) return std::nullopt;
  errno = 0;
  const int value = ::getpriority(PRIO_PROCESS, static_cast<id_t>(pid_));
  if (errno != 0) return std::nullopt;
  return value;
}

std::string ChildProcess::describe() const {
  return wait_status_ ? describeWaitStatus(*wait_status_) : "running";
}

namespace {

// wait4 for `pid` (-1: any child) with `options`; the pid reaped (0 or -1: none) and its
// status and CPU time.
pid_t waitForExit(pid_t pid, int options, int& status, CpuTime& cpu) {
  rusage usage{};
  const pid_t reaped = ::wait4(pid, &status, options, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  cpu = {seconds(usage.ru_utime), seconds(usage.ru_stime)};
  return reaped;
}

// SIGKILL and reap.
void killAndReap(ChildProcess& child) {
  ::kill(child.pid(), SIGKILL);
  int status = 0;
  CpuTime cpu;
  waitForExit(child.pid(), 0, status, cpu);
  child.setExited(status, cpu);
}

}  // namespace

ProcessGroup::~ProcessGroup() {
  for (ChildProcess& child : children_) {
    if (child.running()) killAndReap(child);
  }
}

ChildProcess& ProcessGroup::start(const ProcessSpec& spec) {
  children_.push_back(ChildProcess::start(spec));
  return children_.back();
}

std::vector<ChildProcess*> ProcessGroup::reap() {
  std::vector<ChildProcess*> exited;
  for (;;) {
    int status = 0;
    CpuTime cpu;
    const pid_t pid = waitForExit(-1, WNOHANG, status, cpu);
    if (pid <= 0) break;
    for (ChildProcess& child : children_) {
      if (child.pid() == pid && child.running()) {
        child.setExited(status, cpu);
        exited.push_back(&child);
      }
    }
  }
  return exited;
}

bool ProcessGroup::anyRunning() const {
  for (const ChildProcess& child : children_) {
    if (child.running()) return true;
  }
  return false;
}

ChildProcess* ProcessGroup::find(const std::string& name) {
  return const_cast<ChildProcess*>(std::as_const(*this).find(name));
}

const ChildProcess* ProcessGroup::find(const std::string& name) const {
  for (const ChildProcess& child : children_) {
    if (child.name() == name) return &child;
  }
  return nullptr;
}

void ProcessGroup::waitForChild(double seconds) {
  if (seconds <= 0.0) return;
  sigset_t child;
  sigemptyset(&child);
  sigaddset(&child, SIGCHLD);
  const auto ns = static_cast<long long>(seconds * 1e9);
  const timespec timeout{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  ::sigtimedwait(&child, nullptr, &timeout);
}

bool ProcessGroup::waitAll(double seconds) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  reap();
  while (anyRunning() && Clock::now() < deadline) {
    waitForChild(std::chrono::duration<double>(deadline - Clock::now()).count());
    reap();
  }
  return !anyRunning();
}

std::vector<std::string> ProcessGroup::stopAll(const std::vector<std::string>& order,
                                               double grace) {
  // Each child is signalled once: a second SIGTERM can reach 'podman run' after its container
  // stopped, when its signal proxy no longer catches it, and kill the client (lab_container saw
  // "bridge did not stop cleanly (killed by SIGTERM)" after the bridge had stopped cleanly).
  std::vector<const ChildProcess*> signalled;
  for (const std::string& name : order) {
    ChildProcess* child = find(name);
    if (child == nullptr || std::ranges::find(signalled, child) != signalled.end()) continue;
    child->signal(SIGTERM);
    signalled.push_back(child);
  }
  for (const ChildProcess& child : children_) {
    if (std::ranges::find(signalled, &child) == signalled.end()) child.signal(SIGTERM);
  }
  waitAll(grace);
  std::vector<std::string> killed;
  for (ChildProcess& child : children_) {
    if (!child.running()) continue;
    killed.push_back(child.name());
    killAndReap(child);
  }
  return killed;
}

std::string describeWaitStatus(int wait_status) {
  if (WIFEXITED(wait_status)) return "exit status " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) {
    const char* name = sigabbrev_np(WTERMSIG(wait_status));
    return std::string("killed by SIG") + (name != nullptr ? name : std::to_string(WTERMSIG(wait_status)).c_str());
  }
  return "stopped";
}

}  // namespace hrvo::lab
