// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "widgets/fieldview/field_scale.h"

namespace bd {
namespace {

TEST(BlockLayout, NumbersBlocksAsThePaper) {
  const BlockLayout layout = makeBlockLayout(100, 100, 10);
  EXPECT_EQ(layout.count(), 100);
  EXPECT_EQ(layout.neighboursOf(55), (std::vector<int>{44, 45, 46, 54, 56, 64, 65, 66}));
  EXPECT_EQ(layout.neighboursOf(1), (std::vector<int>{2, 11, 12}));
  EXPECT_EQ(layout.blockAt({50.5, 85.5}), 86);
  EXPECT_EQ(layout.blockAt({49.9, 80.0}), 85);
  EXPECT_EQ(layout.blockAt({100.0, 5.0}), 0);
}

TEST(BlockLayout, EdgeBlocksArePartial) {
  const BlockLayout layout = makeBlockLayout(25, 12, 10);
  EXPECT_EQ(layout.cols, 3);
  EXPECT_EQ(layout.rows, 2);
  const BlockGrid::Rect r = layout.rect(6);
  EXPECT_EQ(r.x0, 20);
  EXPECT_EQ(r.x1, 25);
  EXPECT_EQ(r.y0, 10);
  EXPECT_EQ(r.y1, 12);
}

TEST(LocalMinima, ThePapersBlock55) {
  // The paper's figure: block 55 (38.8) below 44 (67.4), 45 (43.4), 46 (45.3), 54 (62.5),
  // 56 (40.4), 64 (96.5), 65 (94.4), 66 (94.5); the goal is in block 85. Elsewhere the values
  // fall towards the goal, so no other block is a trap.
  BlockLayout layout = makeBlockLayout(100, 100, 10, 85);
  std::vector<double> values(100);
  for (int id = 1; id <= 100; ++id) {
    values[id - 1] = 100.0 + 5.0 * std::hypot(layout.rowOf(id) - 8, layout.colOf(id) - 4);
  }
  const std::vector<std::pair<int, double>> figure = {{44, 67.4}, {45, 43.4}, {46, 45.3},
                                                      {54, 62.5}, {55, 38.8}, {56, 40.4},
                                                      {64, 96.5}, {65, 94.4}, {66, 94.5}};
  for (const auto& [id, v] : figure)
    values[id - 1] = v;
  values[84] = 10.0;  // the goal's block is the lowest of all, and never a minimum
  EXPECT_EQ(localMinima(layout, values), (std::vector<int>{55}));
  values[54] = 1000.0;  // block 55 raised: 56 becomes the minimum, as the paper describes
  EXPECT_EQ(localMinima(layout, values), (std::vector<int>{56}));
  layout.passable.assign(100, 1);
  layout.passable[55] = 0;  // block 56 impassable: never a minimum, and no lower step for 45
  EXPECT_EQ(localMinima(layout, values), (std::vector<int>{45}));
}

TEST(LocalMinima, UsesStoredNeighbourLists) {
  BlockLayout layout = makeBlockLayout(20, 10, 10);  // two blocks side by side
  layout.neighbours = {{}, {}};                      // a wall: no step leaves either block
  EXPECT_EQ(localMinima(layout, {1.0, 2.0}), (std::vector<int>{1, 2}));
  layout.neighbours = {{2}, {1}};
  EXPECT_EQ(localMinima(layout, {1.0, 2.0}), (std::vector<int>{1}));
  EXPECT_EQ(localMinima(layout, {2.0, 2.0}), (std::vector<int>{1, 2}));  // a tie is no way down
}

TEST(ColourRange, ClippingAndLogKeepTheBowlVisible) {
  Grid2D<double> field(10, 10, 0.0);
  Grid2D<std::uint8_t> obstacles(10, 10, 0);
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c)
      field(c, r) = c + r;
  }
  field(9, 9) = 1e6;  // a ridge on a free pixel
  field(0, 9) = 1e9;  // inside an obstacle: never sets the range
  obstacles(0, 9) = 1;
  const ValueRange linear = colourRange(field, obstacles, FieldScale::Linear);
  EXPECT_DOUBLE_EQ(linear.lower, 0.0);
  EXPECT_DOUBLE_EQ(linear.upper, 1e6);
  const ValueRange clipped = colourRange(field, obstacles, FieldScale::Clipped);
  EXPECT_LT(clipped.upper, 20.0);
  EXPECT_GT(clipped.upper, 10.0);
  const ValueRange log = colourRange(field, obstacles, FieldScale::Logarithmic);
  EXPECT_GT(log.lower, 0.0);
  EXPECT_DOUBLE_EQ(log.upper, 1e6);
}

TEST(ColourRange, FlatFieldStillHasAnInterval) {
  const Grid2D<double> field(4, 4, 7.0);
  for (FieldScale s : {FieldScale::Linear, FieldScale::Clipped, FieldScale::Logarithmic}) {
    const ValueRange r = colourRange(field, {}, s);
    EXPECT_LT(r.lower, r.upper);
  }
}

TEST(BlockValueField, EveryPixelHoldsItsBlocksValue) {
  const BlockLayout layout = makeBlockLayout(25, 12, 10);
  const std::vector<double> values = {1, 2, 3, 4, 5, 6};
  const Grid2D<double> f = blockValueField(layout, values);
  EXPECT_EQ(f.width(), 25);
  EXPECT_EQ(f.height(), 12);
  EXPECT_EQ(f(0, 0), 1);
  EXPECT_EQ(f(19, 9), 2);
  EXPECT_EQ(f(24, 0), 3);
  EXPECT_EQ(f(24, 11), 6);
  EXPECT_EQ(f(10, 10), 5);
}

// A 30 x 10 map, s = 10, a wall at x = 14 cuts block 2 into node 2 (x 10..13) and node 4
// (x 15..19): the layout carries the parts, and the filled field shows each part's own value.
TEST(BlockLayout, APlannerGridWithASplitBlockKeepsItsParts) {
  OccupancyGrid map(30, 10);
  for (int r = 0; r < 10; ++r)
    map.setState(14, r, CellState::Occupied);
  const BlockGrid grid = makeBlocks(Grid2D<double>(30, 10, 1.0), map, 10, Connectivity::Free);
  ASSERT_EQ(grid.nodeCount(), 4);
  const BlockLayout layout = blockLayoutOf(grid, 30, 10, 1);
  EXPECT_EQ(layout.count(), 3);
  EXPECT_EQ(layout.nodeCount(), 4);
  EXPECT_EQ(layout.blockOf(4), 2);
  EXPECT_EQ(layout.partsOf(2), (std::vector<int>{2, 4}));
  EXPECT_EQ(layout.partsOf(3), (std::vector<int>{3}));
  EXPECT_EQ(layout.nodeAt({16.5, 3.5}), 4);
  EXPECT_EQ(layout.nodeAt({12.5, 3.5}), 2);
  EXPECT_EQ(layout.rect(4).x0, 10);
  EXPECT_EQ(layout.neighboursOf(4), (std::vector<int>{3}));
  EXPECT_DOUBLE_EQ(layout.centreOf(4).x, 17.5);  // drawn in its part, not at the block's centre
  EXPECT_DOUBLE_EQ(makeBlockLayout(30, 10, 10).centreOf(2).x, 15.0);  // no grid: the block's

  // Values per node: the goal's block 1 lowest, then the far side 3 -> 4 is a dead end.
  const std::vector<double> values{0.0, 1.0, 5.0, 3.0};
  const Grid2D<double> shown = blockValueField(layout, values);
  EXPECT_EQ(shown(12, 5), 1.0);
  EXPECT_EQ(shown(17, 5), 3.0);  // node 4's pixels, not block 2's first part
  EXPECT_EQ(shown(25, 5), 5.0);
  // Node 4 is a trap (its only neighbour, 3, is higher) even though block 2's first part is not.
  EXPECT_EQ(localMinima(layout, values), (std::vector<int>{4}));
  EXPECT_EQ(greedyDescent(layout, values, 3), (std::vector<int>{3, 4}));
  EXPECT_EQ(greedyDescent(layout, values, 2), (std::vector<int>{2, 1}));
}

TEST(ObstacleMask, UnknownCountsAsBlocked) {
  OccupancyGrid map(3, 1);
  map.setState(1, 0, CellState::Occupied);
  map.setState(2, 0, CellState::Unknown);
  const Grid2D<std::uint8_t> mask = obstacleMask(map);
  EXPECT_EQ(mask(0, 0), 0);
  EXPECT_EQ(mask(1, 0), 1);
  EXPECT_EQ(mask(2, 0), 1);
}

TEST(GreedyDescent, StopsInATrapAndReachesTheGoalOnceFilled) {
  // 3 x 3 blocks, the goal's block 9; a dip at block 5.
  BlockLayout layout = makeBlockLayout(30, 30, 10, 9);
  std::vector<double> values = {9, 8, 7, 8, 2, 6, 7, 6, 1};
  EXPECT_EQ(greedyDescent(layout, values, 1), (std::vector<int>{1, 5, 9}));  // geometric
  // Walls make 5 a cul-de-sac: it joins only 1, 2 and 4.
  layout.neighbours = {{2, 4, 5}, {1, 3, 5}, {2, 6}, {1, 5, 7}, {1, 2, 4},
                       {3, 9},    {4, 8},    {7, 9}, {6, 8}};
  EXPECT_EQ(greedyDescent(layout, values, 1), (std::vector<int>{1, 5}));  // trapped
  values[4] = 20;  // the fill raised the dip; 2 and 4 tie, the lower id wins
  EXPECT_EQ(greedyDescent(layout, values, 1), (std::vector<int>{1, 2, 3, 6, 9}));
  EXPECT_TRUE(greedyDescent(layout, values, 0).empty());
  EXPECT_EQ(greedyDescent(layout, values, 9), (std::vector<int>{9}));
}

}  // namespace
}  // namespace bd
