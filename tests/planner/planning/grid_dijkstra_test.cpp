// SPDX-License-Identifier: MIT
#include "planner/planning/grid_dijkstra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "planner/planning/line_of_sight.h"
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
