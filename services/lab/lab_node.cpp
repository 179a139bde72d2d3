// SPDX-License-Identifier: Apache-2.0
#include "lab_node.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "hrvo/dds/dds.h"
#include "lab_plan.h"

namespace hrvo::lab {
namespace msg = hrvo_msgs::msg;

static_assert(kLinkUp == msg::RobotTelemetry_Constants::LINK_UP);
static_assert(kLinkNotObeying == msg::RobotTelemetry_Constants::LINK_NOT_OBEYING);

namespace {

/// One Goal of `spec`'s robot at (x, y) [m] with its preferred speed.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a point (x, y).
bool writeGoal(dds::Writer<msg::Goal>& writer, const config::RobotSpec& spec, double x, double y,
               const builtin_interfaces::msg::Time& stamp) {
  msg::Goal goal;
  goal.robot_id(spec.id);
  goal.stamp(stamp);
  goal.x(x);
  goal.y(y);
  goal.preferred_speed(spec.pref_speed);
  return writer.write(goal);
}

}  // namespace

struct LabNode::Dds {
  explicit Dds(const dds::ParticipantConfig& config)
      : participant(config, "lab_launcher"), goal_writer(participant) {}
  dds::Participant participant;
  dds::Writer<msg::Goal> goal_writer;
  std::unique_ptr<dds::IdLanes<msg::RobotState>> state_lanes;  // the lab's ids and the others
  std::unique_ptr<dds::Reader<msg::RobotTelemetry>> telemetry_reader;
  std::unique_ptr<dds::Reader<msg::WheelCommand>> command_reader;
  std::unique_ptr<dds::Reader<msg::Health>> health_reader;
};

LabNode::LabNode(const dds::ParticipantConfig& participant, config::Scenario scenario)
    : scenario_(std::move(scenario)), event_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (!event_fd_) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
  for (const config::RobotSpec& robot : scenario_.robots) robots_[robot.id] = RobotView{};
  dds_ = std::make_unique<Dds>(participant);
  // The lab's own ids come through readers of their own, which a flood of other ids cannot fill;
  // the others are only counted.
  std::vector<std::int32_t> lab_ids;
  for (const config::RobotSpec& robot : scenario_.robots) lab_ids.push_back(robot.id);
  dds::ReaderOptions own;
  own.only_ids = lab_ids;
  dds_->state_lanes = std::make_unique<dds::IdLanes<msg::RobotState>>(
      dds_->participant, lab_ids,
      [this](const msg::RobotState& state, const dds::SampleInfo&, bool listed) {
        {
          const std::lock_guard lock(mutex_);
          if (!listed) {
            ++foreign_states_;  // not a robot of this lab: a phantom, or another lab's
            last_foreign_id_ = state.robot_id();
            return;
          }
          const auto robot = robots_.find(state.robot_id());
          if (robot == robots_.end()) return;  // the filter keeps only the lab's
          if (!dds::isValidStamp(state.capture_stamp())) return;
          ++robot->second.states;
          robot->second.x = state.x();
          robot->second.y = state.y();
          // Localization error and latency are measured on what the camera measured; an unseen
          // robot's state is its estimate as of its last measurement.
          if (state.track_status() != msg::RobotState_Constants::TRACK_MEASURED) {
            ++robot->second.unseen_states;
            return;
          }
          states_.push_back(StateSample{state.robot_id(), dds::fromStamp(state.capture_stamp()),
                                        state.x(), state.y(), wallNow()});
        }
        ring();
      });
  dds_->telemetry_reader = std::make_unique<dds::Reader<msg::RobotTelemetry>>(
      dds_->participant, [this](const msg::RobotTelemetry& telemetry, const dds::SampleInfo&) {
        {
          const std::lock_guard lock(mutex_);
          const auto robot = robots_.find(telemetry.robot_id());
          if (robot == robots_.end()) return;
          robot->second.link_state = telemetry.link_state();
          robot->second.oi_mode = telemetry.oi_mode();
          robot->second.bridge_commands = telemetry.commands_received();
          robot->second.telemetry_arrival = std::chrono::steady_clock::now();
        }
        ring();
      },
      dds::ReaderEvents{}, own);
  dds::ReaderOptions command_options = own;
  // With DDS Security every robot's commands are in its own partition.
  if (dds_->participant.secure()) {
    command_options.partitions = {std::string(dds::kAllRobotsPartition)};
  }
  dds_->command_reader = std::make_unique<dds::Reader<msg::WheelCommand>>(
      dds_->participant,
      [this](const msg::WheelCommand& command, const dds::SampleInfo&) {
        {
          const std::lock_guard lock(mutex_);
          const auto robot = robots_.find(command.robot_id());
          if (robot == robots_.end()) return;
          ++robot->second.commands;
        }
        ring();
      },
      dds::ReaderEvents{}, command_options);
  dds_->health_reader = std::make_unique<dds::Reader<msg::Health>>(
      dds_->participant, [this](const msg::Health& health, const dds::SampleInfo&) {
        {
          const std::lock_guard lock(mutex_);
          HealthView& view = health_[health.instance()];
          view.service = health.service();
          view.samples_received = health.samples_received();
          view.dropped = health.dropped_not_finite() + health.dropped_out_of_range() +
                         health.dropped_unknown_id() + health.dropped_stale() +
                         health.dropped_untimely();
          view.samples_lost = health.samples_lost();
          view.deadline_misses = health.deadline_misses();
          view.last_error = health.last_error();
          view.arrival = std::chrono::steady_clock::now();
        }
        ring();
      });
}

LabNode::~LabNode() {
  if (!dds_) return;
  // Readers first: no callback may run once the members they touch are gone.
  dds_->health_reader.reset();
  dds_->command_reader.reset();
  dds_->telemetry_reader.reset();
  dds_->state_lanes.reset();
}

void LabNode::ring() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(event_fd_.get(), &one, sizeof one);
}

void LabNode::clearEvents() const {
  std::uint64_t count = 0;
  [[maybe_unused]] const ssize_t n = ::read(event_fd_.get(), &count, sizeof count);
}

std::string LabNode::missing(int goal_readers) const {
  std::string states, links, commands, heard;
  {
    const std::lock_guard lock(mutex_);
    for (const config::RobotSpec& spec : scenario_.robots) {
      const RobotView& robot = robots_.at(spec.id);
      // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on " " + std::to_string().
      const auto append = [&](std::string& list) {
        list += ' ';
        list += std::to_string(spec.id);
      };
      if (robot.states == 0) append(states);
      if (!spec.goal_W) continue;
      const bool driving = robot.oi_mode == msg::RobotTelemetry_Constants::OI_MODE_SAFE ||
                           robot.oi_mode == msg::RobotTelemetry_Constants::OI_MODE_FULL;
      if (robot.link_state != msg::RobotTelemetry_Constants::LINK_UP || !driving) append(links);
      if (robot.bridge_commands == 0) append(commands);
      // An agent without states still commands (stops): its Health says whether it hears them.
      const auto agent = health_.find(agentInstance(spec.id));
      if (agent == health_.end() || agent->second.samples_received == 0) append(heard);
    }
  }
  std::string what;
  const int matched = dds_->goal_writer.matchedCount();
  if (matched < goal_readers) {
    what += "goal readers " + std::to_string(matched) + "/" + std::to_string(goal_readers) + "; ";
  }
  if (!states.empty()) what += "states of" + states + "; ";
  if (!links.empty()) what += "links (up, Safe) of" + links + "; ";
  if (!commands.empty()) what += "commands at the bridge of" + commands + "; ";
  if (!heard.empty()) what += "states at the agents of" + heard + "; ";
  if (!what.empty()) what.resize(what.size() - 2);
  return what;
}

bool LabNode::publishGoals() {
  const builtin_interfaces::msg::Time stamp = dds::nowStamp();
  bool all = true;
  for (const config::RobotSpec& spec : scenario_.robots) {
    if (!spec.goal_W) continue;
    all = writeGoal(dds_->goal_writer, spec, spec.goal_W->x(), spec.goal_W->y(), stamp) && all;
  }
  return all;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then a point.
bool LabNode::publishGoal(int robot_id, double x, double y) {
  const auto spec = std::find_if(scenario_.robots.begin(), scenario_.robots.end(),
                                 [&](const config::RobotSpec& r) { return r.id == robot_id; });
  if (spec == scenario_.robots.end() || !spec->goal_W) return false;
  return writeGoal(dds_->goal_writer, *spec, x, y, dds::nowStamp());
}

ForeignStates LabNode::foreignStates() const {
  const std::lock_guard lock(mutex_);
  return {foreign_states_, last_foreign_id_};
}

std::map<std::string, HealthView> LabNode::health() const {
  const std::lock_guard lock(mutex_);
  return health_;
}

void LabNode::copyViewsInto(LabSnapshot& lab) const {
  const std::lock_guard lock(mutex_);
  copyReusingNodes(robots_, lab.robots);
  copyReusingNodes(health_, lab.health);
  lab.foreign = {foreign_states_, last_foreign_id_};
}

std::vector<StateSample> LabNode::states() const {
  const std::lock_guard lock(mutex_);
  return states_;
}

}  // namespace hrvo::lab
