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

// Intersection of rays a + s * da and b + t * db with s, t >= 0, if any.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): two rays, each a point and a direction.
bool intersectRays(const Vector2& a, const Vector2& da, const Vector2& b, const Vector2& db,
                   Vector2& out) {
  const double denominator = det(da, db);
  // Parallel sides meet nowhere useful: any common point is also a projection or an apex.
  if (std::abs(denominator) < 1e-12) return false;
  const Vector2 ab = b - a;
  const double s = det(ab, db) / denominator;
  const double t = det(ab, da) / denominator;
  if (s < 0.0 || t < 0.0) return false;
  out = a + s * da;
  return true;
}

// Points of ray o + t * d (t >= 0, d unit) on the circle |x| = radius; returns how many.
int intersectRayCircle(const Vector2& o, const Vector2& d, double radius, Vector2 out[2]) {
  const double b = o.dot(d);
  const double c = o.squaredNorm() - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return 0;
  const double root = std::sqrt(discriminant);
  int count = 0;
  for (const double t : {-b - root, -b + root}) {
    if (t >= 0.0) out[count++] = o + t * d;
  }
  return count;
}

}  // namespace

bool VelocitySolver::isFree(
    const Vector2& v, std::span<const VelocityObstacle> obstacles,
    // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): m/s, then indices.
    double max_speed, int skip_a, int skip_b) {
  if (v.squaredNorm() > (max_speed + kSpeedTolerance) * (max_speed + kSpeedTolerance)) {
    return false;
  }
  // Candidates near each other are mostly blocked by the same cone: try the last blocker first.
  const int count = static_cast<int>(obstacles.size());
  if (last_blocker_ < count && last_blocker_ != skip_a && last_blocker_ != skip_b &&
      obstacles[last_blocker_].contains(v)) {
    return false;
  }
  for (int k = 0; k < count; ++k) {
    if (k == skip_a || k == skip_b || k == last_blocker_) continue;
    if (obstacles[k].contains(v)) {
      last_blocker_ = k;
      return false;
    }
  }
  return true;
}

VelocityChoice VelocitySolver::solve(std::span<const VelocityObstacle> obstacles,
                                     const Vector2& v_pref, double max_speed) {
  max_speed = std::max(max_speed, 0.0);
  last_blocker_ = 0;
  if (isFree(v_pref, obstacles, max_speed, -1, -1)) return {v_pref, true};

  // Projections of v_pref on every side, nearest first.
  rays_.clear();
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) {
    for (const Vector2* direction : {&obstacles[k].left, &obstacles[k].right}) {
      Ray ray;
      ray.origin = obstacles[k].apex;
      ray.direction = *direction;
      const double t = std::max(0.0, (v_pref - ray.origin).dot(ray.direction));
      ray.projection = ray.origin + t * ray.direction;
      ray.distance = (v_pref - ray.projection).norm();
      ray.obstacle = k;
      rays_.push_back(ray);
    }
  }
  std::sort(rays_.begin(), rays_.end(),
            [](const Ray& a, const Ray& b) { return a.distance < b.distance; });

  Vector2 best = Vector2::Zero();
  double best_distance = kInfinity;
  auto consider = [&](const Vector2& v, int skip_a, int skip_b) {
    const double distance = (v - v_pref).norm();
    if (distance < best_distance && isFree(v, obstacles, max_speed, skip_a, skip_b)) {
      best = v;
      best_distance = distance;
    }
  };

  // The first free projection is the best of all projections.
  for (const Ray& ray : rays_) {
    if (ray.distance >= best_distance) break;
    consider(ray.projection, ray.obstacle, -1);
    if (best_distance < kInfinity) break;
  }

  // The radial point of the max-speed circle.
  const double pref_speed = v_pref.norm();
  if (pref_speed > 0.0 && std::abs(pref_speed - max_speed) < best_distance) {
    consider(v_pref * (max_speed / pref_speed), -1, -1);
  }

  // Apexes, side-side and side-circle intersections. Every such point on a ray is at least as far
  // as the ray's projection, so only rays nearer than the best so far matter.
  const int ray_count = static_cast<int>(rays_.size());
  for (int i = 0; i < ray_count; ++i) {
    const Ray& a = rays_[i];
    if (a.distance >= best_distance) break;
    Vector2 on_circle[2];
    const int circle_points = intersectRayCircle(a.origin, a.direction, max_speed, on_circle);
    for (int c = 0; c < circle_points; ++c) consider(on_circle[c], a.obstacle, -1);
    for (int j = i + 1; j < ray_count; ++j) {
      const Ray& b = rays_[j];
      if (b.distance >= best_distance) break;
      if (a.obstacle == b.obstacle) {
        consider(a.origin, a.obstacle, -1);  // both sides of one cone meet at its apex
        continue;
      }
      Vector2 crossing;
      if (intersectRays(a.origin, a.direction, b.origin, b.direction, crossing)) {
        consider(crossing, a.obstacle, b.obstacle);
      }
    }
  }

  if (best_distance < kInfinity) return {best, true};
  return fallback(obstacles, v_pref, max_speed);
}

VelocityChoice VelocitySolver::fallback(std::span<const VelocityObstacle> obstacles,
                                        const Vector2& v_pref, double max_speed) {
  half_planes_.clear();
  for (const VelocityObstacle& obstacle : obstacles) {
    half_planes_.push_back(reciprocalHalfPlane(
        obstacle.relative_position, obstacle.agent_velocity, obstacle.neighbor_velocity,
        obstacle.combined_radius, obstacle.responsibility, options_.fallback_time_horizon,
        options_.time_step));
  }
  return {half_plane_program_.solve(half_planes_, v_pref, max_speed), false};
}

}  // namespace hrvo
