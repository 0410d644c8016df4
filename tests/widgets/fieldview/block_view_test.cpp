// SPDX-License-Identifier: MIT
#include "widgets/fieldview/block_view.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QSignalSpy>
#include <QTest>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "tests/widgets/fieldview/independent_descent.h"
#include "widgets/fieldview/field_palette.h"

namespace bd {
namespace {

// True when the image has a pixel near `colour` inside `area`.
bool hasColourIn(const QImage& image, QRect area, QColor colour) {
  return testing::pixelsNear(image, area, colour, 40) > 0;
}

TEST(BlockView, ReportsTheHighlightedBlockAndMinima) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {600, 620}, scene.blockValues);
  // The traps by the test's own rule over the paper's 8 neighbours (independent_descent.h).
  const BlockLayout& b = scene.blocks;
  const std::vector<int> traps = testing::trapsOf(
      b.count(), b.goalBlock, scene.blockValues,
      [&](int id) { return testing::paperNeighbours(b.rows, b.cols, id); },
      [&](int id) { return id == b.goalBlock || b.passable[id - 1] != 0; });
  EXPECT_FALSE(traps.empty());
  EXPECT_EQ(view.localMinima(), traps);
  const FillEvent& e = scene.fill.trace[4];
  std::vector<int> around;
  for (const auto& [id, v] : e.neighbours)
    around.push_back(id);
  view.setHighlight(e.block, around);
  EXPECT_EQ(view.highlightedBlock(), e.block);
  EXPECT_EQ(view.highlightedNeighbours(), around);
  view.setHighlight(0, {});
  EXPECT_EQ(view.highlightedBlock(), 0);
  view.setHighlight(101, {});  // no such block
  EXPECT_EQ(view.highlightedBlock(), 0);
}

TEST(BlockView, PositionsMapToBlockIds) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {500, 530}, scene.blockValues);
  for (int id : {1, 10, 55, 85, 100}) {
    EXPECT_EQ(view.blockAtPosition(view.blockRect(id).center()), id) << id;
  }
  EXPECT_EQ(view.blockAtPosition(QPointF(-5, -5)), 0);
  // Block 56 is right of 55 and block 65 below it, as in the paper's figure.
  EXPECT_GT(view.blockRect(56).center().x(), view.blockRect(55).center().x());
  EXPECT_GT(view.blockRect(65).center().y(), view.blockRect(55).center().y());
}

TEST(BlockView, ClickEmitsTheBlock) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {500, 530}, scene.blockValues);
  QSignalSpy spy(&view, &BlockView::blockClicked);
  QTest::mouseClick(&view, Qt::LeftButton, {}, view.blockRect(37).center().toPoint());
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toInt(), 37);
}

TEST(BlockView, DrawsTheHighlightGoalAndImpassableBlocks) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {600, 620}, scene.blockValues);
  view.setHighlight(55, {44, 45});
  const QImage image = view.grab().toImage();
  const QRect raised = view.blockRect(55).toRect();
  EXPECT_TRUE(hasColourIn(image, raised, palette::raised()));
  EXPECT_FALSE(hasColourIn(image, view.blockRect(33).toRect(), palette::raised()));
  EXPECT_TRUE(hasColourIn(image, view.blockRect(44).toRect(), palette::neighbour()));
  EXPECT_TRUE(hasColourIn(image, view.blockRect(85).toRect(), palette::goal()));
  // Block 1 is impassable: its centre strip (left of the labels) is the grey.
  const QRect one = view.blockRect(1).toRect();
  EXPECT_EQ(image.pixelColor(one.left() + 4, one.center().y()), palette::impassable());
  // Labels are drawn: the ids' blue appears in an ordinary block.
  EXPECT_TRUE(hasColourIn(image, view.blockRect(23).toRect(), palette::idText()));
  EXPECT_TRUE(hasColourIn(image, view.blockRect(23).toRect(), palette::valueText()));
}

// #26: the path, the descent line and the S/G markers covered the block values; "local minimum"
// and "goal" shared one red outline in the legend, the path and the descent had no entry.
TEST(BlockView, TheValuesStayLegibleUnderThePathAndTheLegendNamesEveryMark) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {700, 760}, scene.blockValues);
  view.setMarkers(scene.start, scene.goal, {});
  const int id = 44;  // a passable block of the fixture's open side
  const QRectF r = view.blockRect(id);
  const QRectF valueArea(r.x(), r.y() + r.height() * 0.5, r.width(), r.height() * 0.42);
  const int clear = testing::pixelsNear(view.grab().toImage(), valueArea, palette::valueText(), 60);
  ASSERT_GT(clear, 20) << "the value is drawn";
  // A path straight through the value's line, and the start marker on it.
  const BlockGrid::Rect b = scene.blocks.rect(id);
  const double y = b.y0 + 0.7 * (b.y1 - b.y0);
  view.setMarkers({b.x0 + 5.0, y}, scene.goal, {{0.0, y}, {100.0, y}});
  const int crossed =
      testing::pixelsNear(view.grab().toImage(), valueArea, palette::valueText(), 60);
  EXPECT_GE(crossed, 0.8 * clear) << clear << " value pixels without the path";
  const QStringList legend = view.legendTexts();
  EXPECT_TRUE(legend.contains(QStringLiteral("local minimum")));
  EXPECT_TRUE(legend.contains(QStringLiteral("the goal's block")));
  EXPECT_TRUE(legend.contains(QStringLiteral("planned path")));
  view.setDescentStart(scene.startBlock());
  EXPECT_TRUE(view.legendTexts().contains(QStringLiteral("steepest block descent")));
  // The legend wraps to a narrow view instead of running off its edge: every entry inside.
  view.resize(320, 600);
  const QImage narrow = view.grab().toImage();
  const QRectF legendStrip(0, view.blockRect(100).bottom() + 1, 320, 600);
  EXPECT_GT(
      testing::pixelsNear(narrow, legendStrip.adjusted(0, 0, 0, 0), markers::pathColour(), 60), 10)
      << "the path's entry is on a wrapped row";
}

// #26 (warehouse): 400 x 400 blocks in a view shorter than 400 px ran off its top (a block was
// never drawn smaller than a pixel). The whole grid stays inside the view, above the legend.
// #26: a block holding a pocket the fill cannot reach is hatched in the impassable grey, and only
// that block.
TEST(BlockView, APocketTheFillCannotReachIsHatched) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {600, 620}, scene.blockValues);
  const auto grey = [&](int id) {
    return testing::pixelsNear(view.grab().toImage(), view.blockRect(id), palette::impassable(),
                               12);
  };
  const int before44 = grey(44), before45 = grey(45);  // the labels' antialiased edges
  view.setUnreachable({44});
  EXPECT_GT(grey(44), before44 + 150) << before44;
  EXPECT_EQ(grey(45), before45);
}

TEST(BlockView, AGridOfManyBlocksStaysInsideAShortView) {
  const BlockLayout layout = makeBlockLayout(4000, 4000, 10);
  BlockView view;
  view.resize(520, 380);
  view.setBlockLayout(layout);
  view.setValues(std::vector<double>(layout.count(), 1.0));
  const QRectF grid = view.blockRect(1).united(view.blockRect(layout.count()));
  EXPECT_GE(grid.top(), 0.0);
  EXPECT_GE(grid.left(), 0.0);
  EXPECT_LE(grid.right(), 520.0);
  EXPECT_LT(grid.bottom(), 380.0 - 30.0) << "the legend's rows below it";
  EXPECT_GT(grid.height(), 250.0);
}

}  // namespace
}  // namespace bd
