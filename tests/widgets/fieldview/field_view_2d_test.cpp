// SPDX-License-Identifier: MIT
#include "widgets/fieldview/field_view_2d.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <cmath>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/field_palette.h"

namespace bd {
namespace {

int colourDistance(QColor a, QColor b) {
  return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
         std::abs(a.blue() - b.blue());
}

TEST(FieldView2D, ShowsThePixelFieldBeforeAndBlockValuesAfter) {
  const FillScene scene = testing::uScene();
  FieldView2D view;
  view.setScene(scene);
  EXPECT_EQ(view.stage(), FieldStage::BeforeFill);
  EXPECT_DOUBLE_EQ(view.shownValue(12.5, 3.5), scene.field.at(12, 3));
  view.setStage(FieldStage::AfterFill);
  // At the last step, every pixel shows its block's filled value.
  const int block = scene.blocks.blockAt({12.5, 3.5});
  EXPECT_DOUBLE_EQ(view.shownValue(12.5, 3.5), scene.fill.values[block - 1]);
  // At an earlier step, the values of that step.
  const FillEvent& e = scene.fill.trace[0];
  const std::vector<double> step1 = testing::replay(scene.blockValues, scene.fill.trace, 1);
  view.setStepValues(step1, e.block, {});
  const BlockGrid::Rect r = scene.blocks.rect(e.block);
  EXPECT_DOUBLE_EQ(view.shownValue(r.x0 + 0.5, r.y0 + 0.5), e.after);
  EXPECT_TRUE(std::isnan(view.shownValue(-1, 5)));
  EXPECT_TRUE(std::isnan(view.shownValue(5, 100)));
}

TEST(FieldView2D, StageComboFollowsAndDrivesTheStage) {
  FieldView2D view;
  view.setScene(testing::uScene());
  auto boxes = view.findChildren<QComboBox*>();
  ASSERT_EQ(boxes.size(), 2);
  boxes[0]->setCurrentIndex(1);
  EXPECT_EQ(view.stage(), FieldStage::AfterFill);
  view.setStage(FieldStage::BeforeFill);
  EXPECT_EQ(boxes[0]->currentIndex(), 0);
  boxes[1]->setCurrentIndex(2);
  EXPECT_EQ(view.scale(), FieldScale::Logarithmic);
}

TEST(FieldView2D, ClippedScaleKeepsTheRidgesFromWashingOutTheBowl) {
  const FillScene scene = testing::uScene();
  FieldView2D view;
  view.setScene(scene);
  view.setScale(FieldScale::Linear);
  const ValueRange linear = view.colourRange();
  view.setScale(FieldScale::Clipped);
  const ValueRange clipped = view.colourRange();
  EXPECT_LE(clipped.upper, linear.upper);
  view.setScale(FieldScale::Logarithmic);
  EXPECT_GT(view.colourRange().lower, 0.0);
}

TEST(FieldView2D, DrawsObstaclesGoalAndTheBowl) {
  const FillScene scene = testing::uScene();
  FieldView2D view;
  view.setScene(scene);
  view.setBlockGridVisible(false);
  const QImage image = view.renderPlot(QSize(700, 600));
  ASSERT_FALSE(image.isNull());
  if (qEnvironmentVariableIsSet("FIELDVIEW_DUMP"))
    image.save("/tmp/fv_2d_test.png");
  auto at = [&](double x, double y) {
    const QPointF p = view.plotPosition(x, y);
    return image.pixelColor(p.toPoint());
  };
  EXPECT_LT(colourDistance(at(31.5, 50.5), palette::obstacle()), 30);  // the U's left arm
  EXPECT_LT(colourDistance(at(50.5, 68.5), palette::obstacle()), 30);  // its bottom
  // Low potential near the goal is the gradient's dark blue end, far away it is lighter.
  const QColor nearGoal = at(48.5, 88.5);
  const QColor far = at(2.5, 2.5);
  EXPECT_LT(colourDistance(nearGoal, palette::fieldStops().front().second), 60);
  EXPECT_GT(colourDistance(far, palette::fieldStops().front().second), 200);
  // The goal's marker (red, its letter white in the middle) is drawn on the goal.
  const QPointF goal = view.plotPosition(scene.goal.x, scene.goal.y);
  EXPECT_LT(colourDistance(image.pixelColor((goal + QPointF(-6, 0)).toPoint()), palette::goal()),
            60);
}

TEST(FieldView2D, OutlinesTheRaisedBlock) {
  const FillScene scene = testing::uScene();
  FieldView2D view;
  view.setScene(scene);
  view.setBlockGridVisible(false);
  view.setStage(FieldStage::AfterFill);
  view.setStepValues(scene.fill.values, 23, {});
  const QImage image = view.renderPlot(QSize(700, 600));
  const BlockGrid::Rect r = scene.blocks.rect(23);
  const QPointF p = view.plotPosition(r.x0, (r.y0 + r.y1) / 2.0);
  bool found = false;
  for (int dx = -2; dx <= 2; ++dx) {
    found |= colourDistance(image.pixelColor(p.toPoint() + QPoint(dx, 0)), palette::raised()) < 40;
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace bd
