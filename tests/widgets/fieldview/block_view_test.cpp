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
  area = area.intersected(image.rect());
  for (int y = area.top(); y <= area.bottom(); ++y) {
    for (int x = area.left(); x <= area.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
              std::abs(c.blue() - colour.blue()) <
          40) {
        return true;
      }
    }
  }
  return false;
}

TEST(BlockView, ReportsTheHighlightedBlockAndMinima) {
  const FillScene scene = testing::uScene();
  BlockView view;
  view.resize(600, 620);
  view.setBlockLayout(scene.blocks);
  view.setValues(scene.blockValues);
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
  view.resize(500, 530);
  view.setBlockLayout(scene.blocks);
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
  view.resize(500, 530);
  view.setBlockLayout(scene.blocks);
  QSignalSpy spy(&view, &BlockView::blockClicked);
  QTest::mouseClick(&view, Qt::LeftButton, {}, view.blockRect(37).center().toPoint());
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toInt(), 37);
}

TEST(BlockView, DrawsTheHighlightGoalAndImpassableBlocks) {
  const FillScene scene = testing::uScene();
  BlockView view;
  view.resize(600, 620);
  view.setBlockLayout(scene.blocks);
  view.setValues(scene.blockValues);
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

}  // namespace
}  // namespace bd
