// SPDX-License-Identifier: MIT
// The taut-path stage's geometry (planner/paths/taut_path.h, issue #25): pulled, a path is as short
// as the exact any-angle optimum of its homotopy class (the oracle shares no code with it), free by
// dense sampling, and the clearance it was given is kept.
#include <gtest/gtest.h>

#include "planner/paths/taut_path.h"
#include "planner/paths/clearance.h"
#include "planner/paths/clearance_cost.h"
#include "tests/support/any_angle_oracle.h"
#include "tests/support/path_checks.h"

namespace bd {
namespace {

void block(OccupancyGrid& map, int c0, int r0, int c1, int r1) {  // inclusive
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      map.setState(c, r, CellState::Occupied);
}

// turtlebot3's case: past a pillar, the path goes to a point beyond the goal and comes back.
TEST(TautPath, APathBentRoundAPointBeyondThePillarBecomesTheOptimum) {
  OccupancyGrid map(60, 40, 0.05);
  block(map, 25, 15, 34, 25);  // the pillar, [25, 35] x [15, 26]: as far round over as under
  const Point2 s{10.5, 20.5}, g{45.5, 20.5};
  Path path{s, {30.5, 8.5}, {52.5, 10.5}, g};  // over the pillar, past the goal, back
  ASSERT_FALSE(test::findCollision(map, path).has_value());
  const TautStats stats = pullTaut(map, path);
  EXPECT_FALSE(test::findCollision(map, path).has_value()) << *test::findCollision(map, path);
  // Over the pillar the optimum touches its corners (25, 15) and (35, 15).
  const double over = distance(s, {25, 15}) + 10.0 + distance({35, 15}, g);
  EXPECT_NEAR(pathLength(path), over, 1e-3);
  const auto optimum = test::anyAngleOptimumLength(map, s, g);
  ASSERT_TRUE(optimum.has_value());
  EXPECT_NEAR(pathLength(path), *optimum, 1e-3);  // symmetric: over is as short as under
  EXPECT_GT(stats.moves, 0);
  EXPECT_NEAR(stats.lengthBefore - stats.lengthAfter,
              pathLength({s, {30.5, 8.5}, {52.5, 10.5}, g}) - pathLength(path), 1e-12);
}

// The homotopy class is the path's own: pulled tight round the far side of a long wall, the path
// stays there, as long as the far side's optimum (not the shorter way round the near end).
TEST(TautPath, ThePathStaysOnItsSideOfAnObstacle) {
  OccupancyGrid map(80, 60, 0.05);
  block(map, 40, 10, 41, 54);  // a wall, short way round its top end (row 9), long way round row 55
  const Point2 s{20.5, 30.5}, g{60.5, 30.5};
  Path path{s, {20.5, 57.5}, {60.5, 57.5}, g};  // round the bottom end
  pullTaut(map, path);
  EXPECT_FALSE(test::findCollision(map, path).has_value());
  const double bottom = distance(s, {40, 55}) + 2.0 + distance({42, 55}, g);
  EXPECT_NEAR(pathLength(path), bottom, 1e-3);
  const auto optimum = test::anyAngleOptimumLength(map, s, g);
  ASSERT_TRUE(optimum.has_value());
  EXPECT_GT(pathLength(path), *optimum + 5.0);  // the top end's way is shorter: not taken
}

// Robot radius: the inflated map is the planner's; pulled on it, the path keeps the radius from the
// obstacles' squares of the map as it is (sampled by the test's own distance).
TEST(TautPath, OnTheInflatedMapThePulledPathKeepsTheRadius) {
  OccupancyGrid map(80, 60, 0.05);
  block(map, 30, 20, 45, 59);  // down to the bottom edge: the only way is over it
  const double radiusPx = 3.0;
  const OccupancyGrid inflated = test::inflateBruteForce(map, radiusPx);
  const Point2 s{10.5, 27.5}, g{70.5, 29.5};
  Path path{s, {20.5, 8.5}, {50.5, 5.5}, {75.5, 20.5}, g};
  ASSERT_FALSE(test::findCollision(inflated, path).has_value());
  pullTaut(inflated, path);
  EXPECT_FALSE(test::findCollision(inflated, path).has_value());
  EXPECT_FALSE(test::findClearanceBelow(map, path, radiusPx - 1e-9, 0.05).has_value());
  const auto optimum = test::anyAngleOptimumLength(inflated, s, g);
  ASSERT_TRUE(optimum.has_value());
  EXPECT_NEAR(pathLength(path), *optimum, 1e-3);
}

// The clearance beyond the radius is a cost: where the path had it, it keeps it (the pulled path
// is comfortable), and the path's cost never rises.
TEST(TautPath, WithAClearanceCostThePathKeepsTheClearanceItHad) {
  OccupancyGrid map(80, 60, 0.05);
  block(map, 30, 20, 45, 35);
  const ClearanceField field(map);
  const double wantPx = 4.0;
  const ClearanceCost cost(field, wantPx);
  const Point2 s{10.5, 27.5}, g{70.5, 29.5};
  Path path{s, {20.5, 8.5}, {50.5, 5.5}, {75.5, 20.5}, g};
  ASSERT_TRUE(cost.comfortable(path[0], path[1]));
  const double before = cost.path(path);
  pullTaut(map, path, nullptr, StopCondition::never(), &cost);
  EXPECT_LE(cost.path(path), before + 1e-9);
  EXPECT_FALSE(test::findClearanceBelow(map, path, wantPx - 1e-9, 0.05).has_value());
  EXPECT_LT(pathLength(path), pathLength({s, {20.5, 8.5}, {50.5, 5.5}, {75.5, 20.5}, g}) - 5.0);
}

TEST(TautPath, SegmentKindsStayInStepAndADetourStaysADetour) {
  OccupancyGrid map(60, 40, 0.05);
  block(map, 25, 15, 34, 25);
  Path path{{10.5, 20.5}, {30.5, 8.5}, {52.5, 10.5}, {45.5, 20.5}};
  std::vector<SegmentKind> kinds{SegmentKind::Straight, SegmentKind::Detour, SegmentKind::Straight};
  pullTaut(map, path, &kinds);
  ASSERT_EQ(kinds.size() + 1, path.size());
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), SegmentKind::Detour), kinds.end());
}

TEST(TautPath, AStraightPathAndTheEndpointsStayAsTheyAre) {
  OccupancyGrid map(20, 20, 0.05);
  Path path{{1.5, 1.5}, {18.5, 17.5}};
  EXPECT_EQ(pullTaut(map, path).moves, 0);
  EXPECT_EQ(path, (Path{{1.5, 1.5}, {18.5, 17.5}}));
  Path bent{{1.5, 1.5}, {1.5, 17.5}, {18.5, 17.5}};
  pullTaut(map, bent);
  EXPECT_EQ(bent, (Path{{1.5, 1.5}, {18.5, 17.5}}));
}

}  // namespace
}  // namespace bd
