// SPDX-License-Identifier: Apache-2.0
#pragma once

// A child process for integration tests: hrvo::sys::ChildProcess with its stdout on a pipe, and
// on destruction SIGTERM (so that a DDS process can leave cleanly), SIGKILL after 5 s.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hrvo/sys/child_process.h"

namespace hrvo::dds::test {

class ChildProcess {
 public:
  /// Starts `argv[0]` with the current environment plus `env` overrides.
  /// @throws std::runtime_error if it cannot start.
  ChildProcess(std::vector<std::string> argv, const std::map<std::string, std::string>& env)
      : child_(sys::ChildProcess::start(makeSpec(std::move(argv), env))) {}
  ~ChildProcess() { child_.stop(std::chrono::seconds(5)); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits up to `timeout` for the next line on the child's stdout (without the newline).
  std::optional<std::string> readLine(std::chrono::milliseconds timeout) {
    return child_.readLine(timeout);
  }
  /// Sends a signal (e.g. SIGKILL, SIGTERM).
  void signal(int signal_number) { child_.signal(signal_number); }
  /// Waits up to `timeout` for the child to end; its exit code, 128 + signal if killed, or
  /// nothing on timeout.
  std::optional<int> waitExit(std::chrono::milliseconds timeout) {
    if (!child_.wait(timeout)) return std::nullopt;
    return child_.exitCode();
  }
  [[nodiscard]] pid_t pid() const { return child_.pid(); }

 private:
  static sys::ProcessSpec makeSpec(std::vector<std::string> argv,
                                   const std::map<std::string, std::string>& env) {
    sys::ProcessSpec spec;
    spec.argv = std::move(argv);
    spec.environment.assign(env.begin(), env.end());
    spec.capture_stdout = true;
    return spec;
  }

  sys::ChildProcess child_;
};

}  // namespace hrvo::dds::test
