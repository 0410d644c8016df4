// SPDX-License-Identifier: MIT
// The field views on a real planner run: the paper's map 4 (the U in front of the goal) at s = 10.
#include <gtest/gtest.h>

#include <utility>

#include "planner/blocks/block_grid.h"
#include "planner/bulldozer/bulldoze.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/widgets/fieldview/independent_descent.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {
namespace {

struct Map4Run {
  LoadedMap map;
  Grid2D<double> field;
  BlockGrid blocks;
  int goalBlock = 0;
  FillResult fill;
};

Map4Run runMap4(Connectivity connectivity) {
  Map4Run run;
  run.map = loadMap(test::sourceDir() + "/maps/map4.yaml");
  const Result r = bulldoze(run.map.grid, *run.map.goal, 10, connectivity, FillOptions{});
  run.field = r.artifacts->field.full();
  run.blocks = r.artifacts->blocks;
  run.goalBlock = r.artifacts->goalBlock;
  run.fill = r.artifacts->fill;
  return run;
}

// The descent and the traps over `values` by the test's own rule (independent_descent.h).
std::vector<int> expectedDescent(const Map4Run& run, Connectivity connectivity,
                                 const std::vector<double>& values) {
  const Point2 start = *run.map.start;
  if (connectivity == Connectivity::Free)
    return testing::partDescent(run.blocks, run.blocks.nodeAt(start), run.goalBlock, values);
  const int cols = (run.map.grid.width() + 9) / 10;
  const int startBlock = static_cast<int>(start.y) / 10 * cols + static_cast<int>(start.x) / 10 + 1;
  return testing::paperDescent(run.map.grid, 10, startBlock, run.goalBlock, values);
}
std::vector<int> expectedTraps(const Map4Run& run, Connectivity connectivity,
                               const std::vector<double>& values) {
  return connectivity == Connectivity::Free
             ? testing::partTraps(run.blocks, run.goalBlock, values)
             : testing::paperTraps(run.map.grid, 10, run.goalBlock, values);
}

FillScene sceneOf(const Map4Run& run) {
  return makeFillScene(run.map.grid, run.field, run.blocks, run.goalBlock, run.fill, *run.map.goal,
                       run.map.start);
}

TEST(FieldViewsOnMap4, StepperWalksThePlannersTrace) {
  const Map4Run run = runMap4(Connectivity::Geometric);
  ASSERT_FALSE(run.fill.trace.empty());
  FillStepper stepper;
  stepper.setTrace(run.blocks.values(), run.fill);
  stepper.last();
  EXPECT_EQ(stepper.values(), run.fill.values);  // the last step is the fill's result
  stepper.first();
  EXPECT_EQ(stepper.values(), run.blocks.values());
  stepper.forward();
  const FillEvent& first = run.fill.trace.front();
  EXPECT_EQ(stepper.text(), QStringLiteral("Step 1 of %1: block %2 raised %3 -> %4")
                                .arg(run.fill.trace.size())
                                .arg(first.block)
                                .arg(first.before, 0, 'f', 1)
                                .arg(first.after, 0, 'f', 1));
  for (int i = 1; i < stepper.stepCount(); ++i)
    stepper.forward();
  for (int i = stepper.stepCount(); i > 0; --i)
    stepper.back();
  EXPECT_EQ(stepper.values(), run.blocks.values());  // exactly, after the whole walk
}

TEST(FieldViewsOnMap4, BlockFigureShowsThePapersTrap) {
  for (Connectivity connectivity : {Connectivity::Geometric, Connectivity::Free}) {
    const Map4Run run = runMap4(connectivity);
    FillExplorer explorer;
    explorer.setScene(sceneOf(run));
    explorer.stepper()->first();
    BlockView* view = explorer.blockView();
    // The widget's minima agree with the test's own, and include the paper's block 55.
    EXPECT_EQ(view->localMinima(), expectedTraps(run, connectivity, run.blocks.values()));
    EXPECT_NE(std::find(view->localMinima().begin(), view->localMinima().end(), 55),
              view->localMinima().end());
    EXPECT_EQ(view->blockLayout().goalBlock, 85);
    explorer.stepper()->forward();
    EXPECT_EQ(view->highlightedBlock(), run.fill.trace.front().block);
    // Plain APF from the start's block: trapped before the fill (the paper's point), at the goal
    // after it.
    // The descents are the test's own walk, not the function the views and the planner share.
    explorer.stepper()->first();
    EXPECT_TRUE(view->descentTrapped()) << view->descentText().toStdString();
    const std::vector<int> before = expectedDescent(run, connectivity, run.blocks.values());
    EXPECT_EQ(view->descent(), before);
    EXPECT_NE(before.back(), 85);
    FieldView2D* field = explorer.fieldView2D();
    field->setStage(FieldStage::BeforeFill);  // the 2-D view's descent follows its stage
    EXPECT_EQ(field->descent(), before);
    explorer.stepper()->last();
    EXPECT_FALSE(view->descentTrapped()) << view->descentText().toStdString();
    const std::vector<int> after = expectedDescent(run, connectivity, run.fill.values);
    EXPECT_EQ(after.back(), 85);
    EXPECT_EQ(view->descent(), after);
    EXPECT_EQ(field->descent(), after);  // stepping shows the block values at the step
    field->setStage(FieldStage::BeforeFill);
    EXPECT_EQ(field->descent(), before);  // the pixel potential's blocks: the unfilled field's
    field->setStage(FieldStage::AfterFill);
    EXPECT_EQ(field->descent(), after);
    EXPECT_EQ(view->localMinima(), expectedTraps(run, connectivity, run.fill.values));
    // After the fill no trap is left among the blocks that can reach the goal.
    for (int id : view->localMinima()) {
      EXPECT_NE(std::find(run.fill.unreachable.begin(), run.fill.unreachable.end(), id),
                run.fill.unreachable.end())
          << "block " << id << " is still a trap";
    }
  }
}

TEST(FieldViewsOnMap4, SceneOfTheBulldozerPlannersArtifacts) {
  const LoadedMap map = loadMap(test::sourceDir() + "/maps/map4.yaml");
  BulldozerPlanner planner;
  Problem problem;
  problem.map = std::make_shared<const OccupancyGrid>(map.grid);
  problem.start = *map.start;
  problem.goal = *map.goal;
  const Result result = planner.solve(problem, StopCondition::never());
  const BulldozerArtifacts* artifacts = result.artifacts.get();
  ASSERT_NE(artifacts, nullptr);
  const FillScene scene = fillSceneOf(*artifacts, *map.goal, *map.start);
  EXPECT_EQ(scene.blocks.goalBlock, artifacts->goalBlock);
  EXPECT_EQ(scene.startBlock(), artifacts->startBlock);
  EXPECT_EQ(scene.obstacles.width(), map.grid.width());
  FillExplorer explorer;
  explorer.setScene(scene);
  explorer.stepper()->last();
  EXPECT_EQ(explorer.blockView()->values(), artifacts->fill.values);
  // The widget's descent over the filled values and the planner's are both the test's own walk
  // over the planner's graph of block parts (the default: free connectivity).
  const std::vector<int> expected = testing::partDescent(
      artifacts->blocks, artifacts->startBlock, artifacts->goalBlock, artifacts->fill.values);
  EXPECT_EQ(expected.back(), artifacts->goalBlock);
  EXPECT_EQ(explorer.blockView()->descent(), expected);
  EXPECT_EQ(artifacts->descent, expected);
  explorer.stepper()->first();
  EXPECT_EQ(explorer.blockView()->values(), artifacts->blocks.values());
}

}  // namespace
}  // namespace bd
