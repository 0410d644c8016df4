// SPDX-License-Identifier: MIT
// The taut stage's test that two corridors are one homotopy class (corridor_homotopy.h), on a
// 50x50 map of 10 px blocks (ids 1..25, row-major, 5 a row).
#include "planner/bulldozer/corridor_homotopy.h"

#include <gtest/gtest.h>

#include <vector>

namespace bd {
namespace {

OccupancyGrid freeMap() {
  return OccupancyGrid(50, 50);
}

void block(OccupancyGrid& map, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      map.setState(x, y, CellState::Occupied);
}

bool oneClass(const OccupancyGrid& map, std::vector<int> built, std::vector<int> other,
              const Path& path) {
  const BlockGrid blocks = makeBlockTopology(map, 10, Connectivity::Free);
  NodeSet buffer;
  return oneHomotopyClass(blocks, map, built, other, path, buffer);
}

const Path kDiagonal{{5.5, 5.5}, {45.5, 44.5}};  // through blocks 1, 7, 13, 19, 25 (no corner)

// Along the diagonal, corridors beside each other and the path between them: one class, also with
// an obstacle outside their union.
TEST(CorridorHomotopy, NeighbouringCorridorsAroundThePathAreOneClass) {
  EXPECT_TRUE(oneClass(freeMap(), {1, 7, 13, 19, 25}, {1, 2, 8, 14, 20, 25}, kDiagonal));
  OccupancyGrid map = freeMap();
  block(map, 43, 3, 47, 7);  // in block 5, two blocks from either corridor
  EXPECT_TRUE(oneClass(map, {1, 7, 13, 19, 25}, {1, 2, 8, 14, 20, 25}, kDiagonal));
}

// An obstacle inside a corridor's block, free space all round it, is a hole of the union.
TEST(CorridorHomotopy, AnObstacleInsideACorridorBlockIsAHole) {
  OccupancyGrid map = freeMap();
  block(map, 21, 26, 24, 28);  // in block 13, below the diagonal
  EXPECT_FALSE(oneClass(map, {1, 7, 13, 19, 25}, {1, 7, 13, 19, 25}, kDiagonal));
}

// Round both sides of the middle (top row and right column, left column and bottom row): the
// blocks between them are in neither, so they are a hole whether or not anything blocks them
// (the test is sufficient, not necessary).
TEST(CorridorHomotopy, CorridorsRoundBothSidesOfTheMiddleAreNotOneClass) {
  const Path round{{5.5, 5.5}, {44.5, 5.5}, {44.5, 45.5}};
  const std::vector<int> top{1, 2, 3, 4, 5, 10, 15, 20, 25};
  const std::vector<int> left{1, 6, 11, 16, 21, 22, 23, 24, 25};
  EXPECT_FALSE(oneClass(freeMap(), top, left, round));
  OccupancyGrid map = freeMap();
  block(map, 23, 23, 27, 27);
  EXPECT_FALSE(oneClass(map, top, left, round));
}

// The corridor to be built may leave its blocks (a detour goes where it is shortest): the blocks
// next to it count. Here an obstacle in block 8, below the top row that both corridors and the
// path take, is enclosed by the row's neighbours.
TEST(CorridorHomotopy, TheBlocksNextToTheOtherCorridorCount) {
  OccupancyGrid map = freeMap();
  block(map, 23, 13, 27, 17);
  const Path along{{5.5, 5.5}, {45.5, 5.5}};
  const std::vector<int> top{1, 2, 3, 4, 5};
  EXPECT_FALSE(oneClass(map, top, top, along));
  EXPECT_TRUE(oneClass(freeMap(), top, top, along));
}

// The path's own blocks count: corridors down the left column and along the bottom row, an
// obstacle in block 9 two blocks from them; a path round the other side of it is not their class.
TEST(CorridorHomotopy, ThePathsOwnBlocksCount) {
  OccupancyGrid map = freeMap();
  block(map, 33, 13, 37, 17);
  const std::vector<int> corridor{1, 6, 11, 16, 21, 22, 23, 24, 25};
  const Path inside{{5.5, 5.5}, {4.5, 44.5}, {45.5, 45.5}};
  EXPECT_TRUE(oneClass(map, corridor, corridor, inside));
  const Path round{{5.5, 5.5}, {44.5, 4.5}, {45.5, 45.5}};  // the top row, the right column
  EXPECT_FALSE(oneClass(map, corridor, corridor, round));
}

}  // namespace
}  // namespace bd
