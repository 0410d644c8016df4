// SPDX-License-Identifier: MIT
// The corridor stage's switch can be undone (issue #25): when the descent's chain was longer than
// the shortest by at most kCorridorRetryMargin, the path is built through both corridors and the
// shorter kept, so such a plan is never longer than the same plan with the corridor stage off.
#include <gtest/gtest.h>

#include <memory>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/bulldozer/stages.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

double diagnostic(const Result& r, const char* name, double otherwise = -1.0) {
  const auto it = r.diagnostics.find(name);
  return it == r.diagnostics.end() ? otherwise : it->second;
}

TEST(CorridorStage, ARetriedSwitchIsNeverLongerThanTheDescentsCorridorAndSomeAreUndone) {
  BulldozerPlanner planner;
  int retried = 0, undone = 0, notRetried = 0, skipped = 0;
  for (int f = 0; f < test::kMapFamilyCount; ++f)
    for (int i = 0; i < 30; ++i) {
      test::Scenario s =
          test::makeScenario(static_cast<test::MapFamily>(f), static_cast<std::uint64_t>(i));
      s.map.setResolution(0.05);
      auto map = std::make_shared<const OccupancyGrid>(s.map);
      ParameterSet p;
      p.set("robot-radius", std::to_string(i % 4 == 3 ? 1.5 * 0.05 : 0.0));
      const Result r = planner.solve({map, s.start, s.goal, p}, StopCondition::never());
      if (r.status != PlanStatus::Success || diagnostic(r, "corridor_switched", 0) != 1.0)
        continue;
      const double ratio =
          diagnostic(r, "corridor_descent_px") / diagnostic(r, "corridor_bound_px");
      // Left out when both corridors are one class with the taut path (corridor_homotopy.h): the
      // descent's build is then no shorter either (below).
      const bool leftOut = diagnostic(r, "corridor_retry_skipped", 0) == 1.0;
      skipped += leftOut ? 1 : 0;
      if (!leftOut && diagnostic(r, "corridor_undone") < 0.0) {  // not retried: beyond the margin
        EXPECT_GT(ratio, 1.0 + kCorridorRetryMargin) << s.describe();
        ++notRetried;
        continue;
      }
      ++retried;
      ParameterSet off = p;
      off.set("corridor", "false");
      const Result descent = planner.solve({map, s.start, s.goal, off}, StopCondition::never());
      ASSERT_EQ(descent.status, PlanStatus::Success) << s.describe();
      EXPECT_LE(pathLength(r.path), pathLength(descent.path) + 1e-9) << s.describe();
      if (diagnostic(r, "corridor_undone") == 1.0) {
        ++undone;
        EXPECT_EQ(r.path, descent.path) << s.describe();  // the descent's build, as it stands
        ASSERT_TRUE(r.artifacts);
        EXPECT_TRUE(r.artifacts->corridor.empty()) << s.describe();
      }
    }
  std::printf(
      "[corridor undo] %d switches retried (%d of them left out as one class), %d undone, "
      "%d beyond the margin\n",
      retried, skipped, undone, notRetried);
  EXPECT_GT(retried, 50);
  EXPECT_GT(undone, 2);
  EXPECT_GT(notRetried, 10);
  EXPECT_GT(skipped, 0);
}

// Paper map 4 (the U in front of the goal): the corridor stage switches within the retry margin,
// and both corridors are one class with the taut path, so the descent's is not built again; its
// build (the corridor stage off) is the same length.
TEST(CorridorStage, OnMap4TheRetryIsLeftOutAndThePathIsAsShort) {
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/map4.yaml");
  auto map = std::make_shared<const OccupancyGrid>(m.grid);
  BulldozerPlanner planner;
  const Result r = planner.solve({map, *m.start, *m.goal, {}}, StopCondition::never());
  ASSERT_EQ(r.status, PlanStatus::Success);
  EXPECT_EQ(diagnostic(r, "corridor_switched"), 1.0);
  EXPECT_EQ(diagnostic(r, "corridor_retry_skipped"), 1.0);
  EXPECT_LT(diagnostic(r, "corridor_undone"), 0.0);  // not built
  ParameterSet off;
  off.set("corridor", "false");
  const Result descent = planner.solve({map, *m.start, *m.goal, off}, StopCondition::never());
  ASSERT_EQ(descent.status, PlanStatus::Success);
  EXPECT_NEAR(pathLength(r.path), pathLength(descent.path), 1e-6);
}

// NarrowGap seed 62, flood fill: both corridors take the second gap in the wall, but the path
// built through the descent's blocks detours through the first (shorter: 177.28 px against
// 177.96). The blocks next to the descent's corridor take in the wall between the gaps, so the
// two are not one class and the descent's build is kept.
TEST(CorridorStage, ADetourOutOfTheDescentsCorridorStillUndoesTheSwitch) {
  test::Scenario s = test::makeScenario(test::MapFamily::NarrowGap, 62);
  s.map.setResolution(0.05);
  auto map = std::make_shared<const OccupancyGrid>(s.map);
  ParameterSet p;
  p.set("fill", "flood");
  BulldozerPlanner planner;
  const Result r = planner.solve({map, s.start, s.goal, p}, StopCondition::never());
  ASSERT_EQ(r.status, PlanStatus::Success);
  EXPECT_EQ(diagnostic(r, "corridor_retry_skipped"), 0.0);
  EXPECT_EQ(diagnostic(r, "corridor_undone"), 1.0);
  p.set("corridor", "false");
  const Result descent = planner.solve({map, s.start, s.goal, p}, StopCondition::never());
  EXPECT_LE(pathLength(r.path), pathLength(descent.path) + 1e-9);
}

}  // namespace
}  // namespace bd
