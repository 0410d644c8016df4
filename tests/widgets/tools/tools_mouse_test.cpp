// SPDX-License-Identifier: MIT
// The polygon, bucket, ellipse and marker tools driven by simulated mouse and key events.
#include <gtest/gtest.h>

#include <QTest>

#include "tests/widgets/canvas_fixture.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/tools/bucket_fill_tool.h"
#include "widgets/tools/ellipse_tool.h"
#include "widgets/tools/line_tool.h"
#include "widgets/tools/marker_tool.h"
#include "widgets/tools/polygon_tool.h"
#include "widgets/tools/rectangle_tool.h"
#include "widgets/tools/brush_tool.h"
#include "widgets/tools/eraser_tool.h"

namespace bd {
namespace {

using ToolsMouseTest = test::CanvasFixture;

TEST_F(ToolsMouseTest, PolygonClosedWithEnterFillsItsInteriorAsOneStep) {
  PolygonTool tool;
  use(tool);
  click(10, 5);
  click(20, 5);
  click(20, 15);
  click(10, 15);
  EXPECT_EQ(m_doc.map().count(CellState::Occupied), 0u);  // nothing until it is closed
  QTest::keyClick(m_canvas.get(), Qt::Key_Return);
  // Corners on pixel corners: the square [10, 20) x [5, 15) plus the outline's far pixels.
  for (int r = 5; r < 15; ++r)
    for (int c = 10; c < 20; ++c)
      EXPECT_EQ(m_doc.map().state(c, r), CellState::Occupied) << c << "," << r;
  EXPECT_EQ(m_doc.map().state(9, 10), CellState::Free);
  EXPECT_EQ(m_doc.map().state(21, 10), CellState::Free);
  EXPECT_EQ(m_doc.undoStack()->count(), 1);
}

TEST_F(ToolsMouseTest, EscapeDropsAHalfDrawnPolygon) {
  PolygonTool tool;
  use(tool);
  click(10, 5);
  click(20, 5);
  click(20, 15);
  QTest::keyClick(m_canvas.get(), Qt::Key_Escape);
  QTest::keyClick(m_canvas.get(), Qt::Key_Return);
  EXPECT_EQ(m_doc.map().count(CellState::Occupied), 0u);
  EXPECT_EQ(m_doc.undoStack()->count(), 0);
}

TEST_F(ToolsMouseTest, BucketFillsTheEnclosedRegionOnly) {
  std::vector<Cell> wall;
  for (int r = 0; r < 30; ++r)
    wall.push_back({20, r});
  m_doc.paintCells(wall, CellState::Occupied, m_doc.beginStroke());
  BucketFillTool tool;
  use(tool);
  click(30.5, 10.5);
  EXPECT_EQ(m_doc.map().count(CellState::Occupied), 30u + 19u * 30u);
  EXPECT_EQ(m_doc.map().state(19, 10), CellState::Free);
  click(30.5, 10.5,
        Qt::RightButton);  // right button frees the region again (wall included: same state)
  EXPECT_EQ(m_doc.map().count(CellState::Occupied), 0u);
}

TEST_F(ToolsMouseTest, ShiftEllipseIsACircle) {
  EllipseTool tool;
  use(tool);
  QTest::mousePress(m_canvas.get(), Qt::LeftButton, Qt::ShiftModifier, at(5.5, 5.5));
  QTest::mouseMove(m_canvas.get(), at(14.5, 8.5));
  QTest::mouseRelease(m_canvas.get(), Qt::LeftButton, Qt::ShiftModifier, at(14.5, 8.5));
  // A 10 x 10 circle from (5, 5) to (14, 14): symmetric under transposition.
  for (int r = 5; r <= 14; ++r)
    for (int c = 5; c <= 14; ++c)
      EXPECT_EQ(m_doc.map().state(c, r), m_doc.map().state(r, c));
  EXPECT_EQ(m_doc.map().state(9, 14), CellState::Occupied);
  EXPECT_EQ(m_doc.map().state(5, 5), CellState::Free);
}

// Issue #26: each edit shows in the History under the tool that made it, the other button's with
// "(erase)" ("Paint Cells" said nothing of which).
TEST_F(ToolsMouseTest, EachEditIsNamedAfterItsToolInTheHistory) {
  auto drag = [&](AbstractTool& tool, Qt::MouseButton button, Point2 from, Point2 to) {
    use(tool);
    QTest::mousePress(m_canvas.get(), button, {}, at(from.x, from.y));
    QTest::mouseMove(m_canvas.get(), at(to.x, to.y));
    QTest::mouseRelease(m_canvas.get(), button, {}, at(to.x, to.y));
  };
  RectangleTool rectangle;
  LineTool line;
  BrushTool brush;
  EraserTool eraser;
  drag(rectangle, Qt::LeftButton, {5.5, 5.5}, {12.5, 10.5});
  drag(rectangle, Qt::RightButton, {6.5, 6.5}, {8.5, 8.5});
  drag(line, Qt::LeftButton, {20.5, 2.5}, {30.5, 12.5});
  drag(brush, Qt::LeftButton, {2.5, 20.5}, {6.5, 20.5});
  drag(eraser, Qt::LeftButton, {20.5, 2.5}, {25.5, 7.5});
  QStringList texts;
  for (int i = 0; i < m_doc.undoStack()->count(); ++i)
    texts << m_doc.undoStack()->text(i);
  EXPECT_EQ(texts, (QStringList{"Rectangle", "Rectangle (erase)", "Line", "Brush", "Eraser"}));
}

TEST_F(ToolsMouseTest, StartToolPlacesTheStartOnAPixelCentre) {
  StartMarkerTool tool;
  use(tool);
  click(12.2, 20.9);
  EXPECT_EQ(m_doc.start(), (Point2{12.5, 20.5}));
  m_doc.undoStack()->undo();
  EXPECT_EQ(m_doc.start(), (Point2{1.5, 28.5}));
}

}  // namespace
}  // namespace bd
