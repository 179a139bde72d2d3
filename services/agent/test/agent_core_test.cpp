#include "agent_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hrvo::agent {
namespace {

constexpr double kT0 = 1.7e9;  // [s] a wall-clock time, like DDS stamps

ObservedState stateOf(int id, double t, Eigen::Vector2d p, double heading, Eigen::Vector2d v,
                      bool cooperative = true) {
  ObservedState state;
  state.robot_id = id;
  state.capture_time = t;
  state.p_W = p;
  state.heading = heading;
  state.v_W = v;
  state.radius = 0.17;
  state.cooperative = cooperative;
  state.covariance = Eigen::Matrix4d::Identity() * 1e-6;
  return state;
}

AgentConfig configFor(int id) {
  AgentConfig config;
  config.robot_id = id;
  return config;
}

TEST(AgentCore, WaitsWithWheelsStoppedUntilItsOwnStateArrives) {
  AgentCore core(configFor(7));
  EXPECT_FALSE(core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), kT0).has_value());
  const WheelOutput held = core.hold(kT0);
  EXPECT_EQ(held.stop, StopReason::kNoOwnState);
  EXPECT_EQ(held.left, 0.0);
  EXPECT_EQ(held.right, 0.0);
  EXPECT_FALSE(core.seenOwnState());
}

TEST(AgentCore, StopsWithoutGoalAndDrivesStraightToIt) {
  AgentCore core(configFor(1));
  auto output = core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), kT0);
  ASSERT_TRUE(output);
  EXPECT_EQ(output->stop, StopReason::kNoGoal);
  EXPECT_EQ(output->left, 0.0);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  output = core.onState(stateOf(1, kT0 + 1.0 / 15, {0, 0}, 0, {0, 0}), kT0 + 1.0 / 15);
  ASSERT_TRUE(output);
  EXPECT_EQ(output->stop, StopReason::kNone);
  // Heading already towards the goal: dtheta = 0, both wheels at |v_new| = 0.25.
  EXPECT_NEAR(output->left, 0.25, 1e-9);
  EXPECT_NEAR(output->right, 0.25, 1e-9);
  EXPECT_DOUBLE_EQ(output->state_capture_time, kT0 + 1.0 / 15);
}

// dt comes from the frame stamps: frames 0.2 s apart give tau = 0.6 s. Goal at 45 degrees:
// v_r - v_l = 0.26 (pi / 4) / 0.6 = 0.3403, v_r + v_l = 0.5 -> v_r = 0.4202, v_l = 0.0798.
// (With the default 1/15 s cycle, tau = 0.2 s and the robot would rotate in place instead.)
TEST(AgentCore, TauFollowsTheMeasuredFramePeriod) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 3.0}, 0.25});
  const auto first = core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), kT0);
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(first->right, 0.5);  // default dt: rotate in place
  EXPECT_DOUBLE_EQ(first->left, -0.5);
  const auto second = core.onState(stateOf(1, kT0 + 0.2, {0, 0}, 0, {0, 0}), kT0 + 0.2);
  ASSERT_TRUE(second);
  // Tolerance: a 1.7e9 s stamp carries ~2e-7 s of rounding into dt.
  const double difference = 0.26 * (std::numbers::pi / 4) / 0.6;
  EXPECT_NEAR(second->right, 0.25 + difference / 2, 1e-6);
  EXPECT_NEAR(second->left, 0.25 - difference / 2, 1e-6);
}

// Exactly head-on: both agents, each with the other's state, turn to their own right (clockwise:
// right wheel slower).
TEST(AgentCore, HeadOnAgentsTurnTheSameWay) {
  AgentCore a(configFor(1));
  AgentCore b(configFor(2));
  a.onGoal({1, {2.0, 0.0}, 0.25});
  b.onGoal({2, {-2.0, 0.0}, 0.25});
  const auto state_a = stateOf(1, kT0, {-1.0, 0.0}, 0.0, {0.25, 0.0});
  const auto state_b = stateOf(2, kT0, {1.0, 0.0}, std::numbers::pi, {-0.25, 0.0});
  a.onState(state_b, kT0);
  b.onState(state_a, kT0);
  const auto out_a = a.onState(state_a, kT0);
  const auto out_b = b.onState(state_b, kT0);
  ASSERT_TRUE(out_a && out_b);
  EXPECT_LT(out_a->right, out_a->left);
  EXPECT_LT(out_b->right, out_b->left);
  EXPECT_NEAR(out_a->right, out_b->right, 1e-9);  // mirror images of each other
  EXPECT_NEAR(out_a->left, out_b->left, 1e-9);
}

// A neighbour crossing from the right: as a non-cooperative obstacle (VO, full responsibility) it
// makes the agent turn harder than as a cooperative robot (HRVO, shared).
TEST(AgentCore, NonCooperativeObstacleIsAvoidedWithFullResponsibility) {
  auto turnFor = [](bool cooperative) {
    AgentCore core(configFor(1));
    core.onGoal({1, {3.0, 0.0}, 0.25});
    core.onState(stateOf(9, kT0, {1.0, -1.0}, std::numbers::pi / 2, {0.0, 0.25}, cooperative), kT0);
    const auto output = core.onState(stateOf(1, kT0, {0.0, 0.0}, 0.0, {0.25, 0.0}), kT0);
    EXPECT_TRUE(output);
    return std::abs(output->right - output->left);
  };
  EXPECT_GT(turnFor(false), turnFor(true) + 1e-3);
}

TEST(AgentCore, StaleOwnStateStopsAndAFreshOneResumes) {
  AgentConfig config = configFor(1);
  config.stale_after = 0.5;
  AgentCore core(config);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ASSERT_EQ(core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), kT0)->stop, StopReason::kNone);
  EXPECT_EQ(core.hold(kT0 + 0.4).stop, StopReason::kNone);
  const WheelOutput held = core.hold(kT0 + 0.6);
  EXPECT_EQ(held.stop, StopReason::kStaleState);
  EXPECT_EQ(held.left, 0.0);
  EXPECT_EQ(held.right, 0.0);
  // A state that is already too old when it arrives does not move the robot either.
  EXPECT_EQ(core.onState(stateOf(1, kT0 + 0.1, {0, 0}, 0, {0, 0}), kT0 + 0.7)->stop,
            StopReason::kStaleState);
  EXPECT_EQ(core.onState(stateOf(1, kT0 + 0.7, {0, 0}, 0, {0, 0}), kT0 + 0.7)->stop,
            StopReason::kNone);
}

TEST(AgentCore, EmergencyStopHoldsUntilReleased) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 0.0}, 0.25});
  core.onEmergencyStop(true);
  const auto stopped = core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), kT0);
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->stop, StopReason::kEmergencyStop);
  EXPECT_EQ(stopped->left, 0.0);
  core.onEmergencyStop(false);
  const auto driving = core.onState(stateOf(1, kT0 + 0.1, {0, 0}, 0, {0, 0}), kT0 + 0.1);
  ASSERT_TRUE(driving);
  EXPECT_EQ(driving->stop, StopReason::kNone);
  EXPECT_GT(driving->left, 0.0);
}

TEST(AgentCore, ArrivedStaysStoppedUntilADifferentGoal) {
  AgentCore core(configFor(1));
  core.onGoal({1, {1.0, 0.0}, 0.25});
  EXPECT_EQ(core.onState(stateOf(1, kT0, {0.98, 0.0}, 0, {0, 0}), kT0)->stop, StopReason::kArrived);
  // Pushed a little off the goal, it still does not move: it has arrived.
  EXPECT_EQ(core.onState(stateOf(1, kT0 + 0.1, {0.9, 0.0}, 0, {0, 0}), kT0 + 0.1)->stop,
            StopReason::kArrived);
  core.onGoal({1, {1.0, 0.0}, 0.25});  // the same goal again
  EXPECT_EQ(core.hold(kT0 + 0.1).stop, StopReason::kArrived);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  EXPECT_EQ(core.onState(stateOf(1, kT0 + 0.2, {0.9, 0.0}, 0, {0, 0}), kT0 + 0.2)->stop,
            StopReason::kNone);
}

TEST(AgentCore, BadStatesAreDroppedAndCountedNeverMoveTheRobot) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ASSERT_TRUE(core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), kT0));

  auto nan_state = stateOf(1, kT0 + 0.1, {NAN, 0}, 0, {0, 0});
  EXPECT_FALSE(core.onState(nan_state, kT0 + 0.1));
  auto inf_cov = stateOf(2, kT0 + 0.1, {1, 1}, 0, {0, 0});
  inf_cov.covariance(0, 0) = INFINITY;
  EXPECT_FALSE(core.onState(inf_cov, kT0 + 0.1));
  auto no_radius = stateOf(2, kT0 + 0.1, {1, 1}, 0, {0, 0});
  no_radius.radius = 0.0;
  EXPECT_FALSE(core.onState(no_radius, kT0 + 0.1));
  auto negative_id = stateOf(-4, kT0 + 0.1, {1, 1}, 0, {0, 0});
  EXPECT_FALSE(core.onState(negative_id, kT0 + 0.1));
  auto unset_stamp = stateOf(2, 0.0, {1, 1}, 0, {0, 0});
  EXPECT_FALSE(core.onState(unset_stamp, kT0 + 0.1));
  EXPECT_FALSE(core.onState(stateOf(1, kT0 - 1.0, {0, 0}, 0, {0, 0}), kT0 + 0.1));  // backwards

  const AgentCounters& counters = core.counters();
  EXPECT_EQ(counters.dropped_not_finite, 2u);
  EXPECT_EQ(counters.dropped_out_of_range, 3u);
  EXPECT_EQ(counters.dropped_stale, 1u);
  EXPECT_EQ(counters.states_received, 7u);

  core.onGoal({1, {NAN, 0.0}, 0.25});
  core.onGoal({1, {1.0, 0.0}, -1.0});
  EXPECT_EQ(core.counters().goals_dropped, 2u);
  // The last good goal still holds.
  EXPECT_EQ(core.hold(kT0 + 0.1).stop, StopReason::kNone);
}

// Hostile random ids cannot grow the agent without bound: at most kMaxTrackedRobots others are
// kept (the rest dropped and counted), and others silent for 2 * stale_after are forgotten when
// a new robot shows up.
TEST(AgentCore, TrackedRobotsAreBoundedAndStaleOnesForgotten) {
  AgentConfig config = configFor(1);
  config.stale_after = 0.5;
  AgentCore core(config);
  constexpr int kFlood = 5000;
  for (int i = 0; i < kFlood; ++i) {
    core.onState(stateOf(1000 + i, kT0, {0, 0}, 0, {0, 0}), kT0);
  }
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots);
  EXPECT_EQ(core.counters().dropped_out_of_range, kFlood - AgentCore::kMaxTrackedRobots);
  // A tracked robot keeps its slot while it is full.
  core.onState(stateOf(1000, kT0 + 0.1, {0, 0}, 0, {0, 0}), kT0 + 0.1);
  EXPECT_EQ(core.counters().dropped_out_of_range, kFlood - AgentCore::kMaxTrackedRobots);

  // 1.05 s later every flood state but robot 1000's (0.95 s old) is useless: a new robot makes
  // room.
  core.onState(stateOf(2, kT0 + 1.05, {1, 0}, 0, {0, 0}), kT0 + 1.05);
  EXPECT_EQ(core.trackedRobots(), 2u);
  core.onState(stateOf(3, kT0 + 1.2, {2, 0}, 0, {0, 0}), kT0 + 1.2);
  EXPECT_EQ(core.trackedRobots(), 2u);  // 1000 is 1.1 s old: forgotten; 2 and 3 kept
  core.onState(stateOf(4, kT0 + 2.1, {2, 0}, 0, {0, 0}), kT0 + 2.1);
  EXPECT_EQ(core.trackedRobots(), 2u);  // 2 is 1.05 s old: forgotten; 3 and 4 kept
}

// Forgetting never drops a neighbour the plan would still use: robot 2's state 0.9 s old at `now`
// is within stale_after of an own state 0.4 s old, and it is avoided.
TEST(AgentCore, ANeighbourStillUsableIsKept) {
  auto turnWith = [](bool with_neighbour) {
    AgentConfig config = configFor(1);
    config.stale_after = 0.5;
    AgentCore core(config);
    core.onGoal({1, {3.0, 0.0}, 0.25});
    if (with_neighbour) core.onState(stateOf(2, kT0, {0.6, 0.0}, 0.0, {0, 0}), kT0);
    core.onState(stateOf(3, kT0 + 0.9, {-3.0, 3.0}, 0.0, {0, 0}), kT0 + 0.9);  // new: prunes
    const auto output = core.onState(stateOf(1, kT0 + 0.5, {0, 0}, 0, {0.25, 0}), kT0 + 0.9);
    EXPECT_TRUE(output);
    EXPECT_EQ(output->stop, StopReason::kNone);
    return std::abs(output->right - output->left);
  };
  EXPECT_GT(turnWith(true), turnWith(false) + 1e-3);
}

}  // namespace
}  // namespace hrvo::agent
