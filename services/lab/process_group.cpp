// SPDX-License-Identifier: Apache-2.0
#include "process_group.h"

#include <algorithm>
#include <utility>

#include <csignal>
#include <chrono>

namespace hrvo::lab {

ChildProcess& ProcessGroup::start(const ProcessSpec& spec) {
  children_.push_back(ChildProcess::start(spec));
  return children_.back();
}

std::vector<ChildProcess*> ProcessGroup::reap() {
  std::vector<ChildProcess*> exited;
  for (ChildProcess& child : children_) {
    if (child.running() && child.reap()) exited.push_back(&child);
  }
  return exited;
}

bool ProcessGroup::anyRunning() const {
  return std::ranges::any_of(children_, [](const ChildProcess& child) { return child.running(); });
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
    child.signal(SIGKILL);
    child.wait();
  }
  return killed;
}

}  // namespace hrvo::lab
