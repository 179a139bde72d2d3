// SPDX-License-Identifier: Apache-2.0
#pragma once

// A test-side iRobot Create on a real pseudo-terminal: decodes what the bridge sends with
// hrvo::oi::CommandParser, acts like the Open Interface (Start -> Passive, Safe, Drive Direct
// only in Safe/Full, Stream), and sends stream frames at the robot's 15 ms pace. Faults: hang
// up (close the master), reappear at the same symlink, go silent, inject raw bytes, wheel drop.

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

#include "hrvo/oi/command_parser.h"
#include "hrvo/oi/oi_mode.h"
#include "hrvo/oi/sensor_data.h"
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
  /// Wheel drop: the robot drops to Passive (as in Safe mode) and reports the drop bit.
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
  void handle(const oi::Command& command, Clock::time_point now);
  void sendFrame();

  std::filesystem::path link_path_;
  oi::Model model_;
  oi::OiModeEncoding encoding_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<serial::PseudoTerminal> pty_;
  int connection_ = 0;
  oi::CommandParser parser_;
  std::vector<Received> received_;
  std::vector<std::vector<std::uint8_t>> bytes_;  // per connection
  oi::OiMode mode_ = oi::OiMode::kOff;
  std::vector<std::uint8_t> stream_ids_;
  bool streaming_ = false;
  bool silent_ = false;
  bool wheel_drop_ = false;
  bool deaf_ = false;
  bool reports_passive_ = false;
  std::int16_t right_mm_s_ = 0;
  std::int16_t left_mm_s_ = 0;
  std::vector<std::uint8_t> injected_;
  std::atomic<std::uint64_t> frames_sent_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace hrvo::bridge::test
