// SPDX-License-Identifier: MIT
// #26, "cramped": Field 2-D's axes ran from -150 to 250 on a 100 px map; the convergence plot's x
// range changed from one block's search to the next; the panel's minimum size held the dock's
// splitter.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/construction_fixture.h"
#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/block_search_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {
namespace {

TEST(FillDockRoom, Field2DsAxesSpanTheMapWithSquarePixelsInAnyShape) {
  const FillScene scene = testing::uScene();  // 100 x 100 px
  FieldView2D view;
  view.setScene(scene);
  for (const QSize size : {QSize(900, 300), QSize(300, 900), QSize(640, 480)}) {
    view.renderPlot(size);
    const QRectF ranges = view.axisRanges();
    EXPECT_NEAR(ranges.left(), 0.0, 1e-9) << size.width() << "x" << size.height();
    EXPECT_NEAR(ranges.top(), 0.0, 1e-9);
    EXPECT_NEAR(ranges.width(), 100.0, 1e-9);
    EXPECT_NEAR(ranges.height(), 100.0, 1e-9);
    // Square map pixels: 100 px of map across is as long on screen as 100 px down.
    const QPointF o = view.plotPosition(0, 0), x = view.plotPosition(100, 0),
                  y = view.plotPosition(0, 100);
    EXPECT_NEAR(std::abs(x.x() - o.x()), std::abs(y.y() - o.y()), 2.0)
        << size.width() << "x" << size.height();
    EXPECT_GT(std::abs(x.x() - o.x()), 0.6 * std::min(size.width(), size.height()) - 120);
  }
}

TEST(FillDockRoom, TheConvergencePlotKeepsTheRunsRoundsFromBlockToBlock) {
  FillScene scene = testing::uScene();
  scene.construction = testing::handRecord();
  scene.construction->searches[0].history.rounds.pop_back();  // 2 rounds, then 3
  FillExplorer explorer;
  explorer.setScene(scene);
  FillStepper* stepper = explorer.stepper();
  const int firstSearch = stepper->fillStepCount() + 1 + 3;
  stepper->setStep(firstSearch);
  ASSERT_EQ(stepper->constructionStep()->stage, ConstructionStage::Search);
  const auto first = explorer.blockSearchView()->roundRange();
  stepper->setStep(firstSearch + 1);  // its last round
  EXPECT_EQ(explorer.blockSearchView()->roundRange(), first);
  stepper->setStep(firstSearch + 2);  // the next block's search
  ASSERT_EQ(stepper->constructionStep()->item, 1);
  EXPECT_EQ(explorer.blockSearchView()->roundRange(), first);
  EXPECT_DOUBLE_EQ(first.first, -0.5);
  EXPECT_DOUBLE_EQ(first.second, 2.5);  // the run's longest search: 3 rounds
}

TEST(FillDockRoom, ThePanelShrinksSoTheDocksSplitterMoves) {
  FillScene scene = testing::uScene();
  scene.construction = testing::handRecord();
  FillExplorer explorer;
  explorer.setScene(scene);
  for (const QString& tab : FillExplorer::tabNames()) {
    explorer.showTab(tab);
    const QSize least = explorer.minimumSizeHint();
    EXPECT_LE(least.width(), 460) << tab.toStdString();
    EXPECT_LE(least.height(), 360) << tab.toStdString();
  }
}

// #26: the raised blocks in 3-D hid S. The letters float above the surface's highest point, so
// no block in front can cover them (the data is there without OpenGL too).
TEST(FillDockRoom, TheLettersFloatAboveThe3DSurface) {
  FillScene scene = testing::uScene();
  FieldView3D view;
  view.setScene(scene);
  view.setStage(FieldStage::AfterFill);  // the raised blocks, the highest surface
  ASSERT_EQ(view.markerLabels().size(), 2u);
  float highest = -1e30f;
  for (int j = 0; j < view.sampleRows(); ++j)
    for (int i = 0; i < view.sampleCols(); ++i)
      highest = std::max(highest, view.heightAt(i, j));
  for (const QVector3D& label : view.markerLabels())
    EXPECT_GT(label.y(), highest);
  EXPECT_FLOAT_EQ(view.markerLabels()[0].x(), static_cast<float>(scene.start.x));
  EXPECT_FLOAT_EQ(view.markerLabels()[1].z(), static_cast<float>(scene.goal.y));
}

}  // namespace
}  // namespace bd
