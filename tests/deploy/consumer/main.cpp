// SPDX-License-Identifier: Apache-2.0
// Two robots head-on, each planned with the installed HRVO planner: both must leave the straight
// line, each outside its obstacle and within max speed, and with the chosen velocities they pass
// each other without touching. Prints both velocities; exits 1 on a wrong answer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "hrvo/agent/agent_core.h"
#include "hrvo/estimation/kalman_filter.h"
#include "hrvo/hrvo/planner.h"
#include "hrvo/kinematics/differential_drive.h"

namespace {

constexpr double kRadius = 0.2;    // [m]
constexpr double kMaxSpeed = 0.5;  // [m/s]

bool check(bool ok, const char* what) {
  if (!ok) std::fprintf(stderr, "hrvo_consumer: wrong: %s\n", what);
  return ok;
}

// [m] The closest the two discs' centres come over `horizon` [s] at their velocities.
double closestApproach(const hrvo::DiscState& a, const hrvo::Vector2& v_a, const hrvo::DiscState& b,
                       const hrvo::Vector2& v_b, double horizon) {
  const hrvo::Vector2 p = b.p_W - a.p_W;
  const hrvo::Vector2 v = v_b - v_a;
  const double t =
      v.squaredNorm() > 0.0 ? std::clamp(-p.dot(v) / v.squaredNorm(), 0.0, horizon) : 0.0;
  return (p + t * v).norm();
}

}  // namespace

int main() {
  // A at (0, 0) driving +x, B at (2, 0) driving -x, each at 0.4 m/s: without avoidance they
  // collide at t = (2 - 0.4) / 0.8 = 2 s.
  hrvo::DiscState a{.p_W = {0.0, 0.0}, .v_W = {0.4, 0.0}, .radius = kRadius};
  hrvo::DiscState b{.p_W = {2.0, 0.0}, .v_W = {-0.4, 0.0}, .radius = kRadius};
  hrvo::HrvoPlanner planner_a;
  hrvo::HrvoPlanner planner_b;
  const hrvo::NeighborDisc b_seen_by_a[] = {{b}};
  const hrvo::NeighborDisc a_seen_by_b[] = {{a}};
  const hrvo::VelocityChoice choice_a = planner_a.plan(a, a.v_W, kMaxSpeed, b_seen_by_a);
  const hrvo::VelocityChoice choice_b = planner_b.plan(b, b.v_W, kMaxSpeed, a_seen_by_b);
  std::printf("A: v = (%.4f, %.4f) m/s, B: v = (%.4f, %.4f) m/s\n", choice_a.velocity.x(),
              choice_a.velocity.y(), choice_b.velocity.x(), choice_b.velocity.y());

  bool ok = true;
  ok &= check(choice_a.feasible && choice_b.feasible, "a free velocity exists");
  ok &= check(choice_a.velocity.allFinite() && choice_b.velocity.allFinite(), "finite");
  ok &= check(
      choice_a.velocity.norm() <= kMaxSpeed + 1e-9 && choice_b.velocity.norm() <= kMaxSpeed + 1e-9,
      "within max speed");
  ok &= check(!planner_a.lastObstacles()[0].contains(choice_a.velocity) &&
                  !planner_b.lastObstacles()[0].contains(choice_b.velocity),
              "outside the obstacle");
  ok &= check(std::abs(choice_a.velocity.y()) > 1e-3 && std::abs(choice_b.velocity.y()) > 1e-3,
              "both leave the straight line");
  // Each keeps the other on the same side (the HRVO's tie-break, velocity_obstacle.h), so the
  // two sidesteps are opposite in the world frame.
  ok &= check(choice_a.velocity.y() * choice_b.velocity.y() < 0.0, "they pass the same way");
  ok &= check(
      closestApproach(a, choice_a.velocity, b, choice_b.velocity, 10.0) >= 2.0 * kRadius - 1e-6,
      "they pass without touching");

  // The other exported libraries link as well.
  ok &= check(
      std::abs(hrvo::kinematics::wrapAngle(3.0 * std::numbers::pi) - std::numbers::pi) < 1e-9 ||
          std::abs(hrvo::kinematics::wrapAngle(3.0 * std::numbers::pi) + std::numbers::pi) < 1e-9,
      "kinematics::wrapAngle(3 pi) is +-pi");
  hrvo::estimation::ConstantVelocityKalmanFilter filter;
  filter.initialize(a.p_W, hrvo::wallTimeAt(1.0));
  ok &= check(filter.update({0.04, 0.0}, hrvo::wallTimeAt(1.1)), "estimation: the filter takes a measurement");
  ok &= check(hrvo::agent::toString(hrvo::agent::StopReason::kEmergencyStop) != nullptr,
              "agent: a stop reason has a name");
  return ok ? 0 : 1;
}
