// SPDX-License-Identifier: MIT
#include "planner/blocks/block_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <queue>
#include <random>
#include <string>

#include "planner/core/input_error.h"
#include "planner/optimizers/random.h"

namespace bd {
namespace {

Grid2D<double> rampField(int w, int h) {
  Grid2D<double> f(w, h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      f(c, r) = c + 1000.0 * r;
  return f;
}

TEST(BlockGrid, NumbersBlocksLikeThePaper) {
  OccupancyGrid map(100, 100);
  const BlockGrid b = makeBlocks(rampField(100, 100), map, 10, Connectivity::Geometric);
  EXPECT_EQ(b.rows(), 10);
  EXPECT_EQ(b.cols(), 10);
  EXPECT_EQ(b.neighbours(55), (std::vector<int>{44, 45, 46, 54, 56, 64, 65, 66}));
  EXPECT_EQ(b.neighbours(1), (std::vector<int>{2, 11, 12}));
  EXPECT_EQ(b.neighbours(100), (std::vector<int>{89, 90, 99}));
  // The goal of the paper's figure, (45, 85), lies in block 85.
  EXPECT_EQ(b.blockAt({45.0, 85.0}), 85);
  EXPECT_EQ(b.blockAt({0.0, 0.0}), 1);
  EXPECT_EQ(b.blockAt({100.0, 5.0}), 0);
  EXPECT_EQ(b.blockAt({-0.1, 5.0}), 0);
}

TEST(BlockGrid, ValueIsTheMeanOfAllPixelsIncludingObstacles) {
  OccupancyGrid map(20, 10);
  Grid2D<double> f(20, 10, 1.0);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c)
      map.setState(c, r, CellState::Occupied);
  f(3, 4) = 101.0;  // one pixel of 100 in an all-obstacle block
  const BlockGrid b = makeBlocks(f, map, 10, Connectivity::Geometric);
  EXPECT_DOUBLE_EQ(b.value(1), 2.0);
  EXPECT_FALSE(b.passable(1));
  EXPECT_TRUE(b.passable(2));
}

TEST(BlockGrid, PartialEdgeBlocks) {
  OccupancyGrid map(25, 13);
  const Grid2D<double> f = rampField(25, 13);
  const BlockGrid b = makeBlocks(f, map, 10, Connectivity::Geometric);
  EXPECT_EQ(b.cols(), 3);
  EXPECT_EQ(b.rows(), 2);
  const auto rc = b.rect(6);  // bottom-right: 5 x 3 pixels
  EXPECT_EQ(rc.x0, 20);
  EXPECT_EQ(rc.x1, 25);
  EXPECT_EQ(rc.y0, 10);
  EXPECT_EQ(rc.y1, 13);
  // Mean of c + 1000 r over c in 20..24, r in 10..12.
  EXPECT_DOUBLE_EQ(b.value(6), 22.0 + 11000.0);
  EXPECT_EQ(b.blockAt({24.9, 12.9}), 6);
  EXPECT_EQ(b.neighbours(6), (std::vector<int>{2, 3, 5}));
}

// A vertical wall one pixel thin inside the column of blocks 2 | 3 border region.
TEST(BlockGrid, ThinWallSeparatesInFreeModeOnly) {
  OccupancyGrid map(30, 10);
  for (int r = 0; r < 10; ++r)
    map.setState(14, r, CellState::Occupied);  // inside block 2
  const Grid2D<double> f(30, 10, 0.0);
  const BlockGrid geo = makeBlocks(f, map, 10, Connectivity::Geometric);
  const BlockGrid free = makeBlocks(f, map, 10, Connectivity::Free);
  EXPECT_TRUE(geo.connected(1, 2));
  EXPECT_TRUE(geo.connected(2, 3));
  EXPECT_EQ(geo.nodeCount(), 3);
  // Free: the wall cuts block 2 into two parts, x 10..13 (node 2, the block's id) and x 15..19
  // (node 4): a robot cannot go 1 -> 2 -> 3 through block 2.
  ASSERT_EQ(free.nodeCount(), 4);
  EXPECT_EQ(free.blockOf(4), 2);
  EXPECT_EQ(free.partsOf(2), (std::vector<int>{2, 4}));
  EXPECT_EQ(free.nodeAt({12.5, 5.5}), 2);
  EXPECT_EQ(free.nodeAt({16.5, 5.5}), 4);
  EXPECT_EQ(free.nodeAt({14.5, 5.5}), 2);  // the wall pixel: its block's id
  EXPECT_EQ(free.blockAt({16.5, 5.5}), 2);
  EXPECT_EQ(free.neighbours(1), (std::vector<int>{2}));
  EXPECT_EQ(free.neighbours(2), (std::vector<int>{1}));
  EXPECT_EQ(free.neighbours(3), (std::vector<int>{4}));
  EXPECT_EQ(free.neighbours(4), (std::vector<int>{3}));
  EXPECT_EQ(free.rect(4).x0, 10);
  EXPECT_EQ(free.value(4), free.value(2));  // every part carries the block's mean
  // Each part's centre is the mean of its pixels: x 10..13 -> 12, x 15..19 -> 17.5.
  EXPECT_DOUBLE_EQ(free.centre(2).x, 12.0);
  EXPECT_DOUBLE_EQ(free.centre(4).x, 17.5);
  EXPECT_DOUBLE_EQ(free.centre(4).y, 5.0);
  EXPECT_DOUBLE_EQ(geo.centre(2).x, (12.0 * 4 + 17.5 * 5) / 9);  // the whole block's free pixels
  // Put the wall on the border: now 1 and 2 are cut.
  OccupancyGrid border(30, 10);
  for (int r = 0; r < 10; ++r)
    border.setState(10, r, CellState::Occupied);
  const BlockGrid cut = makeBlocks(f, border, 10, Connectivity::Free);
  EXPECT_FALSE(cut.connected(1, 2));
  EXPECT_FALSE(cut.connected(2, 1));
  EXPECT_TRUE(cut.connected(2, 3));
  EXPECT_TRUE(makeBlocks(f, border, 10, Connectivity::Geometric).connected(1, 2));
}

TEST(BlockGrid, DiagonalBlocksNeedTheCornerOpenWithoutCornerCutting) {
  OccupancyGrid map(20, 20);
  const Grid2D<double> f(20, 20, 0.0);
  EXPECT_TRUE(makeBlocks(f, map, 10, Connectivity::Free).connected(1, 4));
  map.setState(10, 9, CellState::Occupied);  // one side cell of the corner step (9,9)->(10,10)
  const BlockGrid b = makeBlocks(f, map, 10, Connectivity::Free);
  EXPECT_FALSE(b.connected(1, 4));
  // (10, 9) is also a corner cell of the other diagonal pair: 2 and 3 are cut too.
  EXPECT_FALSE(b.connected(2, 3));
  EXPECT_TRUE(b.connected(1, 2));  // the orthogonal pairs still cross their edges
  EXPECT_TRUE(b.connected(1, 3));
}

TEST(BlockGrid, ObstacleBlocksAreImpassableAndUnconnectedInFreeMode) {
  OccupancyGrid map(30, 30);
  for (int r = 10; r < 20; ++r)
    for (int c = 10; c < 20; ++c)
      map.setState(c, r, CellState::Occupied);
  const Grid2D<double> f(30, 30, 0.0);
  const BlockGrid free = makeBlocks(f, map, 10, Connectivity::Free);
  EXPECT_FALSE(free.passable(5));
  EXPECT_TRUE(free.neighbours(5).empty());
  EXPECT_EQ(free.neighbours(1), (std::vector<int>{2, 4}));
  const BlockGrid geo = makeBlocks(f, map, 10, Connectivity::Geometric);
  EXPECT_EQ(geo.neighbours(5).size(), 8u);
}

// Reference: a flood fill from the pixels of node a, inside the pixels of nodes a and b; and the
// parts themselves by a flood fill inside each block.
bool floodConnected(const OccupancyGrid& map, const BlockGrid& g, int a, int b) {
  auto inUnion = [&](int c, int r) {
    const int n = g.nodeAtCell(c, r);
    return map.isFree(c, r) && (n == a || n == b);
  };
  std::vector<char> seen(static_cast<std::size_t>(map.width()) * map.height(), 0);
  std::queue<Cell> q;
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      if (map.isFree(c, r) && g.nodeAtCell(c, r) == a) {
        seen[r * map.width() + c] = 1;
        q.push({c, r});
      }
  while (!q.empty()) {
    const Cell cur = q.front();
    q.pop();
    if (g.nodeAtCell(cur.col, cur.row) == b)
      return true;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int c = cur.col + dc, r = cur.row + dr;
        if ((!dc && !dr) || c < 0 || r < 0 || c >= map.width() || r >= map.height() ||
            !inUnion(c, r))
          continue;
        if (dc && dr && (!map.isFree(cur.col + dc, cur.row) || !map.isFree(cur.col, cur.row + dr)))
          continue;
        if (seen[r * map.width() + c])
          continue;
        seen[r * map.width() + c] = 1;
        q.push({c, r});
      }
  }
  return false;
}

// Two free pixels of one block share a node exactly when an 8-connected path without corner
// cutting joins them inside the block.
void expectPartsAreTheBlocksComponents(const OccupancyGrid& map, const BlockGrid& g,
                                       const std::string& what) {
  for (int id = 1; id <= g.count(); ++id) {
    const auto rc = g.rect(id);
    std::vector<Cell> cells;
    for (int r = rc.y0; r < rc.y1; ++r)
      for (int c = rc.x0; c < rc.x1; ++c)
        if (map.isFree(c, r))
          cells.push_back({c, r});
    if (cells.empty()) {
      EXPECT_FALSE(g.passable(id)) << what;
      continue;
    }
    // Label by repeated 8-connected floods without corner cutting, inside the block.
    std::map<std::pair<int, int>, int> label;
    int parts = 0;
    for (const Cell& seed : cells) {
      if (label.count({seed.col, seed.row}))
        continue;
      ++parts;
      std::queue<Cell> q;
      q.push(seed);
      label[{seed.col, seed.row}] = parts;
      while (!q.empty()) {
        const Cell cur = q.front();
        q.pop();
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const int c = cur.col + dc, r = cur.row + dr;
            if ((!dc && !dr) || c < rc.x0 || r < rc.y0 || c >= rc.x1 || r >= rc.y1 ||
                !map.isFree(c, r) || label.count({c, r}))
              continue;
            if (dc && dr &&
                (!map.isFree(cur.col + dc, cur.row) || !map.isFree(cur.col, cur.row + dr)))
              continue;
            label[{c, r}] = parts;
            q.push({c, r});
          }
      }
    }
    EXPECT_EQ(g.partsOf(id).size(), std::size_t(parts)) << what << " block " << id;
    for (const Cell& a : cells) {
      EXPECT_EQ(g.blockOf(g.nodeAtCell(a.col, a.row)), id) << what;
      EXPECT_TRUE(g.passable(g.nodeAtCell(a.col, a.row))) << what;
    }
    for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
      const Cell a = cells[i], b = cells[i + 1];
      const bool sameLabel = label[{a.col, a.row}] == label[{b.col, b.row}];
      const bool sameNode = g.nodeAtCell(a.col, a.row) == g.nodeAtCell(b.col, b.row);
      EXPECT_EQ(sameLabel, sameNode) << what << " block " << id;
    }
  }
}

TEST(BlockGrid, FreeConnectivityAgreesWithAFloodFillInTheUnion) {
  int splitBlocks = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    const int s = 2 + static_cast<int>(rng() % 6);
    const int w = 5 + static_cast<int>(rng() % 30), h = 5 + static_cast<int>(rng() % 30);
    OccupancyGrid map(w, h);
    const double density = 0.2 + 0.5 * (rng() % 100) / 100.0;
    std::uniform_real_distribution<double> u(0, 1);
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        if (u(rng) < density)
          map.setState(c, r, CellState::Occupied);
    const BlockGrid b = makeBlocks(Grid2D<double>(w, h, 0.0), map, s, Connectivity::Free);
    const BlockGrid geo = makeBlocks(Grid2D<double>(w, h, 0.0), map, s, Connectivity::Geometric);
    const std::string what = "seed " + std::to_string(seed);
    expectPartsAreTheBlocksComponents(map, b, what);
    splitBlocks += b.nodeCount() - b.count();
    for (int id = 1; id <= b.nodeCount(); ++id) {
      if (!b.passable(id))
        continue;
      for (int block : geo.neighbours(b.blockOf(id)))
        for (int other : b.partsOf(block)) {
          if (!b.passable(other))
            continue;
          EXPECT_EQ(b.connected(id, other), floodConnected(map, b, id, other))
              << what << " nodes " << id << "-" << other;
          EXPECT_EQ(b.connected(id, other), b.connected(other, id)) << what;
        }
    }
  }
  EXPECT_GT(splitBlocks, 20);  // the maps do cut blocks into parts
}

// The test's own labelling: a breadth-first search over neighbours() from every unlabelled passable
// node.
std::vector<int> searchedComponents(const BlockGrid& b) {
  std::vector<int> label(b.nodeCount(), 0);
  int next = 0;
  for (int first = 1; first <= b.nodeCount(); ++first) {
    if (!b.passable(first) || label[first - 1] != 0)
      continue;
    label[first - 1] = ++next;
    std::queue<int> open;
    open.push(first);
    while (!open.empty()) {
      const int c = open.front();
      open.pop();
      for (int m : b.neighbours(c))
        if (b.passable(m) && label[m - 1] == 0) {
          label[m - 1] = next;
          open.push(m);
        }
    }
  }
  return label;
}

TEST(BlockGrid, ComponentsAreTheConnectedPassableNodes) {
  int maps = 0, separated = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Random rng(seed);
    const int s = 2 + int(rng.below(6));
    const int w = 5 + int(rng.below(40)), h = 5 + int(rng.below(40));
    OccupancyGrid map(w, h);
    const double density = 0.2 + 0.5 * rng.uniform();
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        if (rng.uniform() < density)
          map.setState(c, r, CellState::Occupied);
    for (Connectivity conn : {Connectivity::Free, Connectivity::Geometric}) {
      const BlockGrid b = makeBlocks(Grid2D<double>(w, h, 0.0), map, s, conn);
      const std::vector<int> expected = searchedComponents(b);
      std::vector<int> got(b.nodeCount());
      for (int id = 1; id <= b.nodeCount(); ++id)
        got[id - 1] = b.component(id);
      ASSERT_EQ(got, expected) << "seed " << seed;
      ++maps;
      separated += *std::max_element(got.begin(), got.end()) > 1;
    }
  }
  EXPECT_GT(separated, maps / 4);  // the maps do fall apart into several components
}

TEST(BlockGrid, WithValuesKeepsTheGraphAndRecomputesTheMeans) {
  OccupancyGrid map(30, 10);
  for (int r = 0; r < 10; ++r)
    map.setState(14, r, CellState::Occupied);
  const BlockGrid a = makeBlocks(Grid2D<double>(30, 10, 0.0), map, 10, Connectivity::Free);
  const Grid2D<double> f = rampField(30, 10);
  const BlockGrid b = a.withValues(f);
  const BlockGrid direct = makeBlocks(f, map, 10, Connectivity::Free);
  EXPECT_EQ(b.values(), direct.values());
  for (int id = 1; id <= direct.nodeCount(); ++id)
    EXPECT_EQ(b.neighbours(id), direct.neighbours(id));
  EXPECT_THROW(a.withValues(Grid2D<double>(29, 10, 0.0)), InputError);
}

}  // namespace
}  // namespace bd
