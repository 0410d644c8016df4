// SPDX-License-Identifier: MIT
// The maps shipped in maps/ (made by scripts/make-paper-maps.py): each loads, its default start and
// goal are free and joined by a free path, and map4 shows the paper's U-trap situation.
#include <gtest/gtest.h>

#include <deque>
#include <filesystem>
#include <set>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"

namespace bd {
namespace {

std::string shipped(const std::string& name) {
  return test::sourceDir() + "/maps/" + name;
}

// 8-connected breadth-first search on free cells, a diagonal step needing both side cells free.
bool joined(const OccupancyGrid& grid, Cell from, Cell to) {
  Grid2D<char> seen(grid.width(), grid.height(), 0);
  std::deque<Cell> queue{from};
  seen(from) = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (c == to)
      return true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.col + dx, c.row + dy};
        if ((dx == 0 && dy == 0) || !grid.isFree(n) || seen(n))
          continue;
        if (dx != 0 && dy != 0 &&
            (!grid.isFree(c.col + dx, c.row) || !grid.isFree(c.col, c.row + dy)))
          continue;
        seen(n) = 1;
        queue.push_back(n);
      }
    }
  }
  return false;
}

TEST(PaperMaps, EveryShippedMapLoadsWithAFreeReachableStartAndGoal) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(shipped(""))) {
    if (e.path().extension() == ".yaml")
      names.insert(e.path().filename().string());
  }
  for (const char* required : {"map1.yaml", "map2.yaml", "map3.yaml", "map4.yaml"}) {
    EXPECT_TRUE(names.count(required)) << required;
  }
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    const LoadedMap m = loadMap(shipped(name));
    ASSERT_TRUE(m.start.has_value());
    ASSERT_TRUE(m.goal.has_value());
    EXPECT_DOUBLE_EQ(m.grid.resolution(), 0.05);
    EXPECT_EQ(m.grid.origin(), MapOrigin{});
    // The SLAM-like warehouse (issue #13) has unknown space outside and in unseen rooms.
    if (name == "warehouse.yaml")
      EXPECT_GT(m.grid.count(CellState::Unknown), 0u);
    else
      EXPECT_EQ(m.grid.count(CellState::Unknown), 0u);
    EXPECT_GT(m.grid.count(CellState::Occupied), 0u);
    ASSERT_TRUE(m.grid.isFree(*m.start));
    ASSERT_TRUE(m.grid.isFree(*m.goal));
    EXPECT_TRUE(joined(m.grid, cellOf(*m.start), cellOf(*m.goal)));
  }
}

TEST(PaperMaps, TheFourPaperMapsAre100By100) {
  for (const char* name : {"map1.yaml", "map2.yaml", "map3.yaml", "map4.yaml"}) {
    const LoadedMap m = loadMap(shipped(name));
    EXPECT_EQ(m.grid.width(), 100) << name;
    EXPECT_EQ(m.grid.height(), 100) << name;
  }
}

TEST(PaperMaps, Map4IsTheUShapeInFrontOfTheGoal) {
  const LoadedMap m = loadMap(shipped("map4.yaml"));
  // The goal inside block 85 (x 40-49, y 80-89); the start above the U.
  EXPECT_EQ(cellOf(*m.goal).col / 10, 4);
  EXPECT_EQ(cellOf(*m.goal).row / 10, 8);
  EXPECT_LT(m.start->y, 25.0);
  // The cavity (block 55) is free and open upwards: the column above it is free up to the top.
  for (int y = 0; y < 60; ++y) {
    for (int x = 40; x < 50; ++x)
      ASSERT_TRUE(m.grid.isFree(x, y)) << x << "," << y;
  }
  // The bottom wall closes the cavity between the arms; the arms close its sides.
  for (int x = 30; x <= 63; ++x)
    EXPECT_FALSE(m.grid.isFree(x, 62)) << x;
  for (int y = 25; y <= 65; ++y) {
    EXPECT_FALSE(m.grid.isFree(31, y)) << y;
    EXPECT_FALSE(m.grid.isFree(61, y)) << y;
  }
  // A straight descent from the start hits the wall: the goal is behind the U.
  bool blocked = false;
  for (double y = m.start->y; y < m.goal->y; y += 0.25) {
    blocked = blocked || !m.grid.isFree(Point2{m.start->x, y});
  }
  EXPECT_TRUE(blocked);
}

TEST(PaperMaps, Map4BlockAveragesShowTheTrapInBlock55) {
  // The paper's block figure: with s = 10 and the default field, block 55 is the local minimum.
  const LoadedMap m = loadMap(shipped("map4.yaml"));
  const FieldParameters params;
  const Grid2D<double> field = potentialField(repulsiveField(m.grid, params), *m.goal, params);
  const BlockGrid blocks = makeBlocks(field, m.grid, 10, Connectivity::Geometric);
  ASSERT_EQ(blocks.blockAt(*m.goal), 85);
  std::vector<int> minima;
  for (int id = 1; id <= blocks.count(); ++id) {
    if (id == 85)
      continue;
    bool lowest = true;
    for (const int n : blocks.neighbours(id))
      lowest = lowest && blocks.value(id) < blocks.value(n);
    if (lowest)
      minima.push_back(id);
  }
  EXPECT_EQ(minima, std::vector<int>{55});
}

}  // namespace
}  // namespace bd
