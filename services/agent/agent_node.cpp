// SPDX-License-Identifier: Apache-2.0
#include "agent_node.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>

#include "hrvo/log/log.h"

namespace hrvo::agent {
namespace {

/// A new Health error goes to the log too, at most this often.
constexpr auto kErrorLogPeriod = std::chrono::seconds(1);

}  // namespace

ObservedState toObservedState(const hrvo_msgs::msg::RobotState& sample) {
  ObservedState state;
  state.robot_id = sample.robot_id();
  // An unset or malformed stamp stays at the epoch, which the core drops as out of range.
  if (dds::isValidStamp(sample.capture_stamp())) {
    state.capture_time = dds::fromStamp(sample.capture_stamp());
  }
  state.sequence_number = sample.sequence_number();
  state.p_W = {sample.x(), sample.y()};
  state.heading = sample.heading();
  state.v_W = {sample.vx(), sample.vy()};
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) state.covariance(row, col) = sample.covariance()[row * 4 + col];
  }
  state.radius = sample.radius();
  state.cooperative = sample.cooperative();
  // Unset: the publisher does not track it; a stamp the core cannot take is left for it to drop.
  if (dds::isValidStamp(sample.last_seen_stamp())) {
    state.last_seen_time = dds::fromStamp(sample.last_seen_stamp());
  } else if (sample.last_seen_stamp().sec() != 0 || sample.last_seen_stamp().nanosec() != 0) {
    state.radius = std::numeric_limits<double>::quiet_NaN();  // malformed: dropped as not finite
  }
  namespace constants = hrvo_msgs::msg::RobotState_Constants;
  switch (sample.track_status()) {
    case constants::TRACK_MEASURED:
      state.status = TrackStatus::kMeasured;
      break;
    case constants::TRACK_PREDICTED:
      state.status = TrackStatus::kPredicted;
      break;
    case constants::TRACK_LEFT_VIEW:
      state.status = TrackStatus::kLeftView;
      break;
    default:
      state.radius = std::numeric_limits<double>::quiet_NaN();  // dropped as not finite
      break;
  }
  return state;
}

AgentNode::AgentNode(const AgentSettings& settings)
    : settings_(settings), core_(settings.core) {
  const int id = settings_.core.robot_id;
  participant_ = std::make_unique<dds::Participant>(settings_.dds, "agent_" + std::to_string(id));
  dds::WriterOptions command_options;
  command_options.ownership_strength = settings_.ownership_strength;
  // With DDS Security, an agent's permissions grant only its own robot's partition.
  if (participant_->secure()) command_options.partitions = {dds::robotPartition(id)};
  command_writer_ = std::make_unique<dds::Writer<hrvo_msgs::msg::WheelCommand>>(
      *participant_, dds::WriterEvents{}, command_options);
  health_writer_ = std::make_unique<dds::Writer<hrvo_msgs::msg::Health>>(*participant_);

  dds::ReaderEvents state_events;
  state_events.on_sample_lost = [this](const dds::SampleLostStatus& status) {
    const std::lock_guard lock(mutex_);
    samples_lost_ += static_cast<std::uint64_t>(std::max(0, status.total_count_change));
  };
  state_events.on_deadline_missed = [this](const dds::DeadlineMissedStatus& status) {
    const std::lock_guard lock(mutex_);
    deadline_misses_ = static_cast<std::uint64_t>(status.total_count);
  };
  state_events.on_matched = [this](const dds::MatchedStatus& status) {
    const std::lock_guard lock(mutex_);
    state_writers_ = status.current_count;
  };
  // `listed`: the lane of settings_.lab_ids, which the inbox never refuses (it is as long as the
  // list); the other lane is capped at kMaxInboxRobots ids. Robots the settings do not list are
  // still avoided: they come through the other lane, which a flood of strange ids may fill
  // without touching the lab's own.
  state_lanes_ = std::make_unique<dds::IdLanes<hrvo_msgs::msg::RobotState>>(
      *participant_, settings_.lab_ids,
      [this](const hrvo_msgs::msg::RobotState& sample, const dds::SampleInfo&, bool listed) {
        {
          const std::lock_guard lock(mutex_);
          // Only the newest sample per robot waits: a starved agent plans once, on fresh data,
          // instead of working through a queue of old frames.
          ObservedState state = toObservedState(sample);
          if (!listed && states_.size() >= kMaxInboxRobots && !states_.contains(state.robot_id)) {
            ++inbox_refused_;  // the core tracks fewer than this anyway
            return;
          }
          auto& slot = states_[state.robot_id];
          if (slot) ++superseded_;
          slot = std::move(state);
          ++pending_states_;
        }
        wake_.notify_one();
      },
      state_events);
  // Only its own goal: goals of other ids (a flood) cannot take the slot of its own.
  dds::ReaderOptions own_goal;
  own_goal.only_ids = std::vector<std::int32_t>{id};
  dds::ReaderEvents goal_events;
  goal_events.on_matched = [this](const dds::MatchedStatus& status) {
    const std::lock_guard lock(mutex_);
    goal_writers_ = status.current_count;
  };
  goal_reader_ = std::make_unique<dds::Reader<hrvo_msgs::msg::Goal>>(
      *participant_,
      [this, id](const hrvo_msgs::msg::Goal& sample, const dds::SampleInfo&) {
        {
          const std::lock_guard lock(mutex_);
          if (sample.robot_id() != id) {
            ++foreign_goals_;  // the filter keeps them out: this counts a filter that did not
            return;
          }
          goal_ = GoalInput{sample.robot_id(), {sample.x(), sample.y()}, sample.preferred_speed()};
        }
        wake_.notify_one();
      },
      goal_events, own_goal);
  estop_reader_ = std::make_unique<dds::Reader<hrvo_msgs::msg::EmergencyStop>>(
      *participant_, [this](const hrvo_msgs::msg::EmergencyStop& sample, const dds::SampleInfo&) {
        {
          const std::lock_guard lock(mutex_);
          emergency_stop_ = sample.engaged();
        }
        wake_.notify_one();
      });
}

AgentNode::~AgentNode() {
  // Readers first: after this no callback touches the inbox.
  estop_reader_.reset();
  goal_reader_.reset();
  state_lanes_.reset();
}

void AgentNode::publish(const WheelOutput& output, WallTime now) {
  hrvo_msgs::msg::WheelCommand command;
  command.robot_id(settings_.core.robot_id);
  command.stamp(dds::toStamp(now));
  command.sequence_number(++sequence_);
  if (output.state_capture_time) command.state_capture_stamp(dds::toStamp(*output.state_capture_time));
  command.left_speed(output.left);
  command.right_speed(output.right);
  command_writer_->write(command);
}

void AgentNode::publishHealth(WallTime now) {
  const AgentCounters& counters = core_.counters();
  hrvo_msgs::msg::Health health;
  int extra_state_writers = 0;
  int goal_writers = 0;
  health.instance("agent_" + std::to_string(settings_.core.robot_id));
  health.service("agent");
  health.stamp(dds::toStamp(now));
  health.samples_received(counters.states_received + counters.goals_received);
  health.dropped_not_finite(counters.dropped_not_finite);
  health.dropped_out_of_range(counters.dropped_out_of_range + counters.goals_dropped);
  health.dropped_stale(counters.dropped_stale);
  health.dropped_untimely(counters.dropped_untimely);
  {
    const std::lock_guard lock(mutex_);
    health.samples_lost(samples_lost_ + superseded_);
    health.dropped_unknown_id(inbox_refused_ + foreign_goals_);
    health.deadline_misses(deadline_misses_);
    extra_state_writers = std::max(0, state_writers_ - 1);
    goal_writers = goal_writers_;
  }
  health.extra_writers(static_cast<std::uint32_t>(extra_state_writers));
  health.degraded(counters.slowed_commands + counters.unseen_neighbor_plans);
  const StopReason reason = core_.stopReason(now);
  const DataAge age = core_.dataAge(now);
  const std::string robot = std::to_string(settings_.core.robot_id);
  std::string error;
  char text[160];
  // Why the wheels stand still comes first: it is what an operator looks for.
  if (reason == StopReason::kNoOwnState) {
    error = "robot " + robot + " is not in the states: waiting, wheels stopped";
  } else if (reason == StopReason::kStaleState) {
    std::snprintf(text, sizeof text, "robot %s last measured %.2f s ago: wheels stopped",
                  robot.c_str(), age.own);
    error = text;
  } else if (reason == StopReason::kNoGoal) {
    // The writers matched tell "nobody sends goals" from "goals sent do not arrive".
    error = "robot " + robot + " has no goal (" + std::to_string(goal_writers) +
            (goal_writers == 1 ? " Goal writer" : " Goal writers") +
            " matched): waiting, wheels stopped";
  } else if (extra_state_writers > 0) {
    // Only the localization writes states: another writer may place robots anywhere.
    error = std::to_string(extra_state_writers + 1) +
            " RobotState writers on the domain: another localization or a tool publishes states";
  } else if (age.speed_scale < 1.0) {
    std::snprintf(text, sizeof text,
                  "robot %s acts on a state %.0f ms old: speed limited to %.0f %%", robot.c_str(),
                  1e3 * age.own, 100.0 * age.speed_scale);
    error = text;
  } else if (counters.dropped_untimely > untimely_reported_) {
    const double offset = core_.lastUntimelyOffset().value_or(0.0);
    std::snprintf(text, sizeof text, "%llu state(s) refused, the last stamped %.3f s %s this clock",
                  static_cast<unsigned long long>(counters.dropped_untimely - untimely_reported_),
                  std::abs(offset), offset > 0.0 ? "ahead of" : "behind");
    error = text;
  } else if (age.oldest_neighbor > settings_.core.unseen.reciprocity_timeout) {
    std::snprintf(text, sizeof text,
                  "a neighbour of robot %s unseen for %.1f s: avoided where it could have gone",
                  robot.c_str(), age.oldest_neighbor);
    error = text;
  }
  untimely_reported_ = counters.dropped_untimely;
  if (!error.empty() && error != last_error_) {
    last_error_ = error;
    last_error_time_ = now;
    log::logLimited(log::Level::kWarn, "health error", kErrorLogPeriod, error);
  }
  health.last_error(last_error_);
  if (last_error_time_) health.last_error_stamp(dds::toStamp(*last_error_time_));
  health_writer_->write(health);
}

void AgentNode::run(const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(settings_.command_period));
  const auto health_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(settings_.health_period));
  auto next_command = Clock::now();
  auto next_health = Clock::now();
  std::map<int, std::optional<ObservedState>> inbox;
  std::vector<ObservedState> states;
  while (!stop.load()) {
    std::optional<GoalInput> goal;
    std::optional<bool> emergency_stop;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_until(lock, std::min(next_command, next_health), [&] {
        return pending_states_ > 0 || goal_ || emergency_stop_ || stop.load();
      });
      inbox.swap(states_);
      pending_states_ = 0;
      goal.swap(goal_);
      emergency_stop.swap(emergency_stop_);
    }
    const WallTime now = wallNow();
    if (goal) {
      core_.onGoal(*goal);
      char line[96];
      std::snprintf(line, sizeof line, "goal (%.3f, %.3f) m at %.2f m/s", goal->goal_W.x(),
                    goal->goal_W.y(), goal->preferred_speed);
      log::logLimited(log::Level::kInfo, "goal", kErrorLogPeriod, line);
    }
    if (emergency_stop) core_.onEmergencyStop(*emergency_stop);
    // Within one batch the other robots' states go first, so that the own state of a frame is
    // planned against the same frame's neighbours when they arrived together.
    states.clear();
    for (auto& [robot_id, state] : inbox) {
      if (state && robot_id != settings_.core.robot_id) states.push_back(std::move(*state));
    }
    if (const auto own = inbox.find(settings_.core.robot_id); own != inbox.end() && own->second) {
      states.push_back(std::move(*own->second));
    }
    for (auto& entry : inbox) entry.second.reset();
    for (const ObservedState& state : states) {
      if (const auto output = core_.onState(state, now)) {
        publish(*output, now);
        next_command = Clock::now() + period;
      }
    }
    states.clear();
    // A stop from the e-stop is sent at once, not at the next period.
    if (emergency_stop && *emergency_stop) next_command = Clock::now();
    if (Clock::now() >= next_command) {
      publish(core_.hold(now), now);
      next_command = Clock::now() + period;
    }
    if (Clock::now() >= next_health) {
      publishHealth(now);
      next_health = Clock::now() + health_period;
    }
  }
  WheelOutput stop_output;
  publish(stop_output, wallNow());
}

}  // namespace hrvo::agent
