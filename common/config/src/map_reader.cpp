// SPDX-License-Identifier: Apache-2.0
#include "map_reader.h"

#include <yaml-cpp/yaml.h>

#include <string>

namespace hrvo::config::detail {
namespace {

arena::Polygon readPolygon(const NodeReader& reader, const YAML::Node& node,
                           const std::string& path) {
  if (!node.IsSequence()) {
    reader.fail(path, "expected a sequence of [x, y] vertices, counter-clockwise", node);
  }
  arena::Polygon polygon;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::vector<double> xy =
        reader.numbers(node[k], indexPath(path, k), 2, "a sequence of 2 numbers [x, y]");
    polygon.emplace_back(xy[0], xy[1]);
  }
  if (const auto problem = arena::polygonProblem(polygon)) reader.fail(path, *problem, node);
  return polygon;
}

}  // namespace

arena::StaticMap readStaticMap(const NodeReader& reader, const std::vector<Entry>& top) {
  arena::StaticMap map;
  if (const YAML::Node* node = find(top, "arena")) {
    map.arena = readPolygon(reader, *node, "arena");
  }
  if (const YAML::Node* node = find(top, "obstacles")) {
    if (!node->IsSequence()) {
      reader.fail("obstacles", "expected a sequence of polygons", *node);
    }
    if (node->size() > kMaxObstacles) {
      reader.fail("obstacles", "at most " + std::to_string(kMaxObstacles) + " obstacles",
                  std::to_string(node->size()) + " obstacles");
    }
    std::size_t vertices = map.arena ? map.arena->size() : 0;
    for (std::size_t k = 0; k < node->size(); ++k) {
      map.obstacles.push_back(readPolygon(reader, (*node)[k], indexPath("obstacles", k)));
      vertices += map.obstacles.back().size();
      if (vertices > kMaxMapVertices) {
        reader.fail(indexPath("obstacles", k),
                    "the map has more than " + std::to_string(kMaxMapVertices) +
                        " vertices (arena and obstacles together)",
                    std::to_string(vertices) + " vertices so far");
      }
    }
  }
  return map;
}

}  // namespace hrvo::config::detail
