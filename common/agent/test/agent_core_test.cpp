// SPDX-License-Identifier: Apache-2.0
#include "hrvo/agent/agent_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace hrvo::agent {
namespace {

constexpr double kT0 = 1.7e9;  // [s] a wall-clock time, like DDS stamps

WallTime at(double seconds_since_epoch) { return wallTimeAt(seconds_since_epoch); }

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an id, then a time, as ObservedState.
ObservedState stateOf(int id, double t, const Eigen::Vector2d& p, double heading,
                      const Eigen::Vector2d& v, bool cooperative = true) {
  ObservedState state;
  state.robot_id = id;
  state.capture_time = at(t);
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
  EXPECT_FALSE(core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), at(kT0)).has_value());
  const WheelOutput held = core.hold(at(kT0));
  EXPECT_EQ(held.stop, StopReason::kNoOwnState);
  EXPECT_EQ(held.left, 0.0);
  EXPECT_EQ(held.right, 0.0);
  EXPECT_FALSE(core.seenOwnState());
}

TEST(AgentCore, StopsWithoutGoalAndDrivesStraightToIt) {
  AgentCore core(configFor(1));
  auto output = core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), at(kT0));
  ASSERT_TRUE(output);
  EXPECT_EQ(output->stop, StopReason::kNoGoal);
  EXPECT_EQ(output->left, 0.0);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  output = core.onState(stateOf(1, kT0 + 1.0 / 15, {0, 0}, 0, {0, 0}), at(kT0 + 1.0 / 15));
  ASSERT_TRUE(output);
  EXPECT_EQ(output->stop, StopReason::kNone);
  // Heading already towards the goal: dtheta = 0, both wheels at |v_new| = 0.25.
  EXPECT_NEAR(output->left, 0.25, 1e-9);
  EXPECT_NEAR(output->right, 0.25, 1e-9);
  EXPECT_EQ(output->state_capture_time, at(kT0 + 1.0 / 15));
}

// dt comes from the frame stamps: frames 0.2 s apart give tau = 0.6 s. Goal at 45 degrees:
// v_r - v_l = 0.26 (pi / 4) / 0.6 = 0.3403, v_r + v_l = 0.5 -> v_r = 0.4202, v_l = 0.0798.
// (With the default 1/15 s cycle, tau = 0.2 s and the robot would rotate in place instead.)
TEST(AgentCore, TauFollowsTheMeasuredFramePeriod) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 3.0}, 0.25});
  const auto first = core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), at(kT0));
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(first->right, 0.5);  // default dt: rotate in place
  EXPECT_DOUBLE_EQ(first->left, -0.5);
  const auto second = core.onState(stateOf(1, kT0 + 0.2, {0, 0}, 0, {0, 0}), at(kT0 + 0.2));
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
  a.onState(state_b, at(kT0));
  b.onState(state_a, at(kT0));
  const auto out_a = a.onState(state_a, at(kT0));
  const auto out_b = b.onState(state_b, at(kT0));
  ASSERT_TRUE(out_a && out_b);
  EXPECT_LT(out_a->right, out_a->left);
  EXPECT_LT(out_b->right, out_b->left);
  EXPECT_NEAR(out_a->right, out_b->right, 1e-9);  // mirror images of each other
  EXPECT_NEAR(out_a->left, out_b->left, 1e-9);
}

// A neighbour crossing from the right: as a non-cooperative obstacle (VO, full responsibility) it
// makes the agent turn harder than as a cooperative robot (HRVO, shared).
TEST(AgentCore, NonCooperativeObstacleIsAvoidedWithFullResponsibility) {
  auto turn_for = [](bool cooperative) {
    AgentCore core(configFor(1));
    core.onGoal({1, {3.0, 0.0}, 0.25});
    core.onState(stateOf(9, kT0, {1.0, -1.0}, std::numbers::pi / 2, {0.0, 0.25}, cooperative), at(kT0));
    const auto output = core.onState(stateOf(1, kT0, {0.0, 0.0}, 0.0, {0.25, 0.0}), at(kT0));
    EXPECT_TRUE(output);
    return std::abs(output->right - output->left);
  };
  EXPECT_GT(turn_for(false), turn_for(true) + 1e-3);
}

TEST(AgentCore, StaleOwnStateStopsAndAFreshOneResumes) {
  AgentConfig config = configFor(1);
  config.stale_after = 0.5;
  AgentCore core(config);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ASSERT_EQ(core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), at(kT0))->stop, StopReason::kNone);
  EXPECT_EQ(core.hold(at(kT0 + 0.4)).stop, StopReason::kNone);
  const WheelOutput held = core.hold(at(kT0 + 0.6));
  EXPECT_EQ(held.stop, StopReason::kStaleState);
  EXPECT_EQ(held.left, 0.0);
  EXPECT_EQ(held.right, 0.0);
  // A state that is already too old when it arrives does not move the robot either.
  EXPECT_EQ(core.onState(stateOf(1, kT0 + 0.1, {0, 0}, 0, {0, 0}), at(kT0 + 0.7))->stop,
            StopReason::kStaleState);
  EXPECT_EQ(core.onState(stateOf(1, kT0 + 0.7, {0, 0}, 0, {0, 0}), at(kT0 + 0.7))->stop,
            StopReason::kNone);
}

TEST(AgentCore, EmergencyStopHoldsUntilReleased) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 0.0}, 0.25});
  core.onEmergencyStop(true);
  const auto stopped = core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), at(kT0));
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->stop, StopReason::kEmergencyStop);
  EXPECT_EQ(stopped->left, 0.0);
  core.onEmergencyStop(false);
  const auto driving = core.onState(stateOf(1, kT0 + 0.1, {0, 0}, 0, {0, 0}), at(kT0 + 0.1));
  ASSERT_TRUE(driving);
  EXPECT_EQ(driving->stop, StopReason::kNone);
  EXPECT_GT(driving->left, 0.0);
}

TEST(AgentCore, AtTheGoalItStandsStillAndDrivesBackWhenPushedOff) {
  AgentCore core(configFor(1));
  core.onGoal({1, {1.0, 0.0}, 0.25});
  const auto at_goal = core.onState(stateOf(1, kT0, {0.98, 0.0}, 0, {0, 0}), at(kT0));
  ASSERT_TRUE(at_goal);
  EXPECT_EQ(at_goal->stop, StopReason::kNone);
  EXPECT_TRUE(at_goal->at_goal);
  EXPECT_EQ(at_goal->left, 0.0);
  EXPECT_EQ(at_goal->right, 0.0);
  // Pushed 10 cm off the goal (beyond goal_radius 5 cm), facing it: it drives back, and it does
  // not rest at 4 cm (it rests within half the goal radius).
  const auto pushed = core.onState(stateOf(1, kT0 + 0.1, {0.9, 0.0}, 0, {0, 0}), at(kT0 + 0.1));
  ASSERT_TRUE(pushed);
  EXPECT_FALSE(pushed->at_goal);
  EXPECT_GT(pushed->left, 0.0);
  EXPECT_GT(pushed->right, 0.0);
  const auto nearly = core.onState(stateOf(1, kT0 + 0.2, {0.96, 0.0}, 0, {0, 0}), at(kT0 + 0.2));
  ASSERT_TRUE(nearly);
  EXPECT_FALSE(nearly->at_goal);
  EXPECT_GT(nearly->left, 0.0);
  const auto back = core.onState(stateOf(1, kT0 + 0.3, {0.99, 0.0}, 0, {0, 0}), at(kT0 + 0.3));
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->at_goal);
  // At rest, 3.5 cm off it stays.
  const auto resting = core.onState(stateOf(1, kT0 + 0.4, {0.965, 0.0}, 0, {0, 0}), at(kT0 + 0.4));
  ASSERT_TRUE(resting);
  EXPECT_TRUE(resting->at_goal);
  EXPECT_EQ(resting->left, 0.0);
  // Pushed to 4.5 cm, inside goal_radius but near its edge (where a few millimetres of estimate
  // error would put it outside in truth), it drives back.
  const auto edge = core.onState(stateOf(1, kT0 + 0.5, {0.955, 0.0}, 0, {0, 0}), at(kT0 + 0.5));
  ASSERT_TRUE(edge);
  EXPECT_FALSE(edge->at_goal);
  EXPECT_GT(edge->left, 0.0);
}

TEST(AgentCore, AtTheGoalItStepsAsideForARobotComingThrough) {
  // Robot 1 stands on its goal; robot 2 drives at it head-on at 0.25 m/s from 1 m away.
  AgentCore core(configFor(1));
  core.onGoal({1, {0.0, 0.0}, 0.25});
  core.onState(stateOf(2, kT0, {1.0, 0.0}, std::numbers::pi, {-0.25, 0.0}), at(kT0));
  const auto out = core.onState(stateOf(1, kT0, {0.0, 0.0}, std::numbers::pi / 2, {0, 0}), at(kT0));
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->at_goal);
  // It takes its share: a velocity off the line of approach, so its wheels turn.
  EXPECT_GT(out->velocity.norm(), 0.02);
  EXPECT_GT(std::abs(out->velocity.y()), 0.01);
  EXPECT_TRUE(out->left != 0.0 || out->right != 0.0);
  // The test can fail: with nobody near, the same robot stays put.
  AgentCore alone(configFor(1));
  alone.onGoal({1, {0.0, 0.0}, 0.25});
  const auto still = alone.onState(stateOf(1, kT0, {0.0, 0.0}, std::numbers::pi / 2, {0, 0}), at(kT0));
  ASSERT_TRUE(still);
  EXPECT_EQ(still->velocity.norm(), 0.0);
}

TEST(AgentCore, AtRestTheEstimatesNoiseDoesNotMoveIt) {
  // Robots resting on their goals 0.6 m apart; the neighbour's velocity estimate has 4 mm/s of
  // noise towards this robot. At rest (v = 0) that is a collision 45 s ahead (0.18 m gap at
  // 4 mm/s), inside an infinite-horizon cone, but not within rest_horizon: it does not move.
  const auto resting_next_to = [](double rest_horizon) {
    AgentConfig config = configFor(1);
    config.rest_horizon = rest_horizon;
    config.planner.obstacle.time_horizon = 0.0;  // every collision, however far ahead
    AgentCore core(config);
    core.onGoal({1, {0.0, 0.0}, 0.25});
    core.onState(stateOf(2, kT0, {0.6, 0.0}, 0, {-0.004, 0.0}), at(kT0));
    return *core.onState(stateOf(1, kT0, {0.0, 0.0}, 0, {0.0, 0.0}), at(kT0));
  };
  const WheelOutput out = resting_next_to(10.0);
  EXPECT_TRUE(out.at_goal);
  EXPECT_EQ(out.left, 0.0);
  EXPECT_EQ(out.right, 0.0);
  EXPECT_EQ(out.velocity.norm(), 0.0);
  // The test can fail: reacting to every future contact, it creeps away.
  EXPECT_GT(resting_next_to(INFINITY).velocity.norm(), 0.0);
}

TEST(AgentCore, PlanningAgainstGivenStatesChoosesAsAgainstKeptOnes) {
  // onOwnState with the other robots handed in as predicted for the own state's frame (any
  // order, extra far ones included) picks the same neighbours and velocity as onState with the
  // states kept from onState.
  AgentConfig config = configFor(1);
  config.max_neighbors = 3;
  AgentCore kept(config), given(config);
  kept.onGoal({1, {3.0, 0.0}, 0.25});
  given.onGoal({1, {3.0, 0.0}, 0.25});
  std::vector<ObservedState> others;
  for (int k = 0; k < 8; ++k) {
    const double angle = 0.7 * k;
    others.push_back(stateOf(10 + k, kT0, {(0.5 + 0.3 * k) * std::cos(angle),
                                           (0.5 + 0.3 * k) * std::sin(angle)},
                             0, {0.1 * std::sin(k), -0.05 * k}));
  }
  for (const ObservedState& other : others) kept.onState(other, at(kT0));
  std::reverse(others.begin(), others.end());
  const ObservedState own = stateOf(1, kT0, {0, 0}, 0, {0.2, 0});
  const auto a = kept.onState(own, at(kT0));
  std::vector<PredictedNeighbor> predicted;
  predicted.reserve(others.size());
  for (const ObservedState& other : others) {
    predicted.push_back(predictNeighbor(other, own.capture_time, given.neighborPolicy()));
  }
  const auto b = given.onOwnState(own, at(kT0), predicted);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(kept.lastNeighbors().size(), 3u);
  ASSERT_EQ(given.lastNeighbors().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(kept.lastNeighbors()[k].state.p_W, given.lastNeighbors()[k].state.p_W);
  }
  EXPECT_EQ(a->velocity, b->velocity);
  EXPECT_EQ(a->left, b->left);
  // Another robot's state is not an own state.
  EXPECT_FALSE(given.onOwnState(others[0], at(kT0 + 0.1), predicted));
}

TEST(AgentCore, BadStatesAreDroppedAndCountedNeverMoveTheRobot) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ASSERT_TRUE(core.onState(stateOf(1, kT0, {0, 0}, 0, {0, 0}), at(kT0)));

  auto nan_state = stateOf(1, kT0 + 0.1, {NAN, 0}, 0, {0, 0});
  EXPECT_FALSE(core.onState(nan_state, at(kT0 + 0.1)));
  auto inf_cov = stateOf(2, kT0 + 0.1, {1, 1}, 0, {0, 0});
  inf_cov.covariance(0, 0) = INFINITY;
  EXPECT_FALSE(core.onState(inf_cov, at(kT0 + 0.1)));
  auto no_radius = stateOf(2, kT0 + 0.1, {1, 1}, 0, {0, 0});
  no_radius.radius = 0.0;
  EXPECT_FALSE(core.onState(no_radius, at(kT0 + 0.1)));
  auto negative_id = stateOf(-4, kT0 + 0.1, {1, 1}, 0, {0, 0});
  EXPECT_FALSE(core.onState(negative_id, at(kT0 + 0.1)));
  auto unset_stamp = stateOf(2, 0.0, {1, 1}, 0, {0, 0});
  EXPECT_FALSE(core.onState(unset_stamp, at(kT0 + 0.1)));
  EXPECT_FALSE(core.onState(stateOf(1, kT0 - 1.0, {0, 0}, 0, {0, 0}), at(kT0 + 0.1)));  // backwards

  const AgentCounters& counters = core.counters();
  EXPECT_EQ(counters.dropped_not_finite, 2u);
  EXPECT_EQ(counters.dropped_out_of_range, 3u);
  EXPECT_EQ(counters.dropped_stale, 1u);
  EXPECT_EQ(counters.states_received, 7u);

  core.onGoal({1, {NAN, 0.0}, 0.25});
  core.onGoal({1, {1.0, 0.0}, -1.0});
  EXPECT_EQ(core.counters().goals_dropped, 2u);
  // The last good goal still holds.
  EXPECT_EQ(core.hold(at(kT0 + 0.1)).stop, StopReason::kNone);
}

// One state stamped an hour ahead (here: placing the robot at its goal) must not take control:
// refused against the agent's own clock and counted, the true states after it keep planning. One
// an hour old for a robot never seen would enter grown by an hour of travel: refused too.
TEST(AgentCore, AStateFromAnotherTimeIsRefusedAndTheTrueStatesKeepControl) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ASSERT_TRUE(core.onState(stateOf(1, kT0, {0, 0}, 0, {0.25, 0}), at(kT0)));

  EXPECT_FALSE(core.onState(stateOf(1, kT0 + 3600, {3.0, 0}, 0, {0, 0}), at(kT0 + 0.05)));
  EXPECT_FALSE(core.onState(stateOf(2, kT0 - 3600, {1.0, 0}, 0, {0, 0}), at(kT0 + 0.05)));
  EXPECT_EQ(core.counters().dropped_untimely, 2u);
  EXPECT_EQ(core.trackedRobots(), 0u);
  ASSERT_TRUE(core.lastUntimelyOffset());
  EXPECT_NEAR(*core.lastUntimelyOffset(), -3600.05, 1e-6);

  const auto next = core.onState(stateOf(1, kT0 + 1.0 / 15, {0.017, 0}, 0, {0.25, 0}),
                                 at(kT0 + 1.0 / 15));
  ASSERT_TRUE(next);
  EXPECT_EQ(next->stop, StopReason::kNone);
  EXPECT_FALSE(next->at_goal);
  EXPECT_NEAR(next->left, 0.25, 1e-9);
}

// A stamp a little ahead (within max_ahead) is taken; the true states behind it are stale only
// until the clock has passed it: the agent recovers by itself.
TEST(AgentCore, AStampSlightlyAheadIsOvertakenByTheTrueStates) {
  AgentConfig config = configFor(1);
  config.accepted_stamps = {0.25, 2.0};
  AgentCore core(config);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ASSERT_TRUE(core.onState(stateOf(1, kT0 + 0.2, {0, 0}, 0, {0, 0}), at(kT0)));
  EXPECT_EQ(core.stopReason(at(kT0)), StopReason::kNone);  // ahead counts as fresh, not as negative age
  EXPECT_FALSE(core.onState(stateOf(1, kT0 + 0.1, {0, 0}, 0, {0, 0}), at(kT0 + 0.1)));
  EXPECT_EQ(core.counters().dropped_stale, 1u);
  EXPECT_TRUE(core.onState(stateOf(1, kT0 + 0.3, {0, 0}, 0, {0, 0}), at(kT0 + 0.3)));
  EXPECT_EQ(core.counters().dropped_untimely, 0u);
  // Just beyond the window: refused.
  EXPECT_FALSE(core.onState(stateOf(1, kT0 + 0.651, {0, 0}, 0, {0, 0}), at(kT0 + 0.4)));
  EXPECT_EQ(core.counters().dropped_untimely, 1u);
}

// Hostile random ids cannot grow the agent without bound: at most kMaxTrackedRobots others are
// kept (the rest dropped and counted). Silence alone frees no slot (a silent robot may be hidden,
// still there); a robot that left the view does.
TEST(AgentCore, TrackedRobotsAreBoundedAndOnlyThoseThatLeftTheViewForgotten) {
  AgentCore core(configFor(1));
  constexpr int kFlood = 5000;
  for (int i = 0; i < kFlood; ++i) {
    core.onState(stateOf(1000 + i, kT0, {0, 0}, 0, {0, 0}), at(kT0));
  }
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots);
  EXPECT_EQ(core.counters().dropped_out_of_range, kFlood - AgentCore::kMaxTrackedRobots);
  // A tracked robot keeps its slot while it is full.
  core.onState(stateOf(1000, kT0 + 0.1, {0, 0}, 0, {0, 0}), at(kT0 + 0.1));
  EXPECT_EQ(core.counters().dropped_out_of_range, kFlood - AgentCore::kMaxTrackedRobots);
  // An hour of silence later the flood is still kept: nothing says those robots are gone.
  core.onState(stateOf(2, kT0 + 3600, {1, 0}, 0, {0, 0}), at(kT0 + 3600));
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots);
  EXPECT_EQ(core.counters().dropped_out_of_range, kFlood - AgentCore::kMaxTrackedRobots + 1);
  // Robot 1000 leaves the view: its slot is free for robot 2.
  ObservedState left = stateOf(1000, kT0 + 3600, {0, 0}, 0, {0, 0});
  left.status = TrackStatus::kLeftView;
  left.last_seen_time = at(kT0 + 0.1);
  core.onState(left, at(kT0 + 3600));
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots - 1);
  EXPECT_EQ(core.counters().neighbors_left_view, 1u);
  core.onState(stateOf(2, kT0 + 3600.1, {1, 0}, 0, {0, 0}), at(kT0 + 3600.1));
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots);
}

// A flood of strange ids before the lab's robots appear takes only the places the lab leaves:
// the listed robots are tracked and avoided however many others came first.
TEST(AgentCore, AFloodOfStrangeIdsLeavesRoomForTheLabsRobots) {
  AgentConfig config = configFor(1);
  config.lab_ids = {3, 1, 2};
  AgentCore core(config);
  constexpr int kFlood = 5000;
  for (int i = 0; i < kFlood; ++i) {
    core.onState(stateOf(1000 + i, kT0, {50, 50}, 0, {0, 0}), at(kT0));
  }
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots - 2);  // 2 and 3 kept free
  core.onGoal({1, {5.0, 0.0}, 0.25});
  core.onState(stateOf(2, kT0 + 0.1, {1.0, 0.05}, 0, {0, 0}), at(kT0 + 0.1));
  core.onState(stateOf(3, kT0 + 0.1, {0.0, 3.0}, 0, {0, 0}), at(kT0 + 0.1));
  EXPECT_EQ(core.trackedRobots(), AgentCore::kMaxTrackedRobots);
  ASSERT_TRUE(core.onState(stateOf(1, kT0 + 0.1, {0, 0}, 0, {0.25, 0}), at(kT0 + 0.1)));
  // Robot 2, 1 m ahead on the way, is the nearest neighbour planned against.
  const auto neighbors = core.lastNeighbors();
  EXPECT_TRUE(std::any_of(neighbors.begin(), neighbors.end(), [](const NeighborDisc& n) {
    return (n.state.p_W - Vector2(1.0, 0.05)).norm() < 1e-6;
  }));
  // Without the list the same flood hides robot 2.
  AgentCore open(configFor(1));
  for (int i = 0; i < kFlood; ++i) {
    open.onState(stateOf(1000 + i, kT0, {50, 50}, 0, {0, 0}), at(kT0));
  }
  open.onState(stateOf(2, kT0 + 0.1, {1.0, 0.05}, 0, {0, 0}), at(kT0 + 0.1));
  EXPECT_EQ(open.counters().dropped_out_of_range, kFlood - AgentCore::kMaxTrackedRobots + 1);
}

// A neighbour whose states stop arriving (hidden tag, lost samples) is still avoided 1, 2 and 5 s
// later: predicted, its disc grown by (max speed + its speed) * age, as a non-cooperative obstacle
// once unseen past reciprocity_timeout; the chosen velocity stays outside its obstacle.
TEST(AgentCore, ASilentNeighbourIsStillAvoidedWithAGrowingMargin) {
  AgentConfig config = configFor(1);
  config.stale_after = 0.5;
  config.unseen.neighbor_max_speed = 0.5;
  AgentCore core(config);
  core.onGoal({1, {20.0, 0.0}, 0.25});
  // Robot 2 stands 2.5 m ahead, a little to the left, last measured at kT0.
  core.onState(stateOf(2, kT0, {2.5, 0.3}, 0.0, {0, 0}), at(kT0));
  ASSERT_TRUE(core.onState(stateOf(1, kT0, {0, 0}, 0, {0.25, 0}), at(kT0)));
  ASSERT_EQ(core.lastNeighbors().size(), 1u);
  EXPECT_DOUBLE_EQ(core.lastNeighbors()[0].state.radius, 0.17);
  EXPECT_LT(core.lastNeighbors()[0].state.position_sigma, 1e-2);
  EXPECT_TRUE(core.lastNeighbors()[0].cooperative);

  double previous_sigma = 0.0;
  for (const double age : {1.0, 2.0, 5.0}) {
    const double t = kT0 + age;
    // The own robot is measured every frame and stands where it is (the scene frozen at t).
    const auto output = core.onState(stateOf(1, t, {0, 0}, 0, {0.25, 0}), at(t));
    ASSERT_TRUE(output) << age;
    EXPECT_EQ(output->stop, StopReason::kNone) << age;
    ASSERT_EQ(core.lastNeighbors().size(), 1u) << age;
    const NeighborDisc& avoided = core.lastNeighbors()[0];
    // Silence (no state came), so no cap: reach 0.5 m/s * (age - one frame of arrival order), on
    // top of the state's own 1 mm.
    EXPECT_NEAR(avoided.state.position_sigma, 0.001 + 0.5 * (age - config.default_cycle), 1e-6)
        << age;
    EXPECT_GT(avoided.state.position_sigma, previous_sigma) << age;
    previous_sigma = avoided.state.position_sigma;
    EXPECT_FALSE(avoided.cooperative) << age;
    EXPECT_NEAR(core.dataAge(at(t)).oldest_neighbor, age, 1e-6);
    // The chosen velocity does not enter the grown obstacle.
    const auto obstacles = core.planner().lastObstacles();
    ASSERT_EQ(obstacles.size(), 1u);
    const Vector2 v = core.lastChoice().velocity;
    EXPECT_TRUE(core.lastChoice().feasible) << age;
    EXPECT_FALSE(obstacles[0].contains(v, 1e-6)) << age << ": v " << v.transpose();
  }
  // At 5 s the grown disc (0.17 + 2.47 m) covers the robot: it does not drive towards the
  // neighbour.
  const auto output = core.onState(stateOf(1, kT0 + 5.1, {0, 0}, 0, {0.0, 0}), at(kT0 + 5.1));
  ASSERT_TRUE(output);
  EXPECT_LE(output->left + output->right, 1e-9);
}

// A cooperative neighbour the camera lost (its states keep coming, predicted): its own agent stops
// it, so its reach grows for cooperative_stop_within (1 s: 0.5 m) and no further; a moving
// obstacle lost alike keeps growing.
TEST(AgentCore, ANeighbourTheCameraLostGrowsUntilItsAgentHasStoppedIt) {
  const auto radius_after = [](bool cooperative, double age) {
    AgentConfig config = configFor(1);
    AgentCore core(config);
    core.onGoal({1, {20.0, 0.0}, 0.25});
    ObservedState other = stateOf(2, kT0 + age, {3.0, 2.0}, 0.0, {0, 0}, cooperative);
    other.status = TrackStatus::kPredicted;
    other.last_seen_time = at(kT0);
    core.onState(other, at(kT0 + age));
    core.onState(stateOf(1, kT0 + age, {0, 0}, 0, {0.25, 0}), at(kT0 + age));
    EXPECT_EQ(core.lastNeighbors().size(), 1u);
    EXPECT_FALSE(core.lastNeighbors()[0].cooperative);
    return core.lastNeighbors()[0].state.position_sigma;  // the state's own is 1e-3
  };
  EXPECT_NEAR(radius_after(true, 0.8), 0.4, 2e-3);
  EXPECT_NEAR(radius_after(true, 2.0), 0.5, 2e-3);
  EXPECT_NEAR(radius_after(true, 5.0), 0.5, 2e-3);
  EXPECT_NEAR(radius_after(false, 5.0), 2.5, 2e-3);
}

TEST(AgentCore, ANeighbourThatLeftTheViewIsForgotten) {
  AgentCore core(configFor(1));
  core.onGoal({1, {3.0, 0.0}, 0.25});
  core.onState(stateOf(2, kT0, {1.0, 0.0}, 0.0, {0, 0}), at(kT0));
  core.onState(stateOf(1, kT0, {0, 0}, 0, {0.25, 0}), at(kT0));
  EXPECT_EQ(core.lastNeighbors().size(), 1u);
  ObservedState left = stateOf(2, kT0 + 0.6, {1.0, 0.0}, 0.0, {0, 0});
  left.status = TrackStatus::kLeftView;
  left.last_seen_time = at(kT0);
  core.onState(left, at(kT0 + 0.6));
  core.onState(stateOf(1, kT0 + 0.6, {0, 0}, 0, {0.25, 0}), at(kT0 + 0.6));
  EXPECT_EQ(core.lastNeighbors().size(), 0u);
  EXPECT_EQ(core.trackedRobots(), 0u);
}

// Late own data: the speed limit falls from full at one frame period + slow_after to zero at
// stale_after; held commands keep their arc and slow down as the data ages.
TEST(AgentCore, LateOwnDataSlowsThenStops) {
  AgentConfig config = configFor(1);
  config.stale_after = 0.5;
  config.slow_after = 0.1;
  config.default_cycle = 0.1;  // slowing starts at 0.2 s
  AgentCore core(config);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  const auto fresh = core.onState(stateOf(1, kT0, {0, 0}, 0, {0.25, 0}), at(kT0 + 0.01));
  ASSERT_TRUE(fresh);
  EXPECT_NEAR(fresh->left, 0.25, 1e-9);
  EXPECT_EQ(core.dataAge(at(kT0 + 0.01)).speed_scale, 1.0);
  // Held at 0.35 s: scale (0.5 - 0.35) / (0.5 - 0.2) = 0.5.
  const WheelOutput held = core.hold(at(kT0 + 0.35));
  EXPECT_EQ(held.stop, StopReason::kNone);
  // Tolerances: a 1.7e9 s stamp carries ~2e-7 s of rounding into the ages.
  EXPECT_NEAR(held.left, 0.125, 1e-6);
  EXPECT_NEAR(held.right, 0.125, 1e-6);
  EXPECT_NEAR(core.dataAge(at(kT0 + 0.35)).speed_scale, 0.5, 1e-6);
  EXPECT_EQ(core.hold(at(kT0 + 0.51)).stop, StopReason::kStaleState);
  // A state that arrives 0.35 s after its capture: planned with half the speed limit.
  const auto late = core.onState(stateOf(1, kT0 + 1.0, {0, 0}, 0, {0.25, 0}), at(kT0 + 1.35));
  ASSERT_TRUE(late);
  EXPECT_EQ(late->stop, StopReason::kNone);
  EXPECT_NEAR(late->left, 0.125, 1e-6);
  EXPECT_NEAR(late->right, 0.125, 1e-6);
  EXPECT_EQ(core.counters().slowed_commands, 1u);
}

// The own robot predicted by the localization (its tag unseen) counts as old as its last
// measurement: the agent does not steer blind on a prediction.
TEST(AgentCore, OwnStateAgesFromItsLastMeasurementNotItsCaptureTime) {
  AgentConfig config = configFor(1);
  config.stale_after = 0.5;
  AgentCore core(config);
  core.onGoal({1, {3.0, 0.0}, 0.25});
  ObservedState predicted = stateOf(1, kT0 + 0.6, {0, 0}, 0, {0.25, 0});
  predicted.status = TrackStatus::kPredicted;
  predicted.last_seen_time = at(kT0);
  const auto output = core.onState(predicted, at(kT0 + 0.6));
  ASSERT_TRUE(output);
  EXPECT_EQ(output->stop, StopReason::kStaleState);
  EXPECT_EQ(output->left, 0.0);
  // Its own robot left the view: stopped too.
  ObservedState left = stateOf(1, kT0 + 0.7, {0, 0}, 0, {0.25, 0});
  left.status = TrackStatus::kLeftView;
  EXPECT_EQ(core.onState(left, at(kT0 + 0.7))->stop, StopReason::kStaleState);
  // A last-seen stamp after the capture stamp is impossible: dropped.
  ObservedState bad = stateOf(2, kT0 + 0.8, {1, 0}, 0, {0, 0});
  bad.last_seen_time = at(kT0 + 0.9);
  EXPECT_FALSE(core.onState(bad, at(kT0 + 0.8)));
  EXPECT_EQ(core.counters().dropped_out_of_range, 1u);
}

// Behind a U-shaped wall that opens away from its goal, the robot heads out of the opening (for
// the first corner of its route), not at the U's base; its velocity is the preferred one while no
// wall is within reach at that speed. A holonomic robot driven by the core's velocities gets out
// and round to the goal without touching a wall.
TEST(AgentCore, LeavesAUTrapByItsRouteAndKeepsClearOfTheWalls) {
  auto map = std::make_shared<arena::StaticMap>();
  map->obstacles.push_back({{-1.2, -1.2}, {1.2, -1.2}, {1.2, 1.0}, {1.0, 1.0}, {1.0, -1.0},
                            {-1.0, -1.0}, {-1.0, 1.0}, {-1.2, 1.0}});
  map->arena = arena::Polygon{{-4, -4}, {4, -4}, {4, 4}, {-4, 4}};
  AgentConfig config = configFor(1);
  config.map = map;
  config.planner.obstacle.safety_margin = 0.03;
  AgentCore core(config);
  const Eigen::Vector2d goal(0.0, -2.5);
  core.onGoal({1, goal, 0.25});
  Eigen::Vector2d p(0.0, -0.5);
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  double t = kT0;
  const double dt = 1.0 / 15.0;
  bool first = true;
  double least_clearance = INFINITY;
  for (int step = 0; step < 2000 && (p - goal).norm() > 0.05; ++step) {
    const double heading = v.norm() > 0.0 ? std::atan2(v.y(), v.x()) : std::numbers::pi / 2;
    const auto output = core.onState(stateOf(1, t, p, heading, v), at(t));
    ASSERT_TRUE(output);
    if (first) {
      ASSERT_TRUE(core.lastWaypoint().has_value());
      EXPECT_GT(core.lastWaypoint()->y(), 0.9) << core.lastWaypoint()->transpose();
      EXPECT_GT(output->velocity.y(), 0.0);  // up, out of the opening
      first = false;
    }
    v = output->velocity;
    p += dt * v;
    t += dt;
    least_clearance = std::min(least_clearance, arena::clearance(*map, p) - 0.17);
  }
  EXPECT_LE((p - goal).norm(), 0.05) << "stuck at " << p.transpose();
  EXPECT_GT(least_clearance, 0.0);
  EXPECT_EQ(core.counters().unrouted_plans, 0U);
}

// Head-on with a robot that presses towards it, the robot cannot get past (the neighbour's cone
// covers the way ahead): after stalled_after * (1 + s) without getting anywhere it backs away from
// it, for Yield::duration; a neighbour at rest (parked) is not backed away from.
TEST(AgentCore, BacksAwayWhenStuckAgainstARobotThatPresses) {
  const auto run = [](const Eigen::Vector2d& neighbor_velocity) {
    AgentConfig config = configFor(1);
    AgentCore core(config);
    core.onGoal({1, {3.0, 0.0}, 0.25});
    std::optional<WheelOutput> output;
    for (int k = 0; k < 100; ++k) {  // 6.7 s standing still, pressed or not
      const double t = kT0 + k / 15.0;
      core.onState(stateOf(2, t, {0.36, 0.0}, std::numbers::pi, neighbor_velocity), at(t));
      output = core.onState(stateOf(1, t, {0.0, 0.0}, 0.0, {0.0, 0.0}), at(t));
    }
    return std::make_pair(*output, core.counters().yields);
  };
  const auto [pressed, pressed_yields] = run({-0.01, 0.0});
  EXPECT_TRUE(pressed.yielding);
  EXPECT_GE(pressed_yields, 1U);
  EXPECT_LT(pressed.velocity.x(), 0.0);  // away from the robot at +x
  const auto [parked, parked_yields] = run({0.0, 0.0});
  EXPECT_FALSE(parked.yielding);
  EXPECT_EQ(parked_yields, 0U);
}

}  // namespace
}  // namespace hrvo::agent
