// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_stepper.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QToolButton>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/widgets/fieldview/fieldview_fixture.h"

namespace bd {
namespace {

// #26: a lesson starts before the fill; End shows the result.
TEST(FillStepper, StartsAtStepZeroBeforeTheFill) {
  const FillScene scene = testing::uScene();
  FillStepper stepper;
  QSignalSpy spy(&stepper, &FillStepper::stepChanged);
  stepper.setTrace(scene.blockValues, scene.fill);
  EXPECT_EQ(stepper.stepCount(), 12);
  EXPECT_EQ(stepper.step(), 0);
  EXPECT_EQ(stepper.values(), scene.blockValues);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.takeFirst().at(0).toInt(), 0);
  stepper.last();
  EXPECT_EQ(stepper.values(), scene.fill.values);
}

TEST(FillStepper, ForwardAndBackRestoreTheInitialValues) {
  const FillScene scene = testing::uScene();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill);
  stepper.first();
  EXPECT_EQ(stepper.values(), scene.blockValues);
  QSignalSpy spy(&stepper, &FillStepper::stepChanged);
  for (int i = 0; i < 5; ++i)
    stepper.forward();
  EXPECT_EQ(stepper.values(), testing::replay(scene.blockValues, scene.fill.trace, 5));
  for (int i = 0; i < 5; ++i)
    stepper.back();
  EXPECT_EQ(stepper.values(), scene.blockValues);
  ASSERT_EQ(spy.count(), 10);
  EXPECT_EQ(spy.at(4).at(0).toInt(), 5);
  EXPECT_EQ(spy.at(9).at(0).toInt(), 0);
  stepper.back();  // already at 0: no signal
  EXPECT_EQ(spy.count(), 10);
}

TEST(FillStepper, TextNamesTheBlockAndItsValues) {
  const FillScene scene = testing::uScene();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill);
  stepper.setStep(3);
  const FillEvent& e = scene.fill.trace[2];
  EXPECT_EQ(stepper.text(), QStringLiteral("Step 3 of 12: block %1 raised %2 -> %3")
                                .arg(e.block)
                                .arg(e.before, 0, 'f', 1)
                                .arg(e.after, 0, 'f', 1));
}

TEST(FillStepper, SliderAndButtonsFollowTheStep) {
  const FillScene scene = testing::uScene();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill);
  auto* slider = stepper.findChild<QSlider*>();
  ASSERT_NE(slider, nullptr);
  EXPECT_EQ(slider->maximum(), 12);
  EXPECT_EQ(slider->value(), 0);
  slider->setValue(4);  // dragging the slider steps the trace
  EXPECT_EQ(stepper.step(), 4);
  EXPECT_EQ(stepper.values(), testing::replay(scene.blockValues, scene.fill.trace, 4));
  stepper.first();
  EXPECT_EQ(slider->value(), 0);
  const QList<QToolButton*> buttons = stepper.findChildren<QToolButton*>();
  ASSERT_EQ(buttons.size(), 7);           // first, back, play, forward, last, the phases' two
  EXPECT_FALSE(buttons[0]->isEnabled());  // first
  EXPECT_FALSE(buttons[1]->isEnabled());  // back
  EXPECT_TRUE(buttons[3]->isEnabled());   // forward
  buttons[3]->click();
  EXPECT_EQ(stepper.step(), 1);
  buttons[4]->click();  // last
  EXPECT_EQ(stepper.step(), 12);
  EXPECT_FALSE(buttons[3]->isEnabled());
}

TEST(FillStepper, PlayWalksToTheEndAndStops) {
  const FillScene scene = testing::uScene();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill);
  stepper.setSpeed(200);
  stepper.last();
  stepper.play();  // at the end: starts again from step 0
  EXPECT_TRUE(stepper.isPlaying());
  EXPECT_EQ(stepper.step(), 0);
  QSignalSpy spy(&stepper, &FillStepper::stepChanged);
  while (stepper.step() < stepper.stepCount() && spy.wait(5000)) {
  }
  EXPECT_EQ(stepper.step(), 12);
  EXPECT_EQ(spy.count(), 12);  // every step visited, one at a time
  for (int i = 0; i < spy.count(); ++i)
    EXPECT_EQ(spy.at(i).at(0).toInt(), i + 1);
  EXPECT_FALSE(stepper.isPlaying());  // paused on the last step
}

// A step that raises a further part of a block cut by a wall names the block and the part: node 4
// is block 2's right half on this map, a number the block figure does not show.
TEST(FillStepper, ARaisedPartIsNamedByItsBlock) {
  OccupancyGrid map(30, 10);
  for (int r = 0; r < 10; ++r)
    map.setState(14, r, CellState::Occupied);
  const BlockGrid grid = makeBlocks(Grid2D<double>(30, 10, 1.0), map, 10, Connectivity::Free);
  ASSERT_EQ(grid.blockOf(4), 2);
  FillResult fill;
  fill.values = grid.values();
  FillEvent e;
  e.k = 1;
  e.block = 4;
  e.before = 1.0;
  e.after = 5.0;
  fill.trace = {e};
  fill.values[3] = 5.0;
  FillStepper stepper;
  stepper.setTrace(grid.values(), fill, blockLayoutOf(grid, 30, 10, 1));
  stepper.last();
  QStringList labels;
  for (const QLabel* label : stepper.findChildren<QLabel*>())
    labels << label->text();
  EXPECT_TRUE(
      labels.contains(QStringLiteral("Step 1 of 1: block 2 (its part node 4) raised 1.0 -> 5.0")))
      << labels.join(QStringLiteral(" | ")).toStdString();
  EXPECT_EQ(describeStep(&e, 1, 1), QStringLiteral("Step 1 of 1: block 4 raised 1.0 -> 5.0"));
}

// The literal paper ramp planned for real on maps/narrow_gap: the last step says where the rule
// cycles, with the block and iterations the planner recorded; earlier steps do not.
TEST(FillStepper, TheLiteralRampsLastStepExplainsTheCycle) {
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/narrow_gap.yaml");
  BulldozerPlanner planner;
  const Result r = planner.solve({std::make_shared<const OccupancyGrid>(m.grid), *m.start,
                                  *m.goal, {{"fill", "literal"}}},
                                 StopCondition::never());
  ASSERT_TRUE(r.artifacts);
  const FillScene scene = fillSceneOf(*r.artifacts, *m.goal, *m.start);
  ASSERT_TRUE(scene.fill.cycle.has_value());
  const FillCycle& c = *scene.fill.cycle;
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill, scene.blocks);
  EXPECT_EQ(stepper.stepCount(), c.iteration - 1);
  stepper.last();
  const QString expected = QStringLiteral("The literal ramp cycles at iteration %1: block %2, raised "
                                          "at iteration %3 to %4")
                               .arg(c.iteration)
                               .arg(scene.blocks.blockOf(c.block))
                               .arg(c.raisedAt)
                               .arg(c.value, 0, 'f', 1);
  EXPECT_TRUE(stepper.text().contains(expected)) << stepper.text().toStdString();
  stepper.back();
  EXPECT_FALSE(stepper.text().contains(QStringLiteral("cycles"))) << stepper.text().toStdString();
}

}  // namespace
}  // namespace bd
