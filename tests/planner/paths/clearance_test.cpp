// SPDX-License-Identifier: MIT
// Issue #11: the robot's radius and the clearance, checked independently of the planner (dense
// sampling against the map as it is, the distance to each obstacle square computed by clamping),
// on seeded random maps; the narrowest-passage report on maps with a known gap.
#include "planner/paths/clearance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "planner/paths/path_metrics.h"
#include "tests/support/build_tree.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

TEST(ClearanceField, ExactDistanceToTheSquaresMatchesBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const test::Scenario s = test::makeScenario(test::MapFamily::Clutter, seed);
    const ClearanceField field(s.map);
    for (int k = 0; k < 400; ++k) {
      const Point2 p{u(rng) * s.map.width(), u(rng) * s.map.height()};
      const double expected =
          test::distanceToObstacleSquares(s.map, p, std::max(s.map.width(), s.map.height()));
      if (std::isinf(expected))
        continue;
      ASSERT_NEAR(field.at(p), expected, 1e-9) << s.describe() << " at " << p.x << "," << p.y;
      EXPECT_LE(field.ofPixel(p), expected + 1e-9);  // the pixel's bound is a lower bound
    }
  }
}

// A wall across a 100 x 100 map at 0.05 m/px with one gap of `gap` px from column 47.
OccupancyGrid wallWithGap(int gap) {
  OccupancyGrid map(100, 100, 0.05);
  for (int c = 0; c < 100; ++c)
    for (int r = 48; r < 53; ++r)
      if (c < 47 || c >= 47 + gap)
        map.setState(c, r, CellState::Occupied);
  return map;
}

Result plan(const OccupancyGrid& map, Point2 start, Point2 goal, ParameterSet p) {
  BulldozerPlanner planner;
  return planner.solve({std::make_shared<const OccupancyGrid>(map), start, goal, std::move(p)},
                       StopCondition::never());
}

TEST(NarrowPassage, TooNarrowForTheRobotSaysWhereAndHowWide) {
  for (int gap : {6, 7}) {
    const Result r = plan(wallWithGap(gap), {20.5, 20.5}, {80.5, 80.5}, {{"robot-radius", "0.25"}});
    ASSERT_EQ(r.status, PlanStatus::TooNarrow) << gap << ": " << r.message;
    ASSERT_TRUE(r.narrowest.has_value());
    EXPECT_NEAR(r.narrowest->widthPx, gap, 1e-6) << gap;
    EXPECT_GE(r.narrowest->where.x, 47.0);
    EXPECT_LE(r.narrowest->where.x, 47.0 + gap);
    EXPECT_GE(r.narrowest->where.y, 48.0);
    EXPECT_LE(r.narrowest->where.y, 53.0);
    EXPECT_NE(r.message.find("too narrow"), std::string::npos) << r.message;
  }
  // The same gap lets a robot of radius 2 px through (it needs 2 x 2 + up to 2 px of the grid).
  const Result small = plan(wallWithGap(6), {20.5, 20.5}, {80.5, 80.5}, {{"robot-radius", "0.1"}});
  ASSERT_EQ(small.status, PlanStatus::Success) << small.message;
  EXPECT_FALSE(test::findClearanceBelow(wallWithGap(6), small.path, 2.0 - 1e-9).has_value());
  // A wall without a gap: no path at all, not "too narrow".
  const Result sealed =
      plan(wallWithGap(0), {20.5, 20.5}, {80.5, 80.5}, {{"robot-radius", "0.25"}});
  EXPECT_EQ(sealed.status, PlanStatus::NoPath) << sealed.message;
}

TEST(NarrowPassage, PaperMap3IsTooNarrowForAPioneer) {
  LoadedMap loaded = loadMap(test::sourceDir() + "/maps/map3.yaml");
  ASSERT_TRUE(loaded.start && loaded.goal);
  const Result r = plan(loaded.grid, *loaded.start, *loaded.goal, {{"robot-radius", "0.25"}});
  ASSERT_EQ(r.status, PlanStatus::TooNarrow) << r.message;
  ASSERT_TRUE(r.narrowest.has_value());
  EXPECT_NEAR(r.narrowest->widthPx * loaded.grid.resolution(), 0.30, 1e-6) << r.message;
}

// Issue #11's symptom: with --robot-radius 0.25 the path on office and map2 passed 0.244 m and
// 0.245 m from an obstacle pixel's edge. Now every point keeps 0.25 m.
TEST(RobotRadius, HoldsAgainstThePixelSquaresOnOfficeAndMap2) {
  for (const char* name : {"office.yaml", "map2.yaml"}) {
    LoadedMap loaded = loadMap(test::sourceDir() + "/maps/" + name);
    ASSERT_TRUE(loaded.start && loaded.goal);
    const Result r = plan(loaded.grid, *loaded.start, *loaded.goal, {{"robot-radius", "0.25"}});
    ASSERT_EQ(r.status, PlanStatus::Success) << name << ": " << r.message;
    const double radiusPx = 0.25 / loaded.grid.resolution();
    const auto close = test::findClearanceBelow(loaded.grid, r.path, radiusPx - 1e-9, 0.01);
    EXPECT_FALSE(close.has_value()) << name << ": " << close.value_or("");
    EXPECT_GE(computePathMetrics(loaded.grid, r.path).minClearanceM, 0.25 - 1e-9) << name;
  }
}

struct ClearanceOutcome {
  int comfortable = 0, cramped = 0;
  std::vector<double> ratios;  // length / any-angle reference on the map inflated by R
};

// On random maps, radius 1.5 px and clearance 2 px (R = 3.5 px): every path keeps the radius; where
// start and goal have R and the map inflated by R still joins them, it keeps R all the way and
// its length stays near the reference on that map.
TEST(Clearance, KeptWhereTheMapHasRoomAndTheRadiusAlways) {
  const double radiusPx = 1.5, clearancePx = 2.0, wantPx = radiusPx + clearancePx;
  ClearanceOutcome out;
  BulldozerPlanner planner;
  for (int f = 0; f < test::kMapFamilyCount; ++f) {
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      test::Scenario s = test::makeScenario(static_cast<test::MapFamily>(f), seed);
      s.map.setResolution(0.05);
      const ParameterSet p{{"robot-radius", std::to_string(radiusPx * 0.05)},
                           {"clearance", std::to_string(clearancePx * 0.05)}};
      const Result r =
          planner.solve({std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, p},
                        StopCondition::never());
      if (!r.ok())
        continue;  // success and failure are the property test's business
      const auto close = test::findClearanceBelow(s.map, r.path, radiusPx - 1e-9, 0.05);
      EXPECT_FALSE(close.has_value()) << s.describe() << ": " << close.value_or("");
      const OccupancyGrid comfort = test::inflateBruteForce(s.map, wantPx);
      if (!test::reachable(comfort, s.start, s.goal)) {
        ++out.cramped;
        continue;
      }
      ++out.comfortable;
      const auto lacking = test::findClearanceBelow(s.map, r.path, wantPx - 1e-9, 0.05);
      EXPECT_FALSE(lacking.has_value()) << s.describe() << ": " << lacking.value_or("");
      EXPECT_EQ(r.diagnostics.at("clearance_met"), 1.0) << s.describe();
      const auto reference = test::anyAngleReferenceLength(comfort, s.start, s.goal);
      ASSERT_TRUE(reference.has_value());
      out.ratios.push_back(*reference > 1e-9 ? pathLength(r.path) / *reference : 1.0);
    }
  }
  EXPECT_GE(out.comfortable, 100);
  ASSERT_FALSE(out.ratios.empty());
  std::sort(out.ratios.begin(), out.ratios.end());
  std::printf(
      "[clearance] %d maps with room, %d without; length / any-angle reference with the "
      "clearance: median %.4f, 90%% %.4f, worst %.4f\n",
      out.comfortable, out.cramped, out.ratios[out.ratios.size() / 2],
      out.ratios[out.ratios.size() * 9 / 10], out.ratios.back());
  // Measured on this build: 107 maps with room, median 1.0142, 90% 1.0329, worst 1.0993. The
  // bounds sit just above, so a planner that gives up a few per cent of length fails.
  EXPECT_LE(out.ratios[out.ratios.size() / 2], 1.025);
  EXPECT_LE(out.ratios[out.ratios.size() * 9 / 10], 1.05);
  EXPECT_LE(out.ratios.back(), 1.13);
}

// Where the map has less room than wanted, the path takes as much as there is: through a gap of
// 9 px (at most 4.5 px from both sides) with 6 px wanted, it keeps at least 4 px.
TEST(Clearance, AsMuchAsThereIsWhereTheMapHasNoRoom) {
  const OccupancyGrid map = wallWithGap(9);
  const Result r = plan(map, {20.5, 20.5}, {80.5, 80.5}, {{"clearance", "0.3"}});
  ASSERT_EQ(r.status, PlanStatus::Success) << r.message;
  EXPECT_EQ(r.diagnostics.at("clearance_met"), 0.0);
  EXPECT_FALSE(test::findClearanceBelow(map, r.path, 4.0).has_value());
  EXPECT_NEAR(r.diagnostics.at("min_clearance_px"), computePathMetrics(map, r.path).minClearancePx,
              1e-9);
  // Without the clearance the shortcuts pull the path onto the gap's corner.
  const Result plain = plan(map, {20.5, 20.5}, {80.5, 80.5}, {});
  EXPECT_LT(computePathMetrics(map, plain.path).minClearancePx, 1.0);
}

}  // namespace
}  // namespace bd
