// SPDX-License-Identifier: MIT
#include "planner/bulldozer/bulldozer_planner.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "planner/optimizers/random.h"
#include "planner/registry/planner_registry.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

std::shared_ptr<const OccupancyGrid> share(const OccupancyGrid& g) {
  return std::make_shared<const OccupancyGrid>(g);
}

const double* diagnostic(const Result& r, const std::string& name) {
  auto it = r.diagnostics.find(name);
  return it == r.diagnostics.end() ? nullptr : &it->second;
}

TEST(BulldozerPlanner, IsRegisteredFirst) {
  ASSERT_FALSE(plannerNames().empty());
  EXPECT_EQ(plannerNames().front(), "bulldozer");
  auto p = makePlanner("bulldozer");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->name(), "bulldozer");
  const ParameterSpecs specs = p->parameters();
  EXPECT_TRUE(findSpec(specs, "optimizer"));
  EXPECT_EQ(findSpec(specs, "connectivity")->defaultValue, "free");
}

TEST(BulldozerPlanner, EscapesAUTrapFromInside) {
  for (int o = 0; o < 4; ++o) {
    const auto s = test::makeUTrap(200, 200, o, true, 5);
    BulldozerPlanner planner;
    const Result r = planner.solve({share(s.map), s.start, s.goal, {}}, StopCondition::never());
    ASSERT_EQ(r.status, PlanStatus::Success) << r.message;
    EXPECT_EQ(r.path.front(), s.start);
    EXPECT_EQ(r.path.back(), s.goal);
    EXPECT_FALSE(test::findCollision(s.map, r.path).has_value());
    EXPECT_EQ(r.segmentKinds.size() + 1, r.path.size());
    EXPECT_GT(*diagnostic(r, "fill_iterations"), 0.0);  // the trap was filled
    EXPECT_FALSE(r.keyPoints.empty());
    for (Point2 k : r.keyPoints)
      EXPECT_TRUE(s.map.isFree(k));
    ASSERT_TRUE(r.artifacts);
    EXPECT_EQ(r.artifacts->descent.back(), r.artifacts->goalBlock);
  }
}

TEST(BulldozerPlanner, StatusesForBadEndpointsAndDisconnectedGoal) {
  OccupancyGrid g(100, 100);
  for (int r = 0; r < 100; ++r)
    g.setState(50, r, CellState::Occupied);  // a full wall
  auto map = share(g);
  BulldozerPlanner p;
  EXPECT_EQ(p.solve({map, {-3, 5}, {80.5, 50.5}, {}}, StopCondition::never()).status,
            PlanStatus::StartInvalid);
  EXPECT_EQ(p.solve({map, {50.5, 5.5}, {80.5, 50.5}, {}}, StopCondition::never()).status,
            PlanStatus::StartInvalid);
  EXPECT_EQ(p.solve({map, {10.5, 5.5}, {50.2, 50.5}, {}}, StopCondition::never()).status,
            PlanStatus::GoalInvalid);
  EXPECT_EQ(p.solve({map, {10.5, 5.5}, {100.0, 50.5}, {}}, StopCondition::never()).status,
            PlanStatus::GoalInvalid);
  const Result r = p.solve({map, {10.5, 5.5}, {80.5, 50.5}, {}}, StopCondition::never());
  EXPECT_EQ(r.status, PlanStatus::NoPath);
  EXPECT_NE(r.message.find("different free regions"), std::string::npos) << r.message;
  EXPECT_TRUE(r.path.empty());
  // Within the robot radius of the wall.
  const Result near =
      p.solve({map, {48.5, 5.5}, {20.5, 50.5}, {{"robot-radius", "0.1"}}}, StopCondition::never());
  EXPECT_EQ(near.status, PlanStatus::StartInvalid);
  EXPECT_NE(near.message.find("robot radius"), std::string::npos);
}

TEST(BulldozerPlanner, InvalidParametersAreReported) {
  BulldozerPlanner p;
  OccupancyGrid g(50, 50);
  const Result r = p.solve({share(g), {1.5, 1.5}, {40.5, 40.5}, {{"optimizer", "simplex"}}},
                           StopCondition::never());
  EXPECT_EQ(r.status, PlanStatus::InvalidParameters);
  EXPECT_NE(r.message.find("optimizer"), std::string::npos);
}

TEST(BulldozerPlanner, SameSeedSamePathAndANewGoalReusesTheMap) {
  const auto s = test::makeScenario(test::MapFamily::Clutter, 3);
  auto map = share(s.map);
  BulldozerPlanner a, b;
  const Result ra = a.solve({map, s.start, s.goal, {{"seed", "7"}}}, StopCondition::never());
  const Result rb = b.solve({map, s.start, s.goal, {{"seed", "7"}}}, StopCondition::never());
  ASSERT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.path, rb.path);
  EXPECT_EQ(*diagnostic(ra, "map_cached"), 0.0);
  const Result again = a.solve({map, s.start, s.start, {{"seed", "7"}}}, StopCondition::never());
  EXPECT_EQ(*diagnostic(again, "map_cached"), 1.0);
  // A copy of the map is another map: not reused.
  const Result copy = a.solve({share(s.map), s.start, s.goal, {}}, StopCondition::never());
  EXPECT_EQ(*diagnostic(copy, "map_cached"), 0.0);
}

TEST(BulldozerPlanner, DetoursDoNotDependOnTheFirstWindow) {
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const auto s =
        test::makeScenario(seed % 2 ? test::MapFamily::Maze : test::MapFamily::NarrowGap, seed);
    auto map = share(s.map);
    BulldozerPlanner p;
    ParameterSet base{{"shortcuts", "false"}};
    const Result r1 = p.solve({map, s.start, s.goal, base}, StopCondition::never());
    ParameterSet wide = base;
    wide.set("detour-margin", "50");
    const Result r2 = p.solve({map, s.start, s.goal, wide}, StopCondition::never());
    ASSERT_EQ(r1.status, PlanStatus::Success) << s.describe();
    EXPECT_EQ(r1.path, r2.path) << s.describe();
    EXPECT_EQ(r1.segmentKinds, r2.segmentKinds);
  }
}

TEST(BulldozerPlanner, EveryOptimizerAndBothFillsAndConnectivities) {
  const auto s = test::makeUTrap(160, 160, 2, false, 9);
  auto map = share(s.map);
  for (const char* opt : {"gwo", "pso", "ga", "abc", "exact"})
    for (const char* fill : {"paper", "flood"})
      for (const char* conn : {"free", "geometric"}) {
        BulldozerPlanner p;
        const Result r = p.solve(
            {map, s.start, s.goal, {{"optimizer", opt}, {"fill", fill}, {"connectivity", conn}}},
            StopCondition::never());
        ASSERT_EQ(r.status, PlanStatus::Success) << opt << " " << fill << " " << conn;
        EXPECT_FALSE(test::findCollision(s.map, r.path).has_value()) << opt << fill << conn;
      }
}

TEST(BulldozerPlanner, GeometricModeThroughAThinWallIsRepairedByDetours) {
  // The paper's geometric neighbourhood steps through a wall thinner than a block (a known limit of
  // the published method): the straight segment crosses the wall and a Dijkstra detour repairs it.
  OccupancyGrid g(100, 100);
  for (int c = 20; c < 80; ++c)
    g.setState(c, 55, CellState::Occupied);
  for (int r = 35; r < 56; ++r) {
    g.setState(20, r, CellState::Occupied);
    g.setState(79, r, CellState::Occupied);
  }
  auto map = share(g);
  const Point2 start{50.5, 45.5}, goal{50.5, 85.5};
  for (const char* fill : {"paper", "flood"}) {
    BulldozerPlanner p;
    const Result r = p.solve({map, start, goal, {{"connectivity", "geometric"}, {"fill", fill}}},
                             StopCondition::never());
    ASSERT_EQ(r.status, PlanStatus::Success) << fill;
    EXPECT_GT(*diagnostic(r, "detours"), 0.0) << fill;
    EXPECT_FALSE(test::findCollision(g, r.path).has_value()) << fill;
    // In free connectivity the descent itself goes around.
    const Result f = p.solve({map, start, goal, {{"fill", fill}}}, StopCondition::never());
    ASSERT_EQ(f.status, PlanStatus::Success) << fill;
    EXPECT_FALSE(test::findCollision(g, f.path).has_value()) << fill;
  }
}

// The geometric neighbourhood sees through walls: on this map the only blocks below the start's
// block 2 are 3 and 8, a pocket sealed by walls (another free component). The fill (on the block
// graph) has nothing to fill, but the descent may not enter the pocket: it is stuck in block 2.
// Without the fallback that is LocalMinimum, with the trap's location; with it, a grid search
// finishes the path.
TEST(BulldozerPlanner, GeometricDescentStuckAtASealedPocketIsALocalMinimum) {
  const OccupancyGrid map = test::sealedPocketMap();
  const Point2 start{15.5, 5.5}, goal{35.5, 5.5};
  ParameterSet p{{"connectivity", "geometric"}, {"fallback", "false"}};
  BulldozerPlanner planner;
  const Result stuck = planner.solve({share(map), start, goal, p}, StopCondition::never());
  ASSERT_EQ(stuck.status, PlanStatus::LocalMinimum) << stuck.message;
  EXPECT_TRUE(stuck.path.empty());
  ASSERT_TRUE(stuck.trap.has_value());
  EXPECT_GE(stuck.trap->x, 10.0);
  EXPECT_LT(stuck.trap->x, 20.0);
  EXPECT_LT(stuck.trap->y, 10.0);
  EXPECT_NE(stuck.message.find("block 2"), std::string::npos) << stuck.message;

  p.set("fallback", "true");
  const Result rescued = planner.solve({share(map), start, goal, p}, StopCondition::never());
  ASSERT_EQ(rescued.status, PlanStatus::Success) << rescued.message;
  ASSERT_TRUE(diagnostic(rescued, "fallback"));
  EXPECT_EQ(*diagnostic(rescued, "fallback"), 1.0);
  EXPECT_FALSE(test::findCollision(map, rescued.path).has_value());
  EXPECT_EQ(rescued.path.back(), goal);

  // Free connectivity knows the pocket is walled off: no fallback needed.
  const Result free = planner.solve({share(map), start, goal, {}}, StopCondition::never());
  ASSERT_EQ(free.status, PlanStatus::Success) << free.message;
  EXPECT_FALSE(diagnostic(free, "fallback"));
}

// Scattered one-pixel obstacles (a quarter of the map, as Moving AI's random maps): an obstacle
// pixel is only one Gaussian bump high, so it can be the lowest point of a block's field; the
// points chosen inside the blocks must still be free, and every solvable query solved.
TEST(BulldozerPlanner, ScatteredPixelObstaclesNeverHoldAChosenPoint) {
  Random rng(7);  // the product's generator: the same map with every standard library
  OccupancyGrid map(160, 160, 0.05);
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      if (rng.uniform() < 0.25)
        map.setState(c, r, CellState::Occupied);
  const auto shared = share(map);
  BulldozerPlanner planner;
  auto coord = [&rng] { return static_cast<int>(rng.below(160)); };
  int solved = 0;
  for (int q = 0; q < 40; ++q) {
    const Point2 start{coord() + 0.5, coord() + 0.5},
        goal{coord() + 0.5, coord() + 0.5};
    if (!map.isFree(start) || !map.isFree(goal) || !test::reachable(map, start, goal))
      continue;
    const Result r = planner.solve({shared, start, goal, {}}, StopCondition::never());
    ASSERT_EQ(r.status, PlanStatus::Success) << "query " << q << ": " << r.message;
    for (Point2 k : r.keyPoints)
      EXPECT_TRUE(map.isFree(k)) << "query " << q << ": key point " << k.x << "," << k.y;
    EXPECT_FALSE(test::findCollision(map, r.path).has_value()) << "query " << q;
    ++solved;
  }
  EXPECT_GE(solved, 5);
}

TEST(BulldozerPlanner, CancelledAndTimeout) {
  const auto s = test::makeScenario(test::MapFamily::Maze, 1);
  BulldozerPlanner p;
  StopCondition cancel;
  cancel.cancel();
  EXPECT_EQ(p.solve({share(s.map), s.start, s.goal, {}}, cancel).status, PlanStatus::Cancelled);
  const auto expired = StopCondition::withTimeout(std::chrono::duration<double>(0));
  EXPECT_EQ(p.solve({share(s.map), s.start, s.goal, {}}, expired).status, PlanStatus::Timeout);
}

TEST(BulldozerPlanner, ReportsEveryPhase) {
  const auto s = test::makeScenario(test::MapFamily::Clutter, 0);
  BulldozerPlanner p;
  const Result r = p.solve({share(s.map), s.start, s.goal, {}}, StopCondition::never());
  std::vector<std::string> phases;
  for (const auto& t : r.timings)
    phases.push_back(t.phase);
  for (const char* phase :
       {"field", "blocks", "fill", "descent", "corridor", "optimisation", "detours", "shortcuts",
        "taut"})
    EXPECT_NE(std::find(phases.begin(), phases.end(), phase), phases.end()) << phase;
}

}  // namespace
}  // namespace bd
