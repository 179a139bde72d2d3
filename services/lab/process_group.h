// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "hrvo/sys/child_process.h"

namespace hrvo::lab {

using sys::ChildProcess;
using sys::CpuTime;
using sys::describeWaitStatus;
using sys::ProcessSpec;

/// The launcher's children. The caller blocks SIGCHLD (so it queues until waited for).
class ProcessGroup {
 public:
  ProcessGroup() = default;
  /// Kills (SIGKILL) and reaps whatever still runs: no child outlives the group.
  ~ProcessGroup() = default;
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

}  // namespace hrvo::lab
