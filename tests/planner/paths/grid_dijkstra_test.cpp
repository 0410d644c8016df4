// SPDX-License-Identifier: MIT
#include "planner/paths/grid_dijkstra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <set>

#include "planner/optimizers/random.h"
#include "planner/paths/clearance.h"
#include "planner/paths/clearance_cost.h"
#include "planner/paths/line_of_sight.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

double cellPathCost(const std::vector<Cell>& cells) {
  double cost = 0;
  for (std::size_t i = 1; i < cells.size(); ++i)
    cost += std::hypot(cells[i].col - cells[i - 1].col, cells[i].row - cells[i - 1].row);
  return cost;
}

TEST(GridDijkstra, StraightAndDiagonalCosts) {
  OccupancyGrid g(10, 10);
  GridDijkstra d;
  auto s = d.shortestPath(g, Cell{0, 0}, Cell{9, 0}, CellWindow::whole(g));
  ASSERT_EQ(s.outcome, GridDijkstra::Outcome::Found);
  EXPECT_DOUBLE_EQ(s.cost, 9.0);
  s = d.shortestPath(g, Cell{0, 0}, Cell{9, 9}, CellWindow::whole(g));
  EXPECT_NEAR(s.cost, 9 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(s.cells.front(), (Cell{0, 0}));
  EXPECT_EQ(s.cells.back(), (Cell{9, 9}));
}

TEST(GridDijkstra, NeverCutsACorner) {
  OccupancyGrid g(2, 2);
  g.setState(1, 0, CellState::Occupied);
  GridDijkstra d;
  auto s = d.shortestPath(g, Cell{0, 0}, Cell{1, 1}, CellWindow::whole(g));
  ASSERT_EQ(s.outcome, GridDijkstra::Outcome::Found);
  EXPECT_DOUBLE_EQ(s.cost, 2.0);  // around via (0, 1), not the diagonal
  g.setState(0, 1, CellState::Occupied);
  EXPECT_EQ(d.shortestPath(g, Cell{0, 0}, Cell{1, 1}, CellWindow::whole(g)).outcome,
            GridDijkstra::Outcome::NotFound);
}

TEST(GridDijkstra, WindowRestrictsTheSearch) {
  OccupancyGrid g(20, 20);
  for (int r = 0; r < 15; ++r)
    g.setState(10, r, CellState::Occupied);  // wall with a gap below
  GridDijkstra d;
  EXPECT_EQ(d.shortestPath(g, Cell{5, 5}, Cell{15, 5}, CellWindow{0, 0, 20, 12}).outcome,
            GridDijkstra::Outcome::NotFound);
  auto s = d.shortestPath(g, Cell{5, 5}, Cell{15, 5}, CellWindow{0, 0, 20, 20});
  ASSERT_EQ(s.outcome, GridDijkstra::Outcome::Found);
  for (Cell c : s.cells)
    EXPECT_TRUE(g.isFree(c));
}

TEST(GridDijkstra, ReusedBuffersGiveTheSameAnswersAsFreshOnes) {
  GridDijkstra reused;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    auto sc = test::makeScenario(test::MapFamily::Clutter, seed);
    GridDijkstra fresh;
    auto a =
        reused.shortestPath(sc.map, cellOf(sc.start), cellOf(sc.goal), CellWindow::whole(sc.map));
    auto b =
        fresh.shortestPath(sc.map, cellOf(sc.start), cellOf(sc.goal), CellWindow::whole(sc.map));
    ASSERT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.outcome == GridDijkstra::Outcome::Found, test::reachable(sc.map, sc.start, sc.goal))
        << sc.describe();
    if (a.outcome == GridDijkstra::Outcome::Found) {
      EXPECT_NEAR(a.cost, cellPathCost(a.cells), 1e-9);
    }
  }
}

TEST(GridDijkstra, GuidedSearchFindsThePlainDijkstraCostWithFewerExpansions) {
  GridDijkstra d;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    auto sc =
        test::makeScenario(seed % 2 ? test::MapFamily::Maze : test::MapFamily::UTrapInside, seed);
    const auto plain =
        d.shortestPath(sc.map, cellOf(sc.start), cellOf(sc.goal), CellWindow::whole(sc.map),
                       StopCondition::never(), GridDijkstra::Guide::None);
    const auto guided =
        d.shortestPath(sc.map, cellOf(sc.start), cellOf(sc.goal), CellWindow::whole(sc.map),
                       StopCondition::never(), GridDijkstra::Guide::Octile);
    ASSERT_EQ(plain.outcome, GridDijkstra::Outcome::Found) << sc.describe();
    ASSERT_EQ(guided.outcome, GridDijkstra::Outcome::Found);
    EXPECT_NEAR(plain.cost, guided.cost, 1e-9) << sc.describe();
    EXPECT_NEAR(guided.cost, cellPathCost(guided.cells), 1e-9);
    EXPECT_LE(guided.expanded, plain.expanded);
  }
}

// The test's own cheapest path from s to t that steps outside `window` at least once: a plain
// Dijkstra over (pixel, has left) on the whole map, with the search's step rule and costs.
double cheapestLeavingPath(const OccupancyGrid& map, const Grid2D<float>& weights, Cell s, Cell t,
                           const CellWindow& window) {
  const int w = map.width(), h = map.height();
  std::vector<double> dist(std::size_t(2) * w * h, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto state = [&](int c, int r, int left) { return (left * h + r) * w + c; };
  dist[state(s.col, s.row, 0)] = 0;
  open.push({0.0, state(s.col, s.row, 0)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i])
      continue;
    const int c = i % w, r = (i / w) % h, left = i / (w * h);
    if (left && c == t.col && r == t.row)
      return d;
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr) {
        const int nc = c + dc, nr = r + dr;
        if ((dc == 0 && dr == 0) || !map.isFree(nc, nr))
          continue;
        if (dc != 0 && dr != 0 && (!map.isFree(nc, r) || !map.isFree(c, nr)))
          continue;
        const double step = (dc != 0 && dr != 0) ? std::sqrt(2.0) : 1.0;
        const double nd = d + step * 0.5 * (weights(c, r) + weights(nc, nr));
        const int j = state(nc, nr, left || !window.contains({nc, nr}) ? 1 : 0);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.push({nd, j});
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

// Search::leaveBound is a lower bound on every path that leaves the window (checked against the
// test's own search), and when the cost found is below it, the whole map's search finds the same
// cells at the same cost. On random maps with and without the guide, three kinds of weights (none,
// expensive patches, the planner's clearance penalty), long searches in their bounding box and
// short ones near walls in tight windows, as the detours between two key points are.
TEST(GridDijkstra, TheBoundOnLeavingHoldsAndAPathBelowItIsTheWholeMapsPath) {
  GridDijkstra d;
  int belowBound = 0, searched = 0;
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    const auto sc = test::makeScenario(static_cast<test::MapFamily>(seed % test::kMapFamilyCount),
                                       seed);
    const OccupancyGrid& map = sc.map;
    Random rng(seed);
    Grid2D<float> weights(map.width(), map.height(), 1.0f);
    const ClearanceField field(map);
    const ClearanceCost clearance(field, 2.0 + double(rng.below(5)));
    if (seed % 3 == 1)
      weights = clearance.weights();
    if (seed % 3 == 2)  // a few expensive patches
      for (int patch = 0; patch < 6; ++patch) {
        const int cx = int(rng.below(std::uint64_t(map.width())));
        const int cy = int(rng.below(std::uint64_t(map.height())));
        const float wgt = 1.0f + float(rng.below(400));
        for (int y = std::max(0, cy - 6); y < std::min(map.height(), cy + 6); ++y)
          for (int x = std::max(0, cx - 6); x < std::min(map.width(), cx + 6); ++x)
            weights(x, y) = wgt;
      }
    Cell s = cellOf(sc.start), t = cellOf(sc.goal);
    if (seed % 2) {  // short: t a free pixel near s
      for (int tries = 0; tries < 50; ++tries) {
        const Cell c{s.col - 8 + int(rng.below(17)), s.row - 8 + int(rng.below(17))};
        if (map.isFree(c) && !(c == s)) {
          t = c;
          break;
        }
      }
    }
    const int m = int(rng.below(seed % 2 ? 4 : 12));
    const CellWindow window{std::min(s.col, t.col) - m, std::min(s.row, t.row) - m,
                            std::max(s.col, t.col) + 1 + m, std::max(s.row, t.row) + 1 + m};
    for (auto guide : {GridDijkstra::Guide::Octile, GridDijkstra::Guide::None}) {
      const auto inWindow = d.shortestPath(map, s, t, window, StopCondition::never(), guide,
                                           &weights);
      if (inWindow.outcome != GridDijkstra::Outcome::Found)
        continue;
      ++searched;
      const double leaving = cheapestLeavingPath(map, weights, s, t, window);
      EXPECT_LE(inWindow.leaveBound, leaving + 1e-9) << sc.describe();
      if (inWindow.cost < inWindow.leaveBound - 1e-9) {
        ++belowBound;
        const auto whole = d.shortestPath(map, s, t, CellWindow::whole(map),
                                          StopCondition::never(), guide, &weights);
        EXPECT_EQ(whole.cost, inWindow.cost) << sc.describe();
        EXPECT_EQ(whole.cells, inWindow.cells) << sc.describe();
      }
    }
  }
  std::printf("%d searches found a path in their window, %d below the bound\n", searched,
              belowBound);
  EXPECT_GT(searched, 100);
  EXPECT_GT(belowBound, searched / 4);  // the bound does say "the whole map's" often
}

TEST(GridDijkstra, PointPathIsCollisionFreeAndExact) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    auto sc = test::makeScenario(test::MapFamily::Maze, seed);
    GridDijkstra d;
    auto s = d.shortestPath(sc.map, sc.start, sc.goal, CellWindow::whole(sc.map));
    ASSERT_EQ(s.outcome, GridDijkstra::Outcome::Found) << sc.describe();
    EXPECT_EQ(s.path.front(), sc.start);
    EXPECT_EQ(s.path.back(), sc.goal);
    EXPECT_FALSE(test::findCollision(sc.map, s.path).has_value()) << sc.describe();
    EXPECT_TRUE(pathFree(sc.map, s.path));
  }
}

TEST(GridDijkstra, StopConditionStopsTheSearch) {
  OccupancyGrid g(300, 300);
  StopCondition stop;
  stop.cancel();
  GridDijkstra d;
  EXPECT_EQ(d.shortestPath(g, Cell{0, 0}, Cell{299, 299}, CellWindow::whole(g), stop).outcome,
            GridDijkstra::Outcome::Stopped);
}

// The recorder sees the pixels as they are expanded (the teaching view of a detour); recording
// changes nothing of the search.
TEST(GridDijkstra, RecorderListsTheExpandedPixelsInOrderUpToItsLimit) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    auto sc = test::makeScenario(test::MapFamily::Maze, seed);
    const Cell a = cellOf(sc.start), b = cellOf(sc.goal);
    GridDijkstra d;
    const auto plain = d.shortestPath(sc.map, a, b, CellWindow::whole(sc.map));
    std::vector<Cell> cells;
    const GridDijkstra::ExpansionRecorder all{&cells, 1000000};
    const auto recorded =
        d.shortestPath(sc.map, a, b, CellWindow::whole(sc.map), StopCondition::never(),
                       GridDijkstra::Guide::Octile, nullptr, &all);
    ASSERT_EQ(recorded.outcome, GridDijkstra::Outcome::Found) << sc.describe();
    EXPECT_EQ(recorded.cells, plain.cells);
    EXPECT_EQ(recorded.expanded, plain.expanded);
    ASSERT_EQ(cells.size(), recorded.expanded);
    EXPECT_EQ(cells.front(), a);
    EXPECT_EQ(cells.back(), b);
    std::set<std::pair<int, int>> seen;
    for (Cell c : cells) {
      EXPECT_TRUE(sc.map.isFree(c));
      EXPECT_TRUE(seen.insert({c.col, c.row}).second) << "expanded twice";
    }
    for (Cell c : recorded.cells)  // the path's pixels were all expanded
      EXPECT_TRUE(seen.count({c.col, c.row}));
    std::vector<Cell> few;
    const GridDijkstra::ExpansionRecorder capped{&few, 7};
    d.shortestPath(sc.map, a, b, CellWindow::whole(sc.map), StopCondition::never(),
                   GridDijkstra::Guide::Octile, nullptr, &capped);
    EXPECT_EQ(few, std::vector<Cell>(cells.begin(), cells.begin() + 7));
  }
}

}  // namespace
}  // namespace bd
