// SPDX-License-Identifier: MIT
// The progress observer on the StopCondition (issue #13): the Bulldozer pipeline reports each
// phase once, in order, and a plan cancelled from the observer stops with no path.
#include <gtest/gtest.h>

#include <memory>

#include "planner/bulldozer/bulldozer_planner.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

TEST(PlanProgress, EveryPhaseOnceInTheTimingsOrder) {  // #13
  const auto s = test::makeScenario(test::MapFamily::Clutter, 0);
  BulldozerPlanner p;
  std::vector<PlanProgress> seen;
  StopCondition stop;
  stop.setProgressObserver([&](const PlanProgress& progress) { seen.push_back(progress); });
  const Result r = p.solve({std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, {}}, stop);
  ASSERT_EQ(r.status, PlanStatus::Success) << r.message;
  ASSERT_EQ(seen.size(), r.timings.size());
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].done, static_cast<int>(k) + 1);
    EXPECT_EQ(seen[k].total, static_cast<int>(r.timings.size()));
    EXPECT_EQ(seen[k].phase, r.timings[k].phase);
  }
}

TEST(PlanProgress, CancelledAfterAPhaseLeavesNoPath) {  // #13
  const auto s = test::makeScenario(test::MapFamily::Clutter, 0);
  BulldozerPlanner p;
  std::vector<std::string> seen;
  StopCondition stop;
  stop.setProgressObserver([&](const PlanProgress& progress) {
    seen.push_back(progress.phase);
    if (progress.phase == "blocks")
      stop.cancel();
  });
  const Result r = p.solve({std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, {}}, stop);
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(seen, (std::vector<std::string>{"inflate", "field", "blocks"}));
}

}  // namespace
}  // namespace bd
