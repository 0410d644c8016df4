// SPDX-License-Identifier: MIT
// The block graph's edges that keep the clearance (comfort_edges.h), on a 20x10 map of two 10 px
// blocks (ids 1 and 2) side by side.
#include "planner/bulldozer/comfort_edges.h"

#include <gtest/gtest.h>

#include <vector>

#include "planner/paths/clearance.h"

namespace bd {
namespace {

bool comfortable(const OccupancyGrid& map, double wantPx) {
  const BlockGrid blocks = makeBlockTopology(map, 10, Connectivity::Free);
  const ClearanceField field(map);
  const ClearanceCost cost(field, wantPx);
  const ComfortEdges edges(blocks, map, cost);
  EXPECT_TRUE(edges.comfortable(1, 1));
  EXPECT_EQ(edges.comfortable(std::vector<int>{1, 2}), edges.comfortable(1, 2));
  return edges.comfortable(1, 2) && edges.comfortable(2, 1);
}

TEST(ComfortEdges, AGapNarrowerThanTheClearanceIsNotComfortable) {
  OccupancyGrid map(20, 10);
  for (int y = 0; y < 4; ++y)
    map.setState(9, y, CellState::Occupied);
  for (int y = 6; y < 10; ++y)
    map.setState(10, y, CellState::Occupied);
  // Two pixels of gap across the border (rows 4 and 5): each is next to an obstacle square.
  EXPECT_FALSE(comfortable(map, 1.5));
  EXPECT_TRUE(comfortable(OccupancyGrid(20, 10), 1.5));
  // Without a wall at all the border keeps up to the map's own clearance (no obstacle: infinite).
  EXPECT_TRUE(comfortable(OccupancyGrid(20, 10), 50.0));
}

}  // namespace
}  // namespace bd
