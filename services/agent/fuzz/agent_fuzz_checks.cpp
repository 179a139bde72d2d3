// SPDX-License-Identifier: Apache-2.0
#include "agent_fuzz_checks.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>

#include "agent_config.h"
#include "hrvo/agent/agent_core.h"
#include "hrvo/config/yaml_map.h"
#include "hrvo/dds/error.h"
#include "hrvo/fuzz/fuzz_input.h"

namespace hrvo::agent::fuzz {
namespace {

using hrvo::fuzz::FuzzInput;
using hrvo::fuzz::Problem;

constexpr int kOwnId = 1;
const WallTime kNow0 = wallTimeAt(1.7e9);  // wall clock, as the node passes it

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): what went wrong, then its detail.
Problem problem(std::string_view what, std::string_view detail = {}) {
  std::string text(what);
  if (!detail.empty()) {
    text += ": ";
    text += detail;
  }
  return text;
}

std::string describe(const WheelOutput& out) {
  std::string text = "left ";
  text += std::to_string(out.left);
  text += ", right ";
  text += std::to_string(out.right);
  text += ", stop ";
  text += toString(out.stop);
  return text;
}

Problem checkWheels(const WheelOutput& out, const AgentConfig& config) {
  if (!std::isfinite(out.left) || !std::isfinite(out.right)) {
    return problem("non-finite wheel speed", describe(out));
  }
  const double limit = config.max_wheel_speed * (1.0 + 1e-9);
  if (std::abs(out.left) > limit || std::abs(out.right) > limit) {
    return problem("wheel speed beyond max_wheel_speed", describe(out));
  }
  if (out.stop != StopReason::kNone && (out.left != 0.0 || out.right != 0.0)) {
    return problem("a stop with non-zero wheel speeds", describe(out));
  }
  return std::nullopt;
}

bool same(const WheelOutput& a, const WheelOutput& b) {
  return a.left == b.left && a.right == b.right && a.stop == b.stop &&
         a.state_capture_time == b.state_capture_time;
}

/// Any stamp a message can carry (builtin_interfaces/Time: int32 seconds, nanoseconds < 1e9).
WallTime anyStamp(FuzzInput& in) {
  return WallTime(std::chrono::seconds(static_cast<std::int32_t>(in.u32())) +
                  std::chrono::nanoseconds(in.u32() % 1'000'000'000U));
}

/// A capture time: recent (valid), in the past, in the far future, or any stamp.
WallTime captureTime(FuzzInput& in, WallTime now) {
  switch (in.index(4)) {
    case 0:
      return now - fromSeconds(in.uniform(0.0, 0.3));
    case 1:
      return now - fromSeconds(in.uniform(1.0, 1e6));
    case 2:
      return now + fromSeconds(in.uniform(1.0, 1e8));
    default:
      return anyStamp(in);
  }
}

/// Half the samples are plausible throughout; the others may carry a hostile value in any field.
ObservedState randomState(FuzzInput& in, WallTime now) {
  const bool hostile = in.flag();
  const auto number = [&](double low, double high) {
    return hostile ? in.number(low, high) : in.uniform(low, high);
  };
  ObservedState s;
  s.robot_id = hostile ? in.id(0, 4) : static_cast<int>(in.index(5));
  s.capture_time = hostile ? captureTime(in, now) : now - fromSeconds(in.uniform(0.0, 0.2));
  s.sequence_number = in.u32();
  s.p_W = {number(-3.0, 3.0), number(-3.0, 3.0)};
  s.heading = number(-4.0, 4.0);
  s.v_W = {number(-0.5, 0.5), number(-0.5, 0.5)};
  for (int i = 0; i < 4; ++i) s.covariance(i, i) = number(0.0, 1e-3);
  if (in.flag()) s.covariance(0, 1) = s.covariance(1, 0) = number(-1e-4, 1e-4);
  s.radius = number(0.05, 0.3);
  s.cooperative = in.flag();
  // The camera may have lost it: measured, predicted since some earlier frame, or gone.
  switch (in.index(3)) {
    case 0:
      break;
    case 1:
      s.status = TrackStatus::kPredicted;
      s.last_seen_time =
          hostile ? anyStamp(in) : s.capture_time - fromSeconds(in.uniform(0.0, 5.0));
      break;
    default:
      s.status = TrackStatus::kLeftView;
      s.last_seen_time = s.capture_time - fromSeconds(in.uniform(0.0, 2.0));
      break;
  }
  return s;
}

// Stamped outside the window the agent takes around its clock.
bool untimely(const ObservedState& s, WallTime now, const AgentConfig& config) {
  const double ahead = seconds(s.capture_time - now);
  return ahead > config.accepted_stamps.max_ahead || -ahead > config.accepted_stamps.max_behind;
}

bool invalid(const ObservedState& s) {
  const bool finite = s.p_W.allFinite() && s.v_W.allFinite() && std::isfinite(s.heading) &&
                      s.covariance.allFinite() && std::isfinite(s.radius);
  const WallTime last_seen = s.last_seen_time.value_or(s.capture_time);
  return !finite || s.robot_id < 0 || !(s.radius > 0.0) ||
         (s.covariance.diagonal().array() < 0.0).any() || s.capture_time <= WallTime() ||
         last_seen <= WallTime() || last_seen > s.capture_time;
}

std::uint64_t dropped(const AgentCounters& c) {
  return c.dropped_not_finite + c.dropped_out_of_range + c.dropped_stale + c.dropped_untimely;
}

}  // namespace

Problem checkAgentSamples(std::span<const std::uint8_t> input) {
  FuzzInput in(input);
  AgentConfig config;
  config.robot_id = kOwnId;
  AgentCore core(config);
  WallTime now = kNow0;
  std::optional<WallTime> own_capture;
  for (int event = 0; event < 500 && !in.empty(); ++event) {
    const WheelOutput before = core.hold(now);
    const AgentCounters counters = core.counters();
    switch (in.index(6)) {
      case 0:
      case 1: {
        const ObservedState s = randomState(in, now);
        const bool bad = invalid(s) || untimely(s, now, config);
        const bool stale_own = !bad && s.robot_id == kOwnId && own_capture &&
                               !(s.capture_time > *own_capture);
        const std::optional<WheelOutput> out = core.onState(s, now);
        if (core.counters().states_received != counters.states_received + 1) {
          return problem("a state sample was not counted");
        }
        if (core.trackedRobots() > AgentCore::kMaxTrackedRobots) {
          return problem("more robots tracked than kMaxTrackedRobots");
        }
        if (out) {
          if (Problem p = checkWheels(*out, config)) return p;
        }
        if (bad || stale_own) {
          if (out) return problem("an invalid or stale state gave wheel speeds", describe(*out));
          if (dropped(core.counters()) != dropped(counters) + 1) {
            return problem("an invalid or stale state was not counted as dropped");
          }
          if (!same(core.hold(now), before)) {
            return problem("an invalid or stale state changed the output", describe(before));
          }
        } else if (s.robot_id == kOwnId) {
          own_capture = s.capture_time;
        }
        break;
      }
      case 2: {
        GoalInput goal;
        const bool hostile = in.flag();
        const auto number = [&](double low, double high) {
          return hostile ? in.number(low, high) : in.uniform(low, high);
        };
        goal.robot_id = hostile ? in.id(0, 4) : kOwnId;
        goal.goal_W = {number(-3.0, 3.0), number(-3.0, 3.0)};
        goal.preferred_speed = number(0.05, 0.5);
        const bool bad = !goal.goal_W.allFinite() || !std::isfinite(goal.preferred_speed) ||
                         !(goal.preferred_speed > 0.0);
        core.onGoal(goal);
        if (goal.robot_id != kOwnId || bad) {
          if (!same(core.hold(now), before)) {
            return problem("a goal of another robot or an invalid goal changed the output");
          }
        }
        if (goal.robot_id == kOwnId && bad &&
            core.counters().goals_dropped != counters.goals_dropped + 1) {
          return problem("an invalid goal was not counted as dropped");
        }
        break;
      }
      case 3:
        core.onEmergencyStop(in.index(4) == 0);
        break;
      case 4:
        now += fromSeconds(in.uniform(0.0, 0.2));
        break;
      default:
        if (Problem p = checkWheels(core.hold(now), config)) return p;
        break;
    }
  }
  return checkWheels(core.hold(now), config);
}

Problem checkAgentConfigText(std::span<const std::uint8_t> input) {
  static hrvo::fuzz::ScratchConfig scratch(HRVO_CONFIG_DIR, "agent");
  const std::filesystem::path& file =
      scratch.write({reinterpret_cast<const char*>(input.data()), input.size()});
  std::optional<AgentSettings> settings;
  if (Problem p = hrvo::fuzz::checkLoad<config::ConfigError, dds::DdsConfigError>(
          file.string(), [&] { settings = loadAgentSettings(file, kOwnId); })) {
    return p;
  }
  if (!settings) return std::nullopt;
  const AgentConfig& c = settings->core;
  for (const double positive : {c.wheel_base, c.max_wheel_speed, c.goal_radius, c.neighbor_dist,
                                c.stale_after, c.default_cycle, c.tau_cycles,
                                settings->command_period, settings->health_period}) {
    if (!(std::isfinite(positive) && positive > 0.0)) {
      return problem("loaded a setting that is not > 0");
    }
  }
  if (c.max_neighbors < 0 || settings->dds.domain_id < 0 || settings->dds.domain_id > 232) {
    return problem("loaded max_neighbors or domain_id out of range");
  }
  return std::nullopt;
}

std::vector<std::string> agentConfigSeeds() {
  return {hrvo::fuzz::readText(HRVO_CONFIG_DIR "/agent/agent.yaml")};
}

}  // namespace hrvo::agent::fuzz
