// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/neighbor_index.h"

#include <algorithm>

namespace hrvo {

void NeighborIndex::build(std::span<const Vector2> positions) {
  positions_.assign(positions.begin(), positions.end());
  order_.resize(positions_.size());
  for (int i = 0; i < static_cast<int>(order_.size()); ++i) order_[i] = i;
  nodes_.clear();
  nodes_.reserve(2 * positions_.size() / kLeafSize + 2);
  if (!positions_.empty()) buildNode(0, static_cast<int>(positions_.size()));
}

int NeighborIndex::buildNode(int begin, int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({begin, end, -1, -1, positions_[order_[begin]], positions_[order_[begin]]});
  Vector2 lo = positions_[order_[begin]];
  Vector2 hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(positions_[order_[i]]);
    hi = hi.cwiseMax(positions_[order_[i]]);
  }
  nodes_[id].min = lo;
  nodes_[id].max = hi;
  if (end - begin <= kLeafSize) return id;

  // Split the wider side at the median.
  const int axis = (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0 : 1;
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](int a, int b) { return positions_[a][axis] < positions_[b][axis]; });
  const int left = buildNode(begin, middle);
  const int right = buildNode(middle, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

void NeighborIndex::query(int self, double range, int max_neighbors,
                          std::vector<Neighbor>& out) const {
  queryAround(positions_[self], self, range, max_neighbors, out);
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): an index, then a range in m.
void NeighborIndex::queryAround(const Vector2& point, int exclude, double range,
                                int max_neighbors, std::vector<Neighbor>& out) const {
  out.clear();
  if (nodes_.empty() || max_neighbors <= 0 || !(range > 0.0)) return;
  double range_sq = range * range;
  search(0, point, exclude, range_sq, max_neighbors, out);
}

void NeighborIndex::insert(const Neighbor& candidate, int max_neighbors, double& range_sq,
                           std::vector<Neighbor>& out) {
  auto before = [](const Neighbor& a, const Neighbor& b) {
    return a.squared_distance < b.squared_distance ||
           (a.squared_distance == b.squared_distance && a.index < b.index);
  };
  if (static_cast<int>(out.size()) == max_neighbors) {
    if (!before(candidate, out.back())) return;
    out.pop_back();
  }
  out.insert(std::upper_bound(out.begin(), out.end(), candidate, before), candidate);
  // Once full, nothing farther than the farthest kept neighbour can enter.
  if (static_cast<int>(out.size()) == max_neighbors) range_sq = out.back().squared_distance;
}

void NeighborIndex::search(int node_id, const Vector2& point, int self, double& range_sq,
                           int max_neighbors, std::vector<Neighbor>& out) const {
  const Node& node = nodes_[node_id];
  if (node.left < 0) {
    for (int i = node.begin; i < node.end; ++i) {
      const int index = order_[i];
      if (index == self) continue;
      const double squared_distance = (positions_[index] - point).squaredNorm();
      if (squared_distance <= range_sq) {
        insert({index, squared_distance}, max_neighbors, range_sq, out);
      }
    }
    return;
  }
  auto box_distance_sq = [&](const Node& child) {
    const Vector2 gap = (child.min - point).cwiseMax(point - child.max).cwiseMax(0.0);
    return gap.squaredNorm();
  };
  const double left_sq = box_distance_sq(nodes_[node.left]);
  const double right_sq = box_distance_sq(nodes_[node.right]);
  // Nearer child first, so the range shrinks early.
  const int first = left_sq <= right_sq ? node.left : node.right;
  const int second = left_sq <= right_sq ? node.right : node.left;
  const double first_sq = std::min(left_sq, right_sq);
  const double second_sq = std::max(left_sq, right_sq);
  if (first_sq <= range_sq) search(first, point, self, range_sq, max_neighbors, out);
  if (second_sq <= range_sq) search(second, point, self, range_sq, max_neighbors, out);
}

}  // namespace hrvo
