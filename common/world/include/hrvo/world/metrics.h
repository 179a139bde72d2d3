// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hrvo/world/world.h"

namespace hrvo::world {

/// Run metrics, as written to the metrics JSON.
struct Metrics {
  std::string scenario;
  std::string mode;
  bool all_reached = false;
  int robots = 0;                    ///< robots with a goal
  int arrived = 0;                   ///< of those, within goal_radius at the end
  /// Robot pairs that overlapped by more than kCollisionDepth, plus the wall collisions.
  int collisions = 0;
  std::vector<std::pair<int, int>> collision_pairs;  ///< robot ids, first < second
  /// (robot, polygon) pairs where a robot with a goal went more than kCollisionDepth into an
  /// obstacle or out of the arena.
  int wall_collisions = 0;
  /// Robot id and polygon ("arena", "obstacles[2]"), by id then polygon (the arena first).
  std::vector<std::pair<int, std::string>> wall_collision_pairs;
  /// [m] min over time of the clearance of every counted pair (distance - r_A - r_B) and of every
  /// robot with a goal from every wall (distance to it - r); 0 when nothing counts.
  double min_clearance_m = 0.0;
  double makespan_s = 0.0;           ///< last arrival, or the elapsed time if not all arrived
  /// Mean arrival time / (shortest distance / pref_speed): the straight distance, or on a static
  /// map the shortest route round it for the robot's radius (arena::Roadmap).
  double mean_time_ratio = 0.0;
  double mean_path_ratio = 0.0;      ///< mean path length / the same shortest distance
  double oscillations_per_robot = 0.0;
  double solver_ns_per_agent_step = 0.0;
  int infeasible_agent_steps = 0;    ///< agent-steps where no free velocity existed
  /// agent-steps that avoided at least one neighbour grown for going unmeasured (sensing dropouts)
  long unseen_neighbor_agent_steps = 0;
  long stale_stop_agent_steps = 0;   ///< agent-steps stopped because the own state was stale
  int dropouts = 0;                  ///< sensing dropouts started (all robots)
  long agent_steps = 0;
  int steps = 0;
  double sim_time_s = 0.0;
};

/// [m] Overlap beyond which two discs have collided.
inline constexpr double kCollisionDepth = 1e-3;

/// Accumulates the metrics from ground-truth snapshots, one per step from t = 0.
/// Pairs of two non-cooperative obstacles are not counted; walls count for robots with a goal (a
/// moving obstacle follows its script wherever it leads). Clearance and collisions are checked at
/// every snapshot, exactly over all pairs however crowded (on a uniform grid); path length and
/// oscillations are sampled every `motion_sample_period` [s] (0: every snapshot), so that a
/// simulator integrating at a fine physics step still counts heading changes per sensing cycle, as
/// the batch simulator does.
class MetricsRecorder {
 public:
  explicit MetricsRecorder(double motion_sample_period = 0.0)
      : motion_sample_period_(motion_sample_period) {}

  /// Adds one snapshot. No allocation once warmed up, except for a pair's first collision.
  void observe(const World& world);
  /// Final metrics; the solver and infeasibility figures are filled in by the caller.
  [[nodiscard]] Metrics finish(const World& world) const;

 private:
  struct Track {
    double path_length = 0.0;
    double last_x = 0.0, last_y = 0.0, last_theta = 0.0;
    double last_turn_sign = 0.0;
    int oscillations = 0;
    bool started = false;
  };
  /// A robot in the clearance grid: its cell (row * kRowStride + column) and its index.
  struct GridEntry {
    std::int64_t cell;
    int robot;
  };

  void observeClearance(const std::vector<RobotTruth>& robots);
  void observeWalls(const World& world);
  void checkPairsWithin(const std::vector<RobotTruth>& robots, double min_x, double min_y,
                        double cell_size);

  double motion_sample_period_;
  double last_motion_time_ = -1e300;
  std::vector<Track> tracks_;
  std::set<std::pair<int, int>> collided_;
  std::set<std::pair<int, int>> wall_collided_;  ///< robot id, polygon (-1: the arena)
  std::optional<double> min_clearance_;  ///< [m] absent until a counted pair is seen
  int steps_ = 0;
  std::vector<GridEntry> grid_;  ///< reused by every snapshot
};

/// The metrics as a JSON object, keys in the order of Metrics (non-finite numbers are null).
nlohmann::ordered_json metricsJson(const Metrics& metrics);
/// Writes metricsJson(metrics), indented by two, and a newline.
void writeMetricsJson(const Metrics& metrics, std::ostream& out);

/// Writes the trace CSV header "t,id,x,y,theta,vx,vy".
void writeTraceHeader(std::ostream& out);
/// Appends one row per robot for the world's current time.
void writeTraceRows(const World& world, std::ostream& out);

}  // namespace hrvo::world
