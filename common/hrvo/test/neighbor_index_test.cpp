// SPDX-License-Identifier: Apache-2.0
#include "hrvo/hrvo/neighbor_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace hrvo {
namespace {

// The k nearest within range by brute force, ties by index.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): NeighborIndex::query's order, to compare.
std::vector<int> bruteForce(const std::vector<Vector2>& points, int self, double range, int k) {
  std::vector<std::pair<double, int>> all;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (i == self) continue;
    const double d = (points[i] - points[self]).squaredNorm();
    if (d <= range * range) all.emplace_back(d, i);
  }
  std::sort(all.begin(), all.end());
  std::vector<int> out;
  for (int i = 0; i < std::min<int>(k, static_cast<int>(all.size())); ++i) out.push_back(all[i].second);
  return out;
}

TEST(NeighborIndex, MatchesBruteForceOnRandomPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  for (const int count : {1, 2, 9, 100, 1000}) {
    std::vector<Vector2> points(count);
    for (auto& p : points) p = {coordinate(rng), coordinate(rng)};
    NeighborIndex index;
    index.build(points);
    std::vector<Neighbor> found;
    for (int self = 0; self < count; self += std::max(1, count / 50)) {
      for (const double range : {0.5, 3.0, 100.0}) {
        for (const int k : {0, 1, 10}) {
          index.query(self, range, k, found);
          std::vector<int> ids;
          ids.reserve(found.size());
          for (const auto& n : found) ids.push_back(n.index);
          EXPECT_EQ(ids, bruteForce(points, self, range, k))
              << "count " << count << " self " << self << " range " << range << " k " << k;
        }
      }
    }
  }
}

TEST(NeighborIndex, EqualDistancesAreBrokenByIndex) {
  // Four points at distance 1 from the centre point 0; keep two.
  const std::vector<Vector2> points{{0, 0}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  NeighborIndex index;
  index.build(points);
  std::vector<Neighbor> found;
  index.query(0, 2.0, 2, found);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].index, 1);
  EXPECT_EQ(found[1].index, 2);
}

}  // namespace
}  // namespace hrvo
