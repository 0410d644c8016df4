// SPDX-License-Identifier: MIT
// The corner index the taut path searches its triangles with (planner/paths/corner_index.h): its
// first and last corner of a row's range agree with a scan of the four squares at every vertex.
#include "planner/paths/corner_index.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "planner/paths/taut_path.h"

namespace bd {
namespace {

// A vertex is a corner when one of the four squares meeting there is blocked or off the map.
bool cornerByScan(const OccupancyGrid& map, int x, int y) {
  auto blocked = [&](int c, int r) { return !map.isFree(c, r); };
  return blocked(x - 1, y - 1) || blocked(x, y - 1) || blocked(x - 1, y) || blocked(x, y);
}

TEST(CornerIndex, FirstAndLastCornerOfARangeAgreeWithAScanOfTheSquares) {
  std::mt19937 rng(25);
  int checked = 0, found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 40), h = 5 + static_cast<int>(rng() % 40);
    OccupancyGrid map(w, h, 0.05);
    const double density = 0.02 * static_cast<double>(rng() % 20);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        if (u(rng) < density)
          map.setState(c, r, CellState::Occupied);
    const CornerIndex index = mapCornerIndex(map);
    for (int y = -1; y <= h + 1; ++y)
      for (int x0 = -1; x0 <= w + 1; ++x0)
        for (int x1 = x0 - 1; x1 <= w + 1; x1 += 1 + static_cast<int>(rng() % 3)) {
          std::optional<int> first, last;
          for (int x = x0; x <= x1; ++x)
            if (cornerByScan(map, x, y)) {
              if (!first)
                first = x;
              last = x;
            }
          ASSERT_EQ(index.firstFrom(y, x0, x1), first)
              << "row " << y << " [" << x0 << ", " << x1 << "]";
          ASSERT_EQ(index.lastUpTo(y, x0, x1), last)
              << "row " << y << " [" << x0 << ", " << x1 << "]";
          ++checked;
          found += first.has_value();
        }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(found, checked / 2);
  EXPECT_LT(found, checked);  // some ranges hold no corner
}

}  // namespace
}  // namespace bd
