// SPDX-License-Identifier: Apache-2.0
#include "emulated_robot.h"

#include <poll.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "hrvo/oi/stream.h"

namespace hrvo::bridge::test {
namespace {

constexpr auto kFramePeriod = std::chrono::milliseconds(15);

serial::PseudoTerminal makePty(const std::filesystem::path& link_path) {
  auto result = serial::PseudoTerminal::create({link_path, true});
  if (auto* error = std::get_if<serial::IoError>(&result)) {
    throw std::runtime_error(error->message);
  }
  return std::move(std::get<serial::PseudoTerminal>(result));
}

}  // namespace

EmulatedRobot::EmulatedRobot(std::filesystem::path link_path, oi::Model model,
                             oi::OiModeEncoding encoding)
    : link_path_(std::move(link_path)), model_(model), encoding_(encoding), parser_(model) {
  pty_.emplace(makePty(link_path_));
  bytes_.emplace_back();
  thread_ = std::thread([this] { run(); });
}

EmulatedRobot::~EmulatedRobot() {
  stop_ = true;
  thread_.join();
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
  parser_.reset();
  mode_ = oi::OiMode::kOff;
  streaming_ = false;
  right_mm_s_ = 0;
  left_mm_s_ = 0;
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
  wheel_drop_ = dropped;
  if (dropped && (mode_ == oi::OiMode::kSafe)) {
    mode_ = oi::OiMode::kPassive;  // Safe mode's reflex: stop and drop to Passive
    right_mm_s_ = 0;
    left_mm_s_ = 0;
  }
}

void EmulatedRobot::setDeaf(bool deaf) {
  const std::lock_guard lock(mutex_);
  deaf_ = deaf;
}

void EmulatedRobot::setReportsPassive(bool passive) {
  const std::lock_guard lock(mutex_);
  reports_passive_ = passive;
}

std::pair<std::int16_t, std::int16_t> EmulatedRobot::wheels() const {
  const std::lock_guard lock(mutex_);
  return {right_mm_s_, left_mm_s_};
}

oi::OiMode EmulatedRobot::mode() const {
  const std::lock_guard lock(mutex_);
  return mode_;
}

void EmulatedRobot::handle(const oi::Command& command, Clock::time_point now) {
  received_.push_back(Received{now, command, connection_});
  if (std::holds_alternative<oi::cmd::Start>(command)) {
    mode_ = oi::OiMode::kPassive;
  } else if (std::holds_alternative<oi::cmd::Safe>(command)) {
    if (mode_ != oi::OiMode::kOff) mode_ = wheel_drop_ ? oi::OiMode::kPassive : oi::OiMode::kSafe;
  } else if (std::holds_alternative<oi::cmd::Full>(command)) {
    if (mode_ != oi::OiMode::kOff) mode_ = oi::OiMode::kFull;
  } else if (const auto* drive = std::get_if<oi::cmd::DriveDirect>(&command)) {
    if (mode_ == oi::OiMode::kSafe || mode_ == oi::OiMode::kFull) {
      right_mm_s_ = drive->right_mm_s;
      left_mm_s_ = drive->left_mm_s;
    }
  } else if (const auto* stream = std::get_if<oi::cmd::Stream>(&command)) {
    if (mode_ != oi::OiMode::kOff) {
      stream_ids_ = stream->packet_ids;
      streaming_ = true;
    }
  } else if (const auto* pause = std::get_if<oi::cmd::PauseResume>(&command)) {
    streaming_ = pause->resume;
  }
}

void EmulatedRobot::sendFrame() {
  const int fd = pty_ ? pty_->masterFd() : -1;
  if (fd < 0) return;
  if (!injected_.empty()) {
    serial::writeSome(fd, injected_);  // whole or nothing matters little: a test fault
    injected_.clear();
  }
  if (!streaming_ || silent_) return;
  oi::SensorData data;
  data.bumps_wheel_drops = wheel_drop_ ? oi::kWheelDropLeftBit : 0;
  data.oi_mode_raw = oi::encodeOiMode(reports_passive_ ? oi::OiMode::kPassive : mode_, encoding_);
  data.voltage_mv = 15200;
  data.current_ma = -420;
  data.charge_mah = 2100;
  data.capacity_mah = 3000;
  data.requested_right_velocity_mm_s = right_mm_s_;
  data.requested_left_velocity_mm_s = left_mm_s_;
  const auto frame = oi::encodeStreamFrame(data, stream_ids_);
  if (frame && serial::writeSome(fd, *frame).status == serial::IoStatus::kOk) {
    ++frames_sent_;
  }
}

void EmulatedRobot::run() {
  auto next_frame = Clock::now() + kFramePeriod;
  while (!stop_) {
    int fd = -1;
    {
      const std::lock_guard lock(mutex_);
      fd = pty_ ? pty_->masterFd() : -1;
    }
    // Short polls: hangUp()/reappear() replace the master between them, under the lock.
    pollfd p{fd, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next_frame - Clock::now());
    const int timeout = static_cast<int>(std::clamp<long long>(left.count(), 0, 5));
    if (fd >= 0) {
      ::poll(&p, 1, timeout);
    } else {
      ::poll(nullptr, 0, timeout);
    }
    const std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (fd >= 0 && pty_ && pty_->masterFd() == fd && (p.revents & POLLIN) != 0) {
      std::array<std::uint8_t, 256> buffer{};
      const serial::IoResult r = serial::readSome(fd, buffer);
      if (r.status == serial::IoStatus::kOk && !deaf_) {
        const std::span<const std::uint8_t> chunk(buffer.data(), r.bytes);
        auto& log = bytes_.back();
        log.insert(log.end(), chunk.begin(), chunk.end());
        for (const oi::Command& command : parser_.feed(chunk)) {
          handle(command, now);
        }
        changed_.notify_all();
      }
    }
    if (now >= next_frame) {
      sendFrame();
      next_frame += kFramePeriod;
      if (next_frame < now) next_frame = now + kFramePeriod;
    }
  }
}

}  // namespace hrvo::bridge::test
