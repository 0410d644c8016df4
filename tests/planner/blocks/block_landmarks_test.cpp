// SPDX-License-Identifier: MIT
// The corridor stage's landmark bounds (planner/blocks/block_landmarks.h): never above the true
// centre-to-centre chain length, found here by a plain Dijkstra of the test's own; exact from a
// landmark; 0 between nodes no landmark reaches.
#include "planner/blocks/block_landmarks.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <queue>
#include <random>

namespace bd {
namespace {

std::vector<double> chainLengthsFrom(const BlockGrid& g, int source) {
  std::vector<double> d(static_cast<std::size_t>(g.nodeCount()) + 1,
                        std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  d[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [du, u] = open.top();
    open.pop();
    if (du > d[u])
      continue;
    for (int v : g.neighbours(u))
      if (g.passable(v) && du + distance(g.centre(u), g.centre(v)) < d[v]) {
        d[v] = du + distance(g.centre(u), g.centre(v));
        open.push({d[v], v});
      }
  }
  return d;
}

TEST(BlockLandmarks, TheBoundIsNeverAboveTheChainAndExactFromALandmark) {
  std::mt19937 rng(25);
  int pairs = 0, tight = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int w = 60 + static_cast<int>(rng() % 80), h = 60 + static_cast<int>(rng() % 80);
    OccupancyGrid map(w, h, 0.05);
    for (int k = 0; k < 25; ++k) {  // walls and boxes
      const int c = static_cast<int>(rng() % w), r = static_cast<int>(rng() % h);
      const int cw = 1 + static_cast<int>(rng() % 25), rh = 1 + static_cast<int>(rng() % 4);
      const bool vertical = rng() % 2;
      for (int dr = 0; dr < (vertical ? cw : rh); ++dr)
        for (int dc = 0; dc < (vertical ? rh : cw); ++dc)
          if (c + dc < w && r + dr < h)
            map.setState(c + dc, r + dr, CellState::Occupied);
    }
    const BlockGrid g = makeBlockTopology(map, 10, Connectivity::Free);
    const BlockLandmarks landmarks(g, 4);
    ASSERT_GT(landmarks.count(), 0);
    for (int u = 1; u <= g.nodeCount(); ++u) {
      if (!g.passable(u))
        continue;
      const std::vector<double> d = chainLengthsFrom(g, u);
      const bool isLandmark = std::find(landmarks.landmarks().begin(), landmarks.landmarks().end(),
                                        u) != landmarks.landmarks().end();
      for (int v = 1; v <= g.nodeCount(); ++v) {
        if (!g.passable(v))
          continue;
        const double bound = landmarks.lowerBound(u, v);
        if (d[v] == std::numeric_limits<double>::infinity()) {
          EXPECT_EQ(bound, 0.0) << u << " and " << v << " are not joined";
          continue;
        }
        ASSERT_LE(bound, d[v]) << "nodes " << u << ", " << v;
        if (isLandmark) {
          EXPECT_NEAR(bound, d[v], 1e-6);
          ++tight;
        }
        ++pairs;
      }
    }
  }
  EXPECT_GT(pairs, 10000);
  EXPECT_GT(tight, 100);
}

}  // namespace
}  // namespace bd
