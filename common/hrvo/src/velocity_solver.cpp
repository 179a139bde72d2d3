// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/velocity_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrvo {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// [m/s] Slack on the max-speed circle so that candidates computed on it count as inside.
constexpr double kSpeedTolerance = 1e-9;

// The open stretch (begin, end) of the line o + t * d inside the open cone, empty when begin >= end.
// Each side, and the truncation, bounds the line to one half-line: f0 + f1 * t > 0.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the line's o, then d, as o + t * d.
void stretchInside(const VelocityObstacle& cone, const Vector2& o, const Vector2& d,
                   double& begin, double& end) {
  begin = -kInfinity;
  end = kInfinity;
  const Vector2 w = o - cone.apex;
  const double f[3][2] = {{det(cone.right, w), det(cone.right, d)},
                          {det(w, cone.left), det(d, cone.left)},
                          {cone.cut_normal.dot(o) - cone.cut_offset, cone.cut_normal.dot(d)}};
  for (const auto& [f0, f1] : f) {
    if (f1 > 0.0) {
      begin = std::max(begin, -f0 / f1);
    } else if (f1 < 0.0) {
      end = std::min(end, -f0 / f1);
    } else if (!(f0 > 0.0)) {
      end = -kInfinity;  // parallel to this side and outside it
    }
  }
}

}  // namespace

bool VelocitySolver::isFree(const Vector2& v, std::span<const VelocityObstacle> obstacles,
                            // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): m/s, an index.
                            double max_speed, int skip) {
  if (v.squaredNorm() > (max_speed + kSpeedTolerance) * (max_speed + kSpeedTolerance)) {
    return false;
  }
  // Candidates near each other are mostly blocked by the same cone: try the last blocker first
  // (tried again below when it does not hold v: cheaper than a test per cone to skip it).
  const int count = static_cast<int>(obstacles.size());
  if (last_blocker_ < count && last_blocker_ != skip && obstacles[last_blocker_].contains(v)) {
    return false;
  }
  const auto blocked_in = [&](int from, int to) {
    for (int k = from; k < to; ++k) {
      if (obstacles[k].contains(v)) {
        last_blocker_ = k;
        return true;
      }
    }
    return false;
  };
  const int before_skip = skip < 0 ? count : skip;
  return !blocked_in(0, before_skip) && !blocked_in(before_skip + 1, count);
}

bool VelocitySolver::nearestFreeOnRay(const Ray& ray, std::span<const VelocityObstacle> obstacles,
                                      const Vector2& v_pref, double max_speed, Vector2& point) {
  const Vector2& o = ray.origin;
  const Vector2& d = ray.direction;
  const double t_projection = (v_pref - o).dot(d);
  const double t = std::clamp(t_projection, ray.t_min, ray.t_max);
  if (isFree(o + t * d, obstacles, max_speed, ray.obstacle)) {
    point = o + t * d;
    return true;
  }
  // The blocked stretch around t, from the cone that holds t, reaches on as far as the cones that
  // hold its ends: walk each end outwards until it is free or leaves [t_min, t_max]. Each cone
  // is met at most once (its whole stretch is taken in), and mostly one or two are.
  double begin = 0.0;
  double end = 0.0;
  stretchInside(obstacles[last_blocker_], o, d, begin, end);
  const int limit = static_cast<int>(obstacles.size());
  // Moves `edge` on (sign -1: towards t_min, +1: towards t_max) until the point there is free
  // (true) or it leaves [t_min, t_max]; `reach`, if given, takes in how far the cones met extend
  // the other way.
  const auto walk = [&](double& edge, double sign, double* reach) {
    for (int step = 0; step < limit && edge >= ray.t_min && edge <= ray.t_max; ++step) {
      if (isFree(o + edge * d, obstacles, max_speed, ray.obstacle)) return true;
      double next_begin = 0.0;
      double next_end = 0.0;
      stretchInside(obstacles[last_blocker_], o, d, next_begin, next_end);
      const double next = sign < 0.0 ? next_begin : next_end;
      if (!(sign * (next - edge) > 0.0)) return false;  // no progress (rounding): blocked
      edge = next;
      if (reach != nullptr) *reach = std::max(*reach, next_end);
    }
    return false;
  };
  const bool begin_free = walk(begin, -1.0, &end);
  const bool end_free = walk(end, 1.0, nullptr);
  if (!begin_free && !end_free) return false;
  const bool take_begin =
      begin_free && (!end_free || std::abs(begin - t_projection) <= std::abs(end - t_projection));
  point = o + (take_begin ? begin : end) * d;
  return true;
}

VelocityChoice VelocitySolver::solve(std::span<const VelocityObstacle> obstacles,
                                     const Vector2& v_pref, double max_speed,
                                     double fallback_speed) {
  max_speed = std::max(max_speed, 0.0);
  last_blocker_ = 0;
  if (isFree(v_pref, obstacles, max_speed, -1)) return {v_pref, true};

  // Every side's stretch within max speed, by its distance from v_pref: no point of it is nearer.
  rays_.clear();
  // The stretch of o + t d (d unit, t >= t_from) within max speed, if any.
  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the line, where it starts, whose it is.
  const auto add_ray = [&](const Vector2& o, const Vector2& d, double t_from, int obstacle) {
    const double b = o.dot(d);
    const double discriminant = b * b - (o.squaredNorm() - max_speed * max_speed);
    if (discriminant < 0.0) return;
    const double root = std::sqrt(discriminant);
    const double t_min = std::max(t_from, -b - root);
    const double t_max = -b + root;
    if (t_max < t_min) return;
    const double t = std::clamp((v_pref - o).dot(d), t_min, t_max);
    rays_.push_back({o, d, t_min, t_max, (v_pref - o - t * d).squaredNorm(), obstacle});
  };
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) {
    const VelocityObstacle& obstacle = obstacles[k];
    add_ray(obstacle.apex, obstacle.left, 0.0, k);
    add_ray(obstacle.apex, obstacle.right, 0.0, k);
    // A truncated cone's third side: the whole cut line (beyond the cone it is free of it too).
    if (obstacle.cut_normal.squaredNorm() > 0.0) {
      add_ray(obstacle.cut_offset * obstacle.cut_normal, perpLeft(obstacle.cut_normal), -kInfinity,
              k);
    }
  }
  // Sorted by key and index rather than moving the rays themselves.
  ray_order_.clear();
  for (int r = 0; r < static_cast<int>(rays_.size()); ++r) {
    ray_order_.emplace_back(rays_[r].squared_distance, r);
  }
  std::sort(ray_order_.begin(), ray_order_.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  });

  // Compared squared: no root per candidate.
  Vector2 best = Vector2::Zero();
  double best_squared = kInfinity;
  // The radial point of the max-speed circle.
  const double pref_speed = v_pref.norm();
  if (pref_speed > 0.0) {
    const Vector2 radial = v_pref * (max_speed / pref_speed);
    if (isFree(radial, obstacles, max_speed, -1)) {
      best = radial;
      best_squared = (pref_speed - max_speed) * (pref_speed - max_speed);
    }
  }
  for (const auto& [squared_distance, r] : ray_order_) {
    if (squared_distance >= best_squared) break;
    const Ray& ray = rays_[r];
    Vector2 point;
    if (!nearestFreeOnRay(ray, obstacles, v_pref, max_speed, point)) continue;
    const double squared = (point - v_pref).squaredNorm();
    if (squared < best_squared) {
      best = point;
      best_squared = squared;
    }
  }

  if (best_squared < kInfinity) return {best, true};
  return fallback(obstacles, v_pref, std::clamp(fallback_speed, 0.0, max_speed));
}

VelocityChoice VelocitySolver::fallback(std::span<const VelocityObstacle> obstacles,
                                        const Vector2& v_pref, double max_speed) {
  half_planes_.clear();
  for (const VelocityObstacle& obstacle : obstacles) {
    if (obstacle.is_static) {
      // A wall does not move aside: keep out of its truncation, {n . v <= offset}, on the left
      // of the line through offset * n along perpLeft(n).
      half_planes_.push_back(
          {obstacle.cut_offset * obstacle.cut_normal, perpLeft(obstacle.cut_normal)});
      continue;
    }
    half_planes_.push_back(reciprocalHalfPlane(
        obstacle.relative_position, obstacle.agent_velocity, obstacle.neighbor_velocity,
        obstacle.combined_radius, obstacle.responsibility, options_.fallback_time_horizon,
        options_.time_step));
  }
  Vector2 velocity = half_plane_program_.solve(half_planes_, v_pref, max_speed);
  // Walls stay hard where the minimax traded them against robots: shortened until it keeps out
  // of every wall's truncation that standing still keeps out of (offset >= 0; not those it
  // already overlaps).
  double scale = 1.0;
  for (const VelocityObstacle& obstacle : obstacles) {
    if (!obstacle.is_static || obstacle.cut_offset < 0.0) continue;
    const double towards = obstacle.cut_normal.dot(velocity);
    if (towards > obstacle.cut_offset) scale = std::min(scale, obstacle.cut_offset / towards);
  }
  return {scale * velocity, false};
}

}  // namespace hrvo
