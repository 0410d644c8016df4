// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_explorer.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QImage>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_palette.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {
namespace {

TEST(FillExplorer, TheStepperDrivesTheBlockFigureAndTheField) {
  const FillScene scene = testing::uScene();
  FillExplorer explorer;
  explorer.setScene(scene);
  // A new fill opens before the fill (#26).
  EXPECT_EQ(explorer.stepper()->step(), 0);
  EXPECT_EQ(explorer.blockView()->values(), scene.blockValues);
  EXPECT_EQ(explorer.blockView()->highlightedBlock(), 0);
  explorer.stepper()->last();
  EXPECT_EQ(explorer.blockView()->values(), scene.fill.values);
  EXPECT_EQ(explorer.blockView()->highlightedBlock(), scene.fill.trace.back().block);

  explorer.stepper()->setStep(4);
  const FillEvent& e = scene.fill.trace[3];
  EXPECT_EQ(explorer.blockView()->values(),
            testing::replay(scene.blockValues, scene.fill.trace, 4));
  EXPECT_EQ(explorer.blockView()->highlightedBlock(), e.block);
  std::vector<int> around;
  for (const auto& [id, v] : e.neighbours)
    around.push_back(id);
  EXPECT_EQ(explorer.blockView()->highlightedNeighbours(), around);
  // Stepping switches the field to the block values at that step.
  EXPECT_EQ(explorer.fieldView2D()->stage(), FieldStage::AfterFill);
  const BlockGrid::Rect r = scene.blocks.rect(e.block);
  EXPECT_DOUBLE_EQ(explorer.fieldView2D()->shownValue(r.x0 + 0.5, r.y0 + 0.5), e.after);

  explorer.stepper()->first();
  EXPECT_EQ(explorer.blockView()->values(), scene.blockValues);
  EXPECT_EQ(explorer.blockView()->highlightedBlock(), 0);
}

QRectF gridOf(const BlockView& view) {
  return view.blockRect(1).united(view.blockRect(view.blockLayout().count()));
}

// #26: "Step 0: before the fill" drew the final path, and Field 2-D said "After fill (blocks)"
// beside it. At step 0 no view draws a path and Field 2-D shows the pixel potential; a later step
// the block values at it; the path appears at the last step.
TEST(FillExplorer, StepZeroDrawsNoPathAndTheFieldSaysWhatItShows) {
  FillScene scene = testing::uScene();
  scene.path = {{50.5, 45.5}, {50.5, 20.5}, {80.5, 20.5}, {80.5, 85.5}, {45.5, 85.5}};
  FillExplorer explorer;
  explorer.resize(900, 800);
  explorer.setScene(scene);
  BlockView* blocks = explorer.blockView();
  blocks->resize(700, 700);
  ASSERT_EQ(explorer.stepper()->step(), 0);
  EXPECT_TRUE(blocks->path().empty());
  EXPECT_TRUE(explorer.fieldView2D()->drawnPath().isEmpty());
  EXPECT_TRUE(explorer.fieldView3D()->pathLine().empty());
  EXPECT_EQ(testing::pixelsNear(blocks->grab().toImage(), gridOf(*blocks), markers::pathColour()),
            0);
  EXPECT_EQ(explorer.fieldView2D()->stage(), FieldStage::BeforeFill);
  auto* stageBox = explorer.fieldView2D()->findChild<QComboBox*>();
  ASSERT_NE(stageBox, nullptr);
  EXPECT_EQ(stageBox->currentText(), QStringLiteral("Pixel potential"));

  explorer.stepper()->setStep(3);
  EXPECT_EQ(explorer.fieldView2D()->stage(), FieldStage::AfterFill);
  EXPECT_EQ(stageBox->currentText(), QStringLiteral("Block values at this step"));
  EXPECT_TRUE(blocks->path().empty());

  explorer.stepper()->last();
  EXPECT_EQ(blocks->path(), scene.path);
  EXPECT_EQ(explorer.fieldView2D()->drawnPath().size(), static_cast<int>(scene.path.size()));
  EXPECT_GT(testing::pixelsNear(blocks->grab().toImage(), gridOf(*blocks), markers::pathColour()),
            200);
  explorer.stepper()->first();
  EXPECT_TRUE(blocks->path().empty());
  EXPECT_EQ(explorer.fieldView2D()->stage(), FieldStage::BeforeFill);
}

// #26 (warehouse): after the fill the red minimum outlines stayed on pockets with no route to
// the goal, which no fill can raise. They are hatched as pockets, never outlined as minima.
TEST(FillExplorer, PocketsWithNoRouteToTheGoalAreNotOutlinedAsMinima) {
  FillScene scene = testing::uScene();
  const std::vector<int> left = localMinima(scene.blocks, scene.fill.values);
  ASSERT_FALSE(left.empty()) << "the fixture's fill leaves traps to stand for pockets";
  scene.fill.unreachable = left;
  FillExplorer explorer;
  explorer.setScene(scene);
  BlockView* blocks = explorer.blockView();
  blocks->resize(700, 700);
  explorer.stepper()->last();
  EXPECT_EQ(blocks->localMinima(), left);  // still traps by the definition
  EXPECT_TRUE(blocks->outlinedMinima().empty());
  // The red drawn on the pockets (a trapped descent's cross may be among it), with and without.
  auto redOnPockets = [&] {
    const QImage image = blocks->grab().toImage();
    int n = 0;
    for (int id : left)
      n += testing::pixelsNear(image, blocks->blockRect(id), palette::minimum(), 24);
    return n;
  };
  const int hatched = redOnPockets();
  scene.fill.unreachable.clear();  // the same figure without the pockets: outlined in red
  explorer.setScene(scene);
  explorer.stepper()->last();
  EXPECT_EQ(blocks->outlinedMinima(), left);
  EXPECT_GT(redOnPockets(), hatched + 100 * static_cast<int>(left.size()));
}

}  // namespace
}  // namespace bd
