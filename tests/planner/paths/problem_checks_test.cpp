// SPDX-License-Identifier: MIT
#include "planner/paths/problem_checks.h"

#include <gtest/gtest.h>

#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

TEST(ProblemChecks, StartAndGoalOutsideOrBlocked) {
  OccupancyGrid g(10, 10);
  g.setState(5, 5, CellState::Occupied);
  EXPECT_FALSE(checkEndpoints(g, {1.5, 1.5}, {8.5, 8.5}).has_value());
  auto f = checkEndpoints(g, {-1, 1.5}, {8.5, 8.5});
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, PlanStatus::StartInvalid);
  EXPECT_NE(f->message.find("outside the 10x10 map"), std::string::npos) << f->message;
  f = checkEndpoints(g, {1.5, 1.5}, {5.2, 5.7});
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, PlanStatus::GoalInvalid);
  EXPECT_NE(f->message.find("in an obstacle"), std::string::npos) << f->message;
  f = checkEndpoints(g, {1.5, 1.5}, {10.0, 3.0});  // x == width is outside
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, PlanStatus::GoalInvalid);
}

TEST(ProblemChecks, InflationMessage) {
  OccupancyGrid g(20, 20, 0.1);
  g.setState(10, 10, CellState::Occupied);
  const OccupancyGrid inflated = inflateForPlanning(g, 0.25);  // 2.5 px
  auto f = checkEndpoints(inflated, {12.5, 10.5}, {1.5, 1.5}, &g);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, PlanStatus::StartInvalid);
  EXPECT_NE(f->message.find("robot radius"), std::string::npos) << f->message;
}

TEST(ProblemChecks, InflationIsADiscAroundTheSquaresAndMatchesBruteForce) {
  OccupancyGrid g(21, 21, 0.1);
  g.setState(10, 10, CellState::Occupied);
  const OccupancyGrid inflated = inflateForPlanning(g, 0.3);  // 3 px between the squares
  EXPECT_FALSE(inflated.isFree(13, 10));                      // squares 2 apart
  EXPECT_TRUE(inflated.isFree(14, 10));                       // 3
  EXPECT_FALSE(inflated.isFree(13, 13));  // the corner squares sqrt(8) < 3 apart
  EXPECT_TRUE(inflated.isFree(14, 11));   // 3
  EXPECT_TRUE(inflated.isFree(12, 14));   // sqrt(10) > 3
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    auto sc = test::makeScenario(test::MapFamily::Clutter, seed);
    sc.map.setResolution(0.05);
    for (double r : {0.05, 0.1, 0.17})
      EXPECT_EQ(inflateForPlanning(sc.map, r).cells(),
                test::inflateBruteForce(sc.map, r / 0.05).cells())
          << sc.describe() << " r=" << r;
  }
}

TEST(ProblemChecks, ComponentsAgreeWithBreadthFirstSearch) {
  for (int family = 0; family < test::kMapFamilyCount; ++family) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      auto sc = test::makeScenario(static_cast<test::MapFamily>(family), seed);
      FreeComponents comps(sc.map);
      EXPECT_EQ(comps.connected(sc.start, sc.goal), test::reachable(sc.map, sc.start, sc.goal))
          << sc.describe();
      EXPECT_EQ(checkConnected(comps, sc.start, sc.goal).has_value(),
                !test::reachable(sc.map, sc.start, sc.goal));
    }
  }
}

TEST(ProblemChecks, DiagonalTouchDoesNotConnect) {
  OccupancyGrid g(2, 2);
  g.setState(1, 0, CellState::Occupied);
  g.setState(0, 1, CellState::Occupied);
  FreeComponents comps(g);
  EXPECT_EQ(comps.count(), 2);
  EXPECT_FALSE(comps.connected({0.5, 0.5}, {1.5, 1.5}));
}

}  // namespace
}  // namespace bd
