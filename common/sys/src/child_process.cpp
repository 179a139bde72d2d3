// SPDX-License-Identifier: Apache-2.0
#include "hrvo/sys/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

// POSIX has the program declare it; glibc's <unistd.h> also does, but only with _GNU_SOURCE.
extern char** environ;  // NOLINT(readability-redundant-declaration)

namespace hrvo::sys {
namespace {

using Clock = std::chrono::steady_clock;

// argv[0] as execve needs it: names without a slash are looked up in PATH (in the parent,
// since the child may only do async-signal-safe things).
std::string resolveExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    std::string candidate = dirs.substr(begin, end - begin) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return name;  // execve fails with ENOENT and the parent says so
}

// [ms] for poll: what is left until `deadline`, rounded up, at least 0.
int remainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 1000LL * 3600));
}

// Waits up to `deadline` for `fd` to be readable; false on timeout.
bool pollReadable(int fd, Clock::time_point deadline) {
  for (;;) {
    pollfd entry{fd, POLLIN, 0};
    const int ready = ::poll(&entry, 1, remainingMs(deadline));
    if (ready > 0) return true;
    if (ready == 0 || errno != EINTR) return false;
  }
}

}  // namespace

ChildProcess ChildProcess::start(const ProcessSpec& spec) {
  const std::string name = spec.name.empty() && !spec.argv.empty() ? spec.argv.front() : spec.name;
  if (spec.argv.empty()) throw std::runtime_error(name + ": nothing to run");
  const std::string executable = resolveExecutable(spec.argv.front());
  std::vector<char*> argv;
  argv.reserve(spec.argv.size() + 1);
  for (const std::string& arg : spec.argv) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const auto& [variable, value] : spec.environment) overridden = overridden || variable == key;
    if (!overridden) env_strings.push_back(entry);
  }
  for (const auto& [variable, value] : spec.environment) {
    std::string entry = variable;
    entry += '=';
    entry += value;
    env_strings.push_back(std::move(entry));
  }
  std::vector<char*> envp;
  envp.reserve(env_strings.size() + 1);
  for (std::string& entry : env_strings) envp.push_back(entry.data());
  envp.push_back(nullptr);

  UniqueFd log_fd;
  if (!spec.log_file.empty()) {
    log_fd.reset(::open(spec.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (!log_fd) {
      throw std::runtime_error(name + ": cannot open log " + spec.log_file.string() + ": " +
                               std::strerror(errno));
    }
  }
  UniqueFd stdout_read;
  UniqueFd stdout_write;
  if (spec.log_file.empty() && spec.capture_stdout) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(name + ": pipe: " + std::strerror(errno));
    stdout_read.reset(fds[0]);
    stdout_write.reset(fds[1]);
  }
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
    throw std::runtime_error(name + ": pipe: " + std::strerror(errno));
  }
  UniqueFd error_read(error_pipe[0]);
  UniqueFd error_write(error_pipe[1]);
  const int out_fd = log_fd ? log_fd.get() : stdout_write.get();
  const bool err_to_log = log_fd.valid();
  const pid_t parent = ::getpid();
  errno = 0;
  const int parent_nice = ::getpriority(PRIO_PROCESS, 0);
  const int child_nice = errno == 0 ? parent_nice + spec.nice_change : parent_nice;
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(name + ": fork: " + std::strerror(errno));
  if (pid == 0) {
    // Child: async-signal-safe calls only.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGPIPE, SIG_DFL);
    // Failing (no CAP_SYS_NICE for a lower value) leaves the parent's: the caller checks.
    if (spec.nice_change != 0) ::setpriority(PRIO_PROCESS, 0, child_nice);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    if (out_fd >= 0) ::dup2(out_fd, STDOUT_FILENO);
    if (err_to_log) ::dup2(out_fd, STDERR_FILENO);
    ::execve(executable.c_str(), argv.data(), envp.data());
    const int error = errno;
    [[maybe_unused]] const ssize_t n = ::write(error_write.get(), &error, sizeof error);
    ::_exit(127);
  }
  error_write.reset();
  stdout_write.reset();
  int exec_error = 0;
  ssize_t n;
  do {
    n = ::read(error_read.get(), &exec_error, sizeof exec_error);
  } while (n < 0 && errno == EINTR);
  if (n == static_cast<ssize_t>(sizeof exec_error)) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    throw std::runtime_error(name + ": cannot run " + executable + ": " + std::strerror(exec_error));
  }
  // The child has exec'd: a pidfd for waiting with a timeout (it stays a zombie until reaped,
  // so the pid cannot be reused meanwhile).
  UniqueFd pidfd(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));
  if (!pidfd) {
    const int error = errno;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    throw std::runtime_error(name + ": pidfd_open: " + std::strerror(error));
  }
  return {name, pid, std::move(pidfd), std::move(stdout_read)};
}

ChildProcess::~ChildProcess() {
  if (running()) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : name_(std::move(other.name_)),
      pid_(std::exchange(other.pid_, -1)),
      pidfd_(std::move(other.pidfd_)),
      stdout_fd_(std::move(other.stdout_fd_)),
      buffer_(std::move(other.buffer_)),
      wait_status_(std::exchange(other.wait_status_, std::nullopt)),
      cpu_(std::exchange(other.cpu_, std::nullopt)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this == &other) return *this;
  if (running()) {
    ::kill(pid_, SIGKILL);
    wait();
  }
  name_ = std::move(other.name_);
  pid_ = std::exchange(other.pid_, -1);
  pidfd_ = std::move(other.pidfd_);
  stdout_fd_ = std::move(other.stdout_fd_);
  buffer_ = std::move(other.buffer_);
  wait_status_ = std::exchange(other.wait_status_, std::nullopt);
  cpu_ = std::exchange(other.cpu_, std::nullopt);
  return *this;
}

void ChildProcess::signal(int signal) const {
  if (running()) ::kill(pid_, signal);
}

bool ChildProcess::waitFor(int options) {
  if (!running()) return wait_status_.has_value();
  int status = 0;
  rusage usage{};
  pid_t reaped;
  do {
    reaped = ::wait4(pid_, &status, options, &usage);
  } while (reaped < 0 && errno == EINTR);
  if (reaped != pid_) return false;
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  wait_status_ = status;
  cpu_ = CpuTime{seconds(usage.ru_utime), seconds(usage.ru_stime)};
  pidfd_.reset();
  return true;
}

bool ChildProcess::reap() { return waitFor(WNOHANG); }

bool ChildProcess::wait(Duration timeout) {
  if (!running()) return wait_status_.has_value();
  if (reap()) return true;
  if (!pollReadable(pidfd_.get(), Clock::now() + timeout)) return false;
  return reap();
}

void ChildProcess::wait() { waitFor(0); }

bool ChildProcess::stop(Duration grace) {
  signal(SIGTERM);
  if (wait(grace)) return true;
  signal(SIGKILL);
  wait();
  return false;
}

std::optional<std::string> ChildProcess::readLine(Duration timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    if (!stdout_fd_ || !pollReadable(stdout_fd_.get(), deadline)) return std::nullopt;
    char chunk[256];
    const ssize_t n = ::read(stdout_fd_.get(), chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;  // the child closed its stdout
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::optional<int> ChildProcess::exitCode() const {
  if (!wait_status_) return std::nullopt;
  if (WIFEXITED(*wait_status_)) return WEXITSTATUS(*wait_status_);
  return 128 + WTERMSIG(*wait_status_);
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

std::string describeWaitStatus(int wait_status) {
  if (WIFEXITED(wait_status)) return "exit status " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) {
    const char* name = sigabbrev_np(WTERMSIG(wait_status));
    return std::string("killed by SIG") +
           (name != nullptr ? name : std::to_string(WTERMSIG(wait_status)).c_str());
  }
  return "stopped";
}

}  // namespace hrvo::sys
