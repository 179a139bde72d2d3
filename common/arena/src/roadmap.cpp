// SPDX-License-Identifier: Apache-2.0
#include "hrvo/arena/roadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hrvo::arena {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Relative slack on clearances: a leg computed to keep exactly the clearance still counts.
constexpr double kSlack = 1e-9;
// Most angle [rad] between two nodes of one corner's arc.
constexpr double kMaxArcStep = std::numbers::pi / 4.0;

Vector2 rotated(const Vector2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The polygon's vertices in the order that keeps the free side on the left of each edge.
Polygon freeSideLeft(const Polygon& polygon, bool is_arena) {
  Polygon chain = polygon;
  if (!is_arena) std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace

Roadmap::Roadmap(const StaticMap& map, double clearance)
    : map_(map), clearance_(clearance), walls_(wallSegments(map)) {
  if (map_.arena) addCornerNodes(freeSideLeft(*map_.arena, true));
  for (const Polygon& obstacle : map_.obstacles) addCornerNodes(freeSideLeft(obstacle, false));
  edges_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
      if (!clearPath(nodes_[i], nodes_[j], clearance_)) continue;
      const double length = (nodes_[j] - nodes_[i]).norm();
      edges_[i].push_back({j, length});
      edges_[j].push_back({i, length});
    }
  }
  cost_.assign(nodes_.size(), kInfinity);
}

void Roadmap::addCornerNodes(const Polygon& chain) {
  const std::size_t n = chain.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2& vertex = chain[k];
    const Vector2 in = (vertex - chain[(k + n - 1) % n]).normalized();
    const Vector2 out = (chain[(k + 1) % n] - vertex).normalized();
    // A right turn: the free side (on the left) wraps around this corner. Straight on or a left
    // turn: a shortest route never bends here.
    const double turn = std::atan2(det(in, out), in.dot(out));
    if (!(turn < -kSlack)) continue;
    const double sweep = -turn;
    const int steps = static_cast<int>(std::ceil(sweep / kMaxArcStep));
    const double step = sweep / steps;
    // On a radius whose chords between neighbouring nodes pass the corner at the clearance.
    const double radius = clearance_ / std::cos(0.5 * step) * (1.0 + 1e-6);
    for (int i = 0; i <= steps; ++i) {
      const Vector2 node = vertex + radius * rotated(perpLeft(in), -i * step);
      if (arena::clearance(map_, node) >= clearance_ * (1.0 - kSlack)) nodes_.push_back(node);
    }
  }
}

bool Roadmap::clearPath(const Vector2& from, const Vector2& to, double required) const {
  const double need = required * (1.0 - kSlack);
  const Vector2 low = from.cwiseMin(to).array() - need;
  const Vector2 high = from.cwiseMax(to).array() + need;
  return std::ranges::all_of(walls_, [&](const WallSegment& wall) {
    // Boxes apart by more than the clearance: far enough without the exact distance.
    const Vector2 wall_low = wall.a.cwiseMin(wall.b);
    const Vector2 wall_high = wall.a.cwiseMax(wall.b);
    if ((wall_low.array() > high.array()).any() || (wall_high.array() < low.array()).any()) {
      return true;
    }
    return segmentDistance(from, to, wall.a, wall.b) >= need;
  });
}

void Roadmap::setGoal(const Vector2& goal_W) {
  goal_ = goal_W;
  last_node_.reset();
  goal_clearance_ = arena::clearance(map_, goal_W);
  cost_.assign(nodes_.size(), kInfinity);
  next_.assign(nodes_.size(), kToGoal);
  if (!(goal_clearance_ > 0.0)) return;  // in no free space: no route leads there
  // A goal nearer a wall than the clearance is still reached: its last leg keeps what it has.
  const double last_leg = std::min(clearance_, goal_clearance_);
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (clearPath(nodes_[k], goal_W, last_leg)) cost_[k] = (nodes_[k] - goal_W).norm();
  }
  // Dijkstra on the dense graph: a few hundred nodes at most.
  std::vector<bool> done(nodes_.size(), false);
  for (std::size_t round = 0; round < nodes_.size(); ++round) {
    std::size_t next = nodes_.size();
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      if (!done[k] && cost_[k] < kInfinity && (next == nodes_.size() || cost_[k] < cost_[next])) {
        next = k;
      }
    }
    if (next == nodes_.size()) break;
    done[next] = true;
    for (const Edge& edge : edges_[next]) {
      if (cost_[next] + edge.length < cost_[edge.to]) {
        cost_[edge.to] = cost_[next] + edge.length;
        next_[edge.to] = next;
      }
    }
  }
}

std::optional<double> Roadmap::firstLeg(const Vector2& p_W) const {
  if (!goal_ || !(goal_clearance_ > 0.0)) return std::nullopt;
  const double here = arena::clearance(map_, p_W);
  if (!(here > 0.0)) return std::nullopt;
  // A robot squeezed nearer a wall than the clearance leaves with what it has.
  return std::min(clearance_, here);
}

std::optional<Vector2> Roadmap::waypoint(const Vector2& p_W) {
  const std::optional<double> leg = firstLeg(p_W);
  if (!leg) return std::nullopt;
  const double first_leg = *leg;
  if (clearPath(p_W, *goal_, std::min(first_leg, goal_clearance_))) {
    last_node_.reset();
    return *goal_;
  }
  const auto total = [&](std::size_t k) { return (nodes_[k] - p_W).norm() + cost_[k]; };
  order_.clear();
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (cost_[k] < kInfinity) order_.push_back(k);
  }
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return total(a) < total(b); });
  for (const std::size_t k : order_) {
    if (!clearPath(p_W, nodes_[k], first_leg)) continue;
    std::size_t chosen = k;
    if (last_node_ && *last_node_ != k && total(*last_node_) <= total(k) + kSwitchMargin &&
        clearPath(p_W, nodes_[*last_node_], first_leg)) {
      chosen = *last_node_;
    }
    last_node_ = chosen;
    return nodes_[furthestInSight(p_W, chosen, first_leg)];
  }
  last_node_.reset();
  return std::nullopt;
}

std::optional<double> Roadmap::routeLength(const Vector2& p_W) const {
  const std::optional<double> leg = firstLeg(p_W);
  if (!leg) return std::nullopt;
  const double first_leg = *leg;
  if (clearPath(p_W, *goal_, std::min(first_leg, goal_clearance_))) return (*goal_ - p_W).norm();
  std::optional<double> shortest;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (!(cost_[k] < kInfinity)) continue;
    const double length = (nodes_[k] - p_W).norm() + cost_[k];
    if ((!shortest || length < *shortest) && clearPath(p_W, nodes_[k], first_leg)) {
      shortest = length;
    }
  }
  return shortest;
}

std::size_t Roadmap::furthestInSight(const Vector2& p_W, std::size_t node, double required) const {
  // On at a node, or past it, the next node is in sight: head there rather than back to the
  // node (a few steps bound the cost).
  for (int step = 0; step < kMaxLookAhead && next_[node] != kToGoal; ++step) {
    if (!clearPath(p_W, nodes_[next_[node]], required)) break;
    node = next_[node];
  }
  return node;
}

}  // namespace hrvo::arena
