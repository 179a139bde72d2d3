// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/half_plane_program.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrvo {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// [s] Shortest horizon and step taken: keeps p / tau finite.
constexpr double kMinTime = 1e-9;
// [m/s] Below this a relative velocity or position has no direction.
constexpr double kNoDirection = 1e-12;
// |cos| below which a line counts as parallel to a constraint's boundary.
constexpr double kParallel = 1e-12;
// Relative slack of the constraints, scaled by the magnitudes in the program.
constexpr double kRelativeTolerance = 1e-12;
// A direction this close to unit length (squared) is taken as unit.
constexpr double kUnitSlack = 1e-14;
// No constraint.
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// A point of the boundary of a velocity obstacle and the outward normal there.
struct BoundaryPoint {
  Vector2 point;
  Vector2 normal;
};

// The paper's truncated VO^tau = {v : |t v - p| < r for some t in (0, tau]} is the union of discs
// D(s p, s r), s >= 1 / tau, which is convex. Its boundary is the arc of the cut-off circle
// D(p / tau, r / tau) that faces the origin and the two legs (the sides of the cone tangent to
// D(p, r)) from where they touch that circle. Whether v is inside or not, its nearest boundary
// point is the nearer of the nearest arc point and the nearest leg point.
BoundaryPoint nearestOnTruncatedCone(const Vector2& p, double r, double tau, const Vector2& v) {
  const double distance_sq = p.squaredNorm();
  // From the origin to where a leg touches D(p, r).
  const double leg_length = std::sqrt(distance_sq - r * r);
  // The leg on v's side of the axis is the nearer (mirror symmetry). On the axis, the right one:
  // two robots head-on then both keep to their right.
  const bool left = det(p, v) > 0.0;
  // Unit: the axis turned by asin(r / |p|) towards that side.
  const Vector2 leg = (leg_length * p + r * (left ? perpLeft(p) : perpRight(p))) / distance_sq;
  // The leg starts on the cut-off circle, leg_length / tau from the origin.
  const Vector2 on_leg = std::max(v.dot(leg), leg_length / tau) * leg;
  BoundaryPoint nearest{on_leg, left ? perpLeft(leg) : perpRight(leg)};

  // The circle point towards v is on the arc when it lies between the tangent points, where the
  // radius makes the angle acos(rho / |c|) with -c: w . c <= -rho |w|.
  const Vector2 centre = p / tau;
  const double rho = r / tau;
  const Vector2 w = v - centre;
  const double w_norm = w.norm();
  if (w_norm > kNoDirection && w.dot(centre) <= -rho * w_norm) {
    const Vector2 outward = w / w_norm;
    const Vector2 on_arc = centre + rho * outward;
    if ((on_arc - v).squaredNorm() < (on_leg - v).squaredNorm()) nearest = {on_arc, outward};
  }
  return nearest;
}

// Overlapping discs (the paper's collision case): the velocity obstacle of one step,
// D(p / step, r / step), with the origin inside; its nearest boundary point is towards v.
BoundaryPoint nearestOnOverlapDisc(const Vector2& p, double r, double step, const Vector2& v) {
  const Vector2 centre = p / step;
  const Vector2 w = v - centre;
  const double w_norm = w.norm();
  const double p_norm = p.norm();
  Vector2 outward = -Vector2::UnitX();  // coincident and at rest: any direction separates
  if (w_norm > kNoDirection) {
    outward = w / w_norm;
  } else if (p_norm > kNoDirection) {
    outward = -p / p_norm;  // v drives A onto B's centre in one step: back away from B
  }
  return {centre + (r / step) * outward, outward};
}

}  // namespace

// NOLINTBEGIN(bugprone-easily-swappable-parameters): ORCA's A and B, then radius, share, horizon.
HalfPlane reciprocalHalfPlane(const Vector2& p_AB, const Vector2& v_A, const Vector2& v_B,
                              double combined_radius, double responsibility, double time_horizon,
                              double time_step) {
  // NOLINTEND(bugprone-easily-swappable-parameters)
  const double r = std::max(combined_radius, 0.0);
  const Vector2 v_AB = v_A - v_B;
  const BoundaryPoint boundary =
      p_AB.squaredNorm() > r * r
          ? nearestOnTruncatedCone(p_AB, r, std::max(time_horizon, kMinTime), v_AB)
          : nearestOnOverlapDisc(p_AB, r, std::max(time_step, kMinTime), v_AB);
  // The paper's ORCA^tau_A|B = {v : (v - (v_A + responsibility u)) . n >= 0}; admissible is on the
  // left of the direction, so the direction is n turned clockwise.
  const Vector2 u = boundary.point - v_AB;
  return {v_A + responsibility * u, perpRight(boundary.normal)};
}

// Both the nearest feasible velocity and, when there is none, the least-violation one are found by
// constraint generation: solve the problem on a small working set W of the constraints exactly
// (by enumerating its few candidate points), then check every constraint at that answer. W's
// problem is a relaxation, so an answer that satisfies them all (or, for the minimax, violates none
// more than W does) is the answer of the whole problem; otherwise the worst offender joins W. In
// dense crowds W rarely grows beyond 3 or 4, so a solve costs a few O(n) passes.
Vector2 HalfPlaneProgram::solve(std::span<const HalfPlane> planes, const Vector2& v_pref,
                                double max_speed) {
  const double speed_limit = max_speed > 0.0 ? max_speed : 0.0;  // NaN too
  const Vector2 preferred = v_pref.allFinite() ? v_pref : Vector2::Zero();
  const double pref_speed = preferred.norm();
  // The nearest point of the disc alone (W empty).
  Vector2 result =
      pref_speed > speed_limit ? Vector2(preferred * (speed_limit / pref_speed)) : preferred;

  // The constraints, and the one violated most at that point.
  constraints_.clear();
  double scale = 1.0 + speed_limit + pref_speed;
  std::size_t worst = kNone;
  double worst_violation = 0.0;
  for (const HalfPlane& plane : planes) {
    const double length_sq = plane.direction.squaredNorm();
    if (!(length_sq > kNoDirection * kNoDirection)) continue;
    Vector2 normal = perpLeft(plane.direction);
    if (std::abs(length_sq - 1.0) > kUnitSlack) normal /= std::sqrt(length_sq);
    const double offset = normal.dot(plane.point);
    // Also catches a non-finite point (inf * 0 is NaN).
    if (!std::isfinite(length_sq) || !std::isfinite(offset)) continue;
    const double violation = offset - normal.dot(result);
    if (violation > worst_violation) {
      worst_violation = violation;
      worst = constraints_.size();
    }
    constraints_.push_back({normal, offset});
    scale = std::max(scale, std::abs(offset));
  }
  tolerance_ = kRelativeTolerance * scale;
  if (worst_violation <= tolerance_) worst = kNone;

  working_.clear();
  while (worst != kNone && !isWorking(worst)) {
    working_.push_back(worst);
    if (!nearestOfWorkingSet(preferred, speed_limit, result)) {
      result = solveMinimax(preferred, speed_limit);
      break;
    }
    worst = worstOffender(result, tolerance_);
  }
  // Rounding may leave the result a hair outside the disc.
  const double speed = result.norm();
  if (speed > speed_limit) result *= speed_limit / speed;
  return result;
}

std::size_t HalfPlaneProgram::worstOffender(const Vector2& v, double threshold) const {
  std::size_t worst = kNone;
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const double violation = constraints_[k].offset - constraints_[k].normal.dot(v);
    if (violation > threshold) {
      threshold = violation;
      worst = k;
    }
  }
  return worst;
}

bool HalfPlaneProgram::isWorking(std::size_t k) const {
  return std::find(working_.begin(), working_.end(), k) != working_.end();
}

// The region F_W (the disc and W's half-planes) is convex, so its point nearest v_pref is unique.
// v_pref is outside it (it violates W's first constraint or max speed), so that point lies on the
// boundary of a constraint that v_pref violates: were every constraint active there satisfied at
// v_pref, the region they bound would contain v_pref, match F_W near the point, and have its
// nearest point to v_pref at v_pref itself. So the answer is the nearest, over W's lines that
// v_pref violates, of each one's nearest point in F_W (an interval of the line: one bound per other
// constraint), and when v_pref is beyond max speed, of the circle's (its radial point, or where a
// line of W crosses it).
bool HalfPlaneProgram::nearestOfWorkingSet(const Vector2& v_pref, double max_speed,
                                           Vector2& result) const {
  double best_sq = kInfinity;
  auto consider = [&](const Vector2& v, double distance_sq) {
    if (distance_sq < best_sq) {
      best_sq = distance_sq;
      result = v;
    }
  };

  for (const std::size_t i : working_) {
    const Constraint& line = constraints_[i];
    const double violation = line.offset - line.normal.dot(v_pref);
    if (violation <= tolerance_ || violation * violation >= best_sq) continue;
    // The line is foot + s * along; foot is v_pref's projection (s = 0). Within the disc:
    // |s - mid| <= sqrt(R^2 - offset^2), mid being the point nearest the origin.
    const double half_sq = max_speed * max_speed - line.offset * line.offset;
    if (half_sq < 0.0) continue;  // the line misses the disc
    const Vector2 foot = v_pref + violation * line.normal;
    const Vector2 along = perpRight(line.normal);
    const double mid = -foot.dot(along);
    const double half = std::sqrt(half_sq);
    double lo = mid - half;
    double hi = mid + half;
    for (const std::size_t k : working_) {
      if (k == i) continue;
      const Constraint& other = constraints_[k];
      // The other's violation along the line: at_foot - s * slope <= 0.
      const double slope = other.normal.dot(along);
      const double at_foot = other.offset - other.normal.dot(foot);
      if (std::abs(slope) < kParallel) {
        if (at_foot > tolerance_) lo = kInfinity;  // parallel and on the wrong side everywhere
      } else if (slope > 0.0) {
        lo = std::max(lo, at_foot / slope);
      } else {
        hi = std::min(hi, at_foot / slope);
      }
      if (lo > hi + tolerance_) break;
    }
    if (lo > hi + tolerance_) continue;
    const double s = std::min(std::max(0.0, lo), hi);
    consider(foot + s * along, violation * violation + s * s);
  }

  const double pref_speed = v_pref.norm();
  if (pref_speed > max_speed) {
    auto admissible = [&](const Vector2& v) {
      return std::ranges::none_of(working_, [&](const std::size_t k) {
        return constraints_[k].offset - constraints_[k].normal.dot(v) > tolerance_;
      });
    };
    const Vector2 radial = v_pref * (max_speed / pref_speed);
    if (admissible(radial)) {
      consider(radial, (pref_speed - max_speed) * (pref_speed - max_speed));
    } else {
      // The nearest admissible circle point ends an admissible arc: a line crosses the circle
      // there.
      for (const std::size_t k : working_) {
        const Constraint& line = constraints_[k];
        const double half_sq = max_speed * max_speed - line.offset * line.offset;
        if (half_sq < 0.0) continue;
        const Vector2 mid = line.offset * line.normal;
        const Vector2 half = std::sqrt(half_sq) * perpRight(line.normal);
        for (const Vector2& v : {Vector2(mid + half), Vector2(mid - half)}) {
          const double distance_sq = (v - v_pref).squaredNorm();
          if (distance_sq < best_sq && admissible(v)) consider(v, distance_sq);
        }
      }
    }
  }
  return best_sq < kInfinity;
}

// Infeasible: minimise f(v) = max_k (offset_k - n_k . v) over |v| <= R, the 3-variable program
// min t s.t. every violation <= t. On the working set W, f_W is convex and piecewise linear with no
// flat piece, so at its minimum either
//  (a) one constraint i alone is the largest, and v = R n_i, on the circle; or
//  (b) two, i and j with n_i != n_j, are: v is on the line where their violations are equal, in
//      the interval of it where they are the largest and |v| <= R (an edge). f_W is linear there,
//      so the minimum is at an end of the interval, or anywhere on it when n_i = -n_j (f_W is
//      constant: the point nearest v_pref).
// Each candidate is a point of the disc with its exact f_W, so the least is the minimum of f_W
// (ties: nearest v_pref). Since f_W <= f, that minimum is a lower bound of the minimum of f; when
// no constraint outside W is violated more there, it is the minimum of f (and the point nearest
// v_pref of its minimisers, which are minimisers of f_W too). W starts as the set found infeasible;
// a constraint joining it updates the candidates in O(|W|) each.
Vector2 HalfPlaneProgram::solveMinimax(const Vector2& v_pref, double max_speed) {
  on_circle_.clear();
  edges_.clear();
  for (std::size_t member = 0; member < working_.size(); ++member) addToMinimax(member, max_speed);
  Vector2 v = Vector2::Zero();
  for (std::size_t round = 0; round <= constraints_.size(); ++round) {
    double value = 0.0;
    v = bestOfMinimax(v_pref, value);
    const std::size_t worst = worstOffender(v, value + tolerance_);
    // A worst offender already in W can only be rounding: stop there too.
    if (worst == kNone || isWorking(worst)) break;
    working_.push_back(worst);
    addToMinimax(working_.size() - 1, max_speed);
  }
  return v;
}

void HalfPlaneProgram::restrictEdge(Edge& edge, const Constraint& other) const {
  // The other's violation minus f_W along the edge: excess - s * rate <= 0.
  const double excess = other.offset - other.normal.dot(edge.foot) - edge.value0;
  const double rate = other.normal.dot(edge.along) - edge.slope;
  if (std::abs(rate) < kParallel) {
    if (excess > tolerance_) edge.lo = kInfinity;  // parallel, and larger all along
  } else if (rate > 0.0) {
    edge.lo = std::max(edge.lo, excess / rate);
  } else {
    edge.hi = std::min(edge.hi, excess / rate);
  }
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an index, then a speed in m/s.
void HalfPlaneProgram::addToMinimax(std::size_t member, double max_speed) {
  const Constraint& added = constraints_[working_[member]];
  const std::span<const std::size_t> before(working_.data(), member);
  // The old candidates, where the added constraint may now be the largest.
  for (CirclePoint& point : on_circle_) {
    point.value = std::max(point.value, added.offset - added.normal.dot(point.point));
  }
  for (Edge& edge : edges_) restrictEdge(edge, added);

  // (a) for the added constraint.
  CirclePoint own{max_speed * added.normal, added.offset - max_speed};
  for (const std::size_t j : before) {
    own.value = std::max(own.value, constraints_[j].offset - constraints_[j].normal.dot(own.point));
  }
  on_circle_.push_back(own);

  // (b) for the added constraint and each one before it.
  for (const std::size_t j : before) {
    const Constraint& other = constraints_[j];
    // Equal violations: (n_k - n_j) . v = offset_k - offset_j.
    const Vector2 difference = added.normal - other.normal;
    const double difference_norm = difference.norm();
    if (difference_norm < kParallel) continue;  // same normal: one of them is always the larger
    const Vector2 unit = difference / difference_norm;
    Edge edge;
    edge.foot = unit * ((added.offset - other.offset) / difference_norm);
    const double half_sq = max_speed * max_speed - edge.foot.squaredNorm();
    if (half_sq < 0.0) continue;  // the line misses the disc
    edge.along = perpLeft(unit);
    edge.value0 = added.offset - added.normal.dot(edge.foot);
    edge.slope = added.normal.dot(edge.along);
    edge.hi = std::sqrt(half_sq);
    edge.lo = -edge.hi;
    for (const std::size_t m : before) {
      if (m != j) restrictEdge(edge, constraints_[m]);
    }
    edges_.push_back(edge);
  }
}

Vector2 HalfPlaneProgram::bestOfMinimax(const Vector2& v_pref, double& best_value) const {
  const double tie = tolerance_;
  Vector2 best = Vector2::Zero();
  best_value = kInfinity;
  double best_sq = kInfinity;
  auto consider = [&](const Vector2& v, double value) {
    if (value > best_value + tie) return;
    const double distance_sq = (v - v_pref).squaredNorm();
    if (value < best_value - tie || distance_sq < best_sq) {
      best = v;
      best_value = std::min(best_value, value);
      best_sq = distance_sq;
    }
  };
  for (const CirclePoint& point : on_circle_) consider(point.point, point.value);
  for (const Edge& edge : edges_) {
    if (edge.lo > edge.hi + tie) continue;  // nowhere the largest two
    const double lo = edge.lo;
    const double hi = std::max(edge.hi, lo);
    const double nearest = std::clamp((v_pref - edge.foot).dot(edge.along), lo, hi);
    for (const double s : {lo, hi, nearest}) {
      consider(edge.foot + s * edge.along, edge.value0 - s * edge.slope);
    }
  }
  return best;
}

}  // namespace hrvo
