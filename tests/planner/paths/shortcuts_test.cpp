// SPDX-License-Identifier: MIT
#include "planner/paths/shortcuts.h"

#include <gtest/gtest.h>

#include "planner/bulldozer/construction_record.h"
#include "planner/paths/grid_dijkstra.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

TEST(Shortcuts, StraightensAStaircaseInOpenSpace) {
  OccupancyGrid g(20, 20);
  Path p{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}, {10.5, 10.5}};
  std::vector<SegmentKind> kinds(p.size() - 1, SegmentKind::Detour);
  applyShortcuts(g, p, &kinds);
  EXPECT_EQ(p, (Path{{0.5, 0.5}, {10.5, 10.5}}));
  ASSERT_EQ(kinds.size(), 1u);
  EXPECT_EQ(kinds[0], SegmentKind::Straight);
}

TEST(Shortcuts, KeepsTheCornerAroundAWall) {
  OccupancyGrid g(20, 20);
  for (int r = 0; r < 15; ++r)
    g.setState(10, r, CellState::Occupied);
  Path p{{5.5, 5.5}, {5.5, 16.5}, {15.5, 16.5}, {15.5, 5.5}};
  applyShortcuts(g, p);
  EXPECT_EQ(p.front(), (Point2{5.5, 5.5}));
  EXPECT_EQ(p.back(), (Point2{15.5, 5.5}));
  EXPECT_GE(p.size(), 3u);
  EXPECT_FALSE(test::findCollision(g, p).has_value());
}

TEST(Shortcuts, NeverLengthensAndStaysFree) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    auto sc =
        test::makeScenario(seed % 2 ? test::MapFamily::Maze : test::MapFamily::NarrowGap, seed);
    GridDijkstra d;
    auto s = d.shortestPath(sc.map, sc.start, sc.goal, CellWindow::whole(sc.map));
    if (s.outcome != GridDijkstra::Outcome::Found)
      continue;
    Path p = s.path;
    applyShortcuts(sc.map, p);
    EXPECT_LE(pathLength(p), pathLength(s.path) + 1e-9);
    EXPECT_EQ(p.front(), sc.start);
    EXPECT_EQ(p.back(), sc.goal);
    EXPECT_FALSE(test::findCollision(sc.map, p).has_value()) << sc.describe();
    // Nothing left to drop.
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      Path q = p;
      q.erase(q.begin() + static_cast<std::ptrdiff_t>(i));
      EXPECT_TRUE(test::findCollision(sc.map, q).has_value());
    }
    Path pulled = stringPull(sc.map, s.path);
    EXPECT_FALSE(test::findCollision(sc.map, pulled).has_value()) << sc.describe();
  }
}

// The drops (for teaching) are the waypoints removed, in order, with the neighbours that saw each
// other; applying them to the input gives the output.
TEST(Shortcuts, ReportsEveryDropWithTheNeighboursThatSeeEachOther) {
  OccupancyGrid g(20, 20);
  for (int r = 0; r < 12; ++r)
    g.setState(8, r, CellState::Occupied);  // a wall the path goes round
  const Path input{{2.5, 2.5},  {2.5, 2.5},   {4.5, 8.5},  {6.5, 13.5},
                   {9.5, 14.5}, {12.5, 12.5}, {14.5, 6.5}, {16.5, 2.5}};
  Path p = input;
  std::vector<ShortcutDrop> drops;
  const std::size_t removed =
      applyShortcuts(g, p, nullptr, StopCondition::never(), nullptr, &drops);
  ASSERT_EQ(drops.size(), removed);
  ASSERT_GE(drops.size(), 3u);
  EXPECT_EQ(drops[0].pass, 0);  // the duplicate first
  Path replay = input;
  for (const ShortcutDrop& d : drops) {
    EXPECT_FALSE(test::findCollision(g, {d.from, d.to}).has_value());
    bool erased = false;
    for (std::size_t i = 1; i + 1 < replay.size() && !erased; ++i)
      if (replay[i - 1] == d.from && replay[i] == d.dropped && replay[i + 1] == d.to) {
        replay.erase(replay.begin() + static_cast<std::ptrdiff_t>(i));
        erased = true;
      }
    EXPECT_TRUE(erased) << d.dropped.x << "," << d.dropped.y;
  }
  EXPECT_EQ(replay, p);
}

}  // namespace
}  // namespace bd
