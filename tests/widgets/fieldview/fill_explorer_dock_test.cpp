// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_explorer_dock.h"

#include <gtest/gtest.h>

#include <QTest>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"
#include "widgets/planning/plan_worker.h"

namespace bd {
namespace {

// A real Bulldozer plan of maps/NAME, as the worker hands it to the GUI.
PlanResponse plan(const std::string& name, ParameterSet parameters = {}) {
  const LoadedMap map = loadMap(test::sourceDir() + "/maps/" + name);
  PlanResponse response;
  response.plannerName = "bulldozer";
  response.problem.map = std::make_shared<const OccupancyGrid>(map.grid);
  response.problem.start = *map.start;
  response.problem.goal = *map.goal;
  response.problem.parameters = std::move(parameters);
  BulldozerPlanner planner;
  response.result = planner.solve(response.problem, StopCondition::never());
  return response;
}

PlanResponse planMap4() {
  return plan("map4.yaml");
}

TEST(FillExplorerDock, FollowsTheNewestBulldozerPlanWhileVisible) {
  const PlanResponse plan = planMap4();
  ASSERT_TRUE(plan.result.artifacts);
  FillExplorerDock dock;
  dock.setPlan(plan);  // hidden: nothing is built yet
  QTest::qWait(300);
  EXPECT_EQ(dock.shownArtifacts(), nullptr);
  dock.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return dock.shownArtifacts() != nullptr; }, 5000));
  EXPECT_EQ(dock.shownArtifacts(), plan.result.artifacts.get());
  FillExplorer* explorer = dock.explorer();
  EXPECT_EQ(explorer->stepper()->stepCount(), static_cast<int>(plan.result.artifacts->fill.trace.size()));
  EXPECT_EQ(explorer->stepper()->step(), 0);  // a lesson starts before the fill
  EXPECT_EQ(explorer->blockView()->values(), plan.result.artifacts->blocks.values());
  explorer->stepper()->last();
  EXPECT_EQ(explorer->blockView()->values(), plan.result.artifacts->fill.values);
  EXPECT_EQ(explorer->blockView()->blockLayout().goalBlock, 85);

  PlanResponse other;  // another planner's result keeps the last fill on screen
  other.plannerName = "astar";
  dock.setPlan(other);
  QTest::qWait(300);
  EXPECT_EQ(dock.shownArtifacts(), plan.result.artifacts.get());
}

// The literal ramp cycles on maps/narrow_gap: the dock's stepper, fed as the worker feeds it, ends
// on the sentence that says where.
TEST(FillExplorerDock, TheLiteralRampsCycleReachesTheStepper) {
  const PlanResponse literal = plan("narrow_gap.yaml", {{"fill", "literal"}});
  ASSERT_TRUE(literal.result.artifacts);
  ASSERT_TRUE(literal.result.artifacts->fill.cycle.has_value());
  FillExplorerDock dock;
  dock.show();
  dock.setPlan(literal);
  ASSERT_TRUE(QTest::qWaitFor([&] { return dock.shownArtifacts() != nullptr; }, 5000));
  dock.explorer()->stepper()->last();
  const QString text = dock.explorer()->stepper()->text();
  EXPECT_TRUE(text.contains(QStringLiteral("The literal ramp cycles at iteration %1")
                                .arg(literal.result.artifacts->fill.cycle->iteration)))
      << text.toStdString();
}

}  // namespace
}  // namespace bd
