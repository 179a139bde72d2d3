// SPDX-License-Identifier: Apache-2.0
#pragma once

// A test-side iRobot Create on a real pseudo-terminal: the simulator's Open Interface core
// (hrvo::simulator::EmulatedRobot: modes, Drive Direct only in Safe/Full, Stream every 15 ms)
// fed what the bridge writes, on the steady clock, by the robot's thread. Faults: hang up (close
// the master), reappear at the same symlink, go silent, inject raw bytes, wheel drop, deafness,
// a lying mode byte.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "emulated_robot.h"
#include "hrvo/oi/command_parser.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/serial/pseudo_terminal.h"

namespace hrvo::bridge::test {

class EmulatedRobot {
 public:
  using Clock = std::chrono::steady_clock;
  struct Received {
    Clock::time_point time;
    oi::Command command;
    int connection = 0;  ///< which pty incarnation received it (0, then 1 after reappear())
  };

  /// Creates the pty with a symlink at `link_path` and starts the robot's thread.
  EmulatedRobot(std::filesystem::path link_path, oi::Model model,
                oi::OiModeEncoding encoding = oi::OiModeEncoding::kSpec);
  ~EmulatedRobot();
  EmulatedRobot(const EmulatedRobot&) = delete;
  EmulatedRobot& operator=(const EmulatedRobot&) = delete;

  [[nodiscard]] const std::filesystem::path& linkPath() const { return link_path_; }

  /// Every command received so far.
  std::vector<Received> commands() const;
  /// Every byte received on connection `connection`.
  std::vector<std::uint8_t> bytes(int connection = 0) const;
  /// Waits until `done(commands)` holds or the timeout expires; returns whether it held.
  bool waitFor(const std::function<bool(const std::vector<Received>&)>& done,
               std::chrono::milliseconds timeout) const;

  /// Closes the master: the bridge sees a hang-up; the symlink is removed.
  void hangUp();
  /// A fresh robot (Off mode, no stream) on a new pty at the same symlink.
  void reappear();
  /// Stops (true) or resumes (false) sending frames, the link staying open.
  void setSilent(bool silent);
  /// Writes `bytes` to the bridge just before the next frame.
  void inject(std::vector<std::uint8_t> bytes);
  /// Wheel drop: in Safe mode the robot stops and drops to Passive; it reports the drop bits.
  void setWheelDrop(bool dropped);
  /// Deaf: bytes from the bridge are read and dropped (a radio that only sends); frames go on,
  /// the wheels keep the last Drive Direct heard.
  void setDeaf(bool deaf);
  /// Reports Passive in its frames while really staying in its mode (a lying mode byte).
  void setReportsPassive(bool passive);
  /// [mm/s] The wheel speeds it drives (right, left).
  [[nodiscard]] std::pair<std::int16_t, std::int16_t> wheels() const;
  /// Stream frames sent so far.
  [[nodiscard]] std::uint64_t framesSent() const { return frames_sent_.load(); }
  [[nodiscard]] oi::OiMode mode() const;

 private:
  void run();
  // [s] The robot core's clock: steady time since construction.
  [[nodiscard]] double now(Clock::time_point time) const;
  // The core's output (and injected bytes) to the bridge, unless silent.
  void send();

  std::filesystem::path link_path_;
  simulator::EmulatedRobotParams params_;
  Clock::time_point epoch_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<serial::PseudoTerminal> pty_;
  int connection_ = 0;
  simulator::EmulatedRobot robot_;
  std::vector<Received> received_;
  std::vector<std::vector<std::uint8_t>> bytes_;  // per connection
  bool silent_ = false;
  bool deaf_ = false;
  std::vector<std::uint8_t> injected_;
  std::atomic<std::uint64_t> frames_sent_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace hrvo::bridge::test
