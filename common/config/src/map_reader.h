// SPDX-License-Identifier: Apache-2.0
#pragma once

// Reading the static map's keys (`arena`, `obstacles`) of a scenario or a map file.

#include <vector>

#include "hrvo/arena/static_map.h"
#include "yaml_detail.h"

namespace hrvo::config::detail {

/// Obstacles a map may hold at most.
inline constexpr std::size_t kMaxObstacles = 1000;
/// Vertices of the arena and all obstacles together at most: every agent builds a roadmap whose
/// cost grows with their cube (measured: 400 vertices 0.9 s, 1000 vertices 7.5 s at start-up).
inline constexpr std::size_t kMaxMapVertices = 1000;

/// The `arena` and `obstacles` entries of `top` (either may be absent): each a simple
/// counter-clockwise polygon of [x, y] vertices. Fails naming the polygon's key path, e.g.
/// "obstacles[1]: edges 0 and 2 cross (got '[[0, 0], [1, 1], [1, 0], [0, 1]]')".
arena::StaticMap readStaticMap(const NodeReader& reader, const std::vector<Entry>& top);

}  // namespace hrvo::config::detail
