// SPDX-License-Identifier: Apache-2.0
#include "pty_emulated_robot.h"

#include <poll.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace hrvo::bridge::test {
namespace {

serial::PseudoTerminal makePty(const std::filesystem::path& link_path) {
  auto result = serial::PseudoTerminal::create({link_path, true});
  if (auto* error = std::get_if<serial::IoError>(&result)) {
    throw std::runtime_error(error->message);
  }
  return std::move(std::get<serial::PseudoTerminal>(result));
}

// What the bridge tests expect of the robot: the battery reads 2100 of 3000 mAh throughout, and
// like the real OI a partial command waits for its bytes.
simulator::EmulatedRobotParams paramsOf(oi::Model model, oi::OiModeEncoding encoding) {
  simulator::EmulatedRobotParams params;
  params.model = model;
  params.mode_encoding = encoding;
  params.command_timeout = 0.0;
  params.voltage_mv = 15200;
  params.capacity_mah = 3000;
  params.initial_charge_mah = 2100.0;
  params.idle_current_ma = 0.0;
  params.drive_current_ma = 0.0;
  return params;
}

}  // namespace

EmulatedRobot::EmulatedRobot(std::filesystem::path link_path, oi::Model model,
                             oi::OiModeEncoding encoding)
    : link_path_(std::move(link_path)),
      params_(paramsOf(model, encoding)),
      epoch_(Clock::now()),
      robot_(params_) {
  pty_.emplace(makePty(link_path_));
  bytes_.emplace_back();
  thread_ = std::thread([this] { run(); });
}

EmulatedRobot::~EmulatedRobot() {
  stop_ = true;
  thread_.join();
}

double EmulatedRobot::now(Clock::time_point time) const {
  return std::chrono::duration<double>(time - epoch_).count();
}

std::vector<EmulatedRobot::Received> EmulatedRobot::commands() const {
  const std::lock_guard lock(mutex_);
  return received_;
}

std::vector<std::uint8_t> EmulatedRobot::bytes(int connection) const {
  const std::lock_guard lock(mutex_);
  return bytes_.at(static_cast<std::size_t>(connection));
}

bool EmulatedRobot::waitFor(const std::function<bool(const std::vector<Received>&)>& done,
                            std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return done(received_); });
}

void EmulatedRobot::hangUp() {
  const std::lock_guard lock(mutex_);
  pty_.reset();  // the thread polls the master only under the lock (see run())
}

void EmulatedRobot::reappear() {
  const std::lock_guard lock(mutex_);
  pty_.emplace(makePty(link_path_));
  ++connection_;
  bytes_.emplace_back();
  // A fresh robot: Off, no stream, wheels still; it keeps the wheel drop it stands on.
  const bool dropped = (robot_.sensorData().bumps_wheel_drops.value_or(0) &
                        (oi::kWheelDropLeftBit | oi::kWheelDropRightBit)) != 0;
  robot_ = simulator::EmulatedRobot(params_);
  robot_.setWheelDrop(dropped, now(Clock::now()));
}

void EmulatedRobot::setSilent(bool silent) {
  const std::lock_guard lock(mutex_);
  silent_ = silent;
}

void EmulatedRobot::inject(std::vector<std::uint8_t> bytes) {
  const std::lock_guard lock(mutex_);
  injected_.insert(injected_.end(), bytes.begin(), bytes.end());
}

void EmulatedRobot::setWheelDrop(bool dropped) {
  const std::lock_guard lock(mutex_);
  robot_.setWheelDrop(dropped, now(Clock::now()));
}

void EmulatedRobot::setDeaf(bool deaf) {
  const std::lock_guard lock(mutex_);
  deaf_ = deaf;
}

void EmulatedRobot::setReportsPassive(bool passive) {
  const std::lock_guard lock(mutex_);
  robot_.setReportedMode(passive ? std::optional(oi::OiMode::kPassive) : std::nullopt);
}

std::pair<std::int16_t, std::int16_t> EmulatedRobot::wheels() const {
  const std::lock_guard lock(mutex_);
  const kinematics::WheelSpeeds& wheels = robot_.wheelSpeeds();
  return {static_cast<std::int16_t>(std::lround(wheels.right * 1000.0)),
          static_cast<std::int16_t>(std::lround(wheels.left * 1000.0))};
}

oi::OiMode EmulatedRobot::mode() const {
  const std::lock_guard lock(mutex_);
  return robot_.mode();
}

void EmulatedRobot::send() {
  const std::uint64_t frames_before = robot_.stats().stream_frames;
  const std::vector<simulator::TimedBytes> output = robot_.takeOutput();
  const int fd = pty_ ? pty_->masterFd() : -1;
  if (fd < 0) return;
  // Injected bytes go just before the next frame (at once while the robot streams nothing).
  if (!injected_.empty() && (!output.empty() || !robot_.streaming())) {
    serial::writeSome(fd, injected_);  // whole or nothing matters little: a test fault
    injected_.clear();
  }
  if (silent_) return;
  bool written = true;
  for (const simulator::TimedBytes& chunk : output) {
    written = serial::writeSome(fd, chunk.bytes).status == serial::IoStatus::kOk && written;
  }
  if (written) frames_sent_ += robot_.stats().stream_frames - frames_before;
}

void EmulatedRobot::run() {
  while (!stop_) {
    int fd = -1;
    {
      const std::lock_guard lock(mutex_);
      fd = pty_ ? pty_->masterFd() : -1;
    }
    // Short polls: hangUp()/reappear() replace the master between them, under the lock, and the
    // core's stream frames (every 15 ms) leave within a few ms of their time.
    pollfd p{fd, POLLIN, 0};
    constexpr int kPollMs = 3;
    if (fd >= 0) {
      ::poll(&p, 1, kPollMs);
    } else {
      ::poll(nullptr, 0, kPollMs);
    }
    const std::lock_guard lock(mutex_);
    const Clock::time_point time = Clock::now();
    const double t = now(time);
    if (fd >= 0 && pty_ && pty_->masterFd() == fd && (p.revents & POLLIN) != 0) {
      std::array<std::uint8_t, 256> buffer{};
      const serial::IoResult r = serial::readSome(fd, buffer);
      if (r.status == serial::IoStatus::kOk && !deaf_) {
        const std::span<const std::uint8_t> chunk(buffer.data(), r.bytes);
        auto& log = bytes_.back();
        log.insert(log.end(), chunk.begin(), chunk.end());
        for (const oi::Command& command : robot_.receive(chunk, t)) {
          received_.push_back(Received{time, command, connection_});
        }
        changed_.notify_all();
      }
    }
    robot_.advance(t);
    send();
  }
}

}  // namespace hrvo::bridge::test
