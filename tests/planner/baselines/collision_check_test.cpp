// SPDX-License-Identifier: MIT
// The baselines' tests check paths with the exact segment check (baseline_test_support.h,
// tests/support/path_checks): a diagonal squeezing between two blocked pixels that touch at a
// corner collides, although every point sampled along it lies in a free pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/baselines/baseline_test_support.h"

namespace bd {
namespace {

// Sampling points only, as the baselines' tests did before: every `step` px in a free pixel.
bool everySampleFree(const OccupancyGrid& map, const Path& path, double step = 0.02) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = static_cast<int>(std::ceil(distance(path[i], path[i + 1]) / step));
    for (int k = 0; k <= n; ++k)
      if (!map.isFree(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n)))
        return false;
  }
  return true;
}

// Pixels (5, 5) and (6, 6) blocked: they touch at the vertex (6, 6).
std::shared_ptr<OccupancyGrid> cornerMap() {
  auto map = test::emptyMap(12, 12);
  map->setState(5, 5, CellState::Occupied);
  map->setState(6, 6, CellState::Occupied);
  return map;
}

TEST(BaselineCollisionCheck, RejectsADiagonalThroughTheCornerOfTwoBlockedPixels) {
  const auto map = cornerMap();
  // From free pixel (6, 5) to free pixel (5, 6) exactly through the vertex (6, 6), off the
  // samples' grid: no sample lands in a blocked pixel.
  const Path squeeze{{6.7, 5.3}, {5.2, 6.8}};
  ASSERT_TRUE(everySampleFree(*map, squeeze));  // what sampling alone would have accepted
  EXPECT_FALSE(test::collisionFree(*map, squeeze));
  // The same squeeze as a leg of a longer path, and the other way round.
  EXPECT_FALSE(test::collisionFree(*map, {{9.5, 2.5}, {6.7, 5.3}, {5.2, 6.8}, {2.5, 9.5}}));
  EXPECT_FALSE(test::collisionFree(*map, {{5.2, 6.8}, {6.7, 5.3}}));
}

TEST(BaselineCollisionCheck, AcceptsTheWaysAroundTheCorner) {
  const auto map = cornerMap();
  // Around the outside of (6, 6), and a diagonal through the other, free, pair's vertex.
  EXPECT_TRUE(test::collisionFree(*map, {{6.7, 5.3}, {7.5, 5.5}, {7.5, 7.5}, {5.5, 7.5}}));
  EXPECT_TRUE(test::collisionFree(*map, {{1.5, 1.5}, {4.5, 4.5}, {4.5, 6.5}}));
  EXPECT_FALSE(test::collisionFree(*map, {{4.5, 4.5}, {5.5, 5.5}}));  // into a blocked pixel
  EXPECT_FALSE(test::collisionFree(*map, {}));                        // no path is no success
}

}  // namespace
}  // namespace bd
