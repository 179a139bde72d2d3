#pragma once

#include "hrvo/hrvo/velocity_obstacle.h"

namespace hrvo {

/// How a neighbour that the sensors have not measured for a while is avoided.
struct UnseenPolicy {
  /// [m/s] The fastest any neighbour can move (the Create's top wheel speed). The reach of an
  /// unseen neighbour grows at this rate plus its last estimated speed.
  double neighbor_max_speed = 0.5;
  /// [s] Unseen longer than this, a cooperative neighbour is avoided as a non-cooperative one:
  /// its own agent has stopped it (its state is as old to it), so it no longer reciprocates.
  double reciprocity_timeout = 0.5;
};

/// A neighbour's disc grown for the time it has gone unmeasured (the sensing extension of
/// Section IV-C: HRVO* covers what the filter knows, this covers what it cannot know).
///
/// `state` is the neighbour's estimate predicted to the agent's time at constant velocity (its
/// last measured position p0 plus v * unseen_for). Whatever it did since, at speeds up to
/// `max_speed` it is within max_speed * unseen_for of p0, so within
/// (max_speed + |v|) * unseen_for of the prediction: the radius grows by that reach. Every
/// position it could have reached stays inside the disc; nothing about it is forgotten.
///
/// @param unseen_for [s] time since the neighbour was last measured, counted against the agent's
///   own newest measurement (0 when both come from the same camera frame); <= 0 or not finite
///   leaves the disc as it is.
/// @param max_speed [m/s] >= 0
DiscState widenUnseen(DiscState state, double unseen_for, double max_speed);

}  // namespace hrvo
