// SPDX-License-Identifier: MIT
// Strokes drawn with simulated mouse events on the canvas.
#include "widgets/canvas/map_canvas.h"

#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QTest>

#include "tests/widgets/canvas_fixture.h"
#include "widgets/document/map_document.h"
#include "widgets/tools/brush_tool.h"
#include "widgets/tools/rectangle_tool.h"

namespace bd {
namespace {

class CanvasTest : public test::CanvasFixture {
 protected:
  void SetUp() override {
    CanvasFixture::SetUp();
    use(m_tool);
  }
  BrushTool m_tool;
};

TEST_F(CanvasTest, WidgetAndMapCoordinatesAreInverse) {
  const Point2 p{12.25, 7.75};
  const Point2 q = m_canvas->widgetToMap(m_canvas->mapToWidget(p));
  EXPECT_NEAR(q.x, p.x, 1e-9);
  EXPECT_NEAR(q.y, p.y, 1e-9);
  EXPECT_GT(m_canvas->zoom(), 5.0);  // 40 px across ~400 widget px
}

TEST_F(CanvasTest, AStrokeChangesExactlyTheCellsUnderItAndIsOneUndoStep) {
  const auto before = m_doc.map().cells().data();
  QTest::mousePress(m_canvas.get(), Qt::LeftButton, {}, at(5.5, 10.5));
  QTest::mouseMove(m_canvas.get(), at(12.5, 10.5));
  QTest::mouseMove(m_canvas.get(), at(12.5, 14.5));
  QTest::mouseRelease(m_canvas.get(), Qt::LeftButton, {}, at(12.5, 14.5));

  OccupancyGrid expected(40, 30);
  for (int x = 5; x <= 12; ++x)
    expected.setState(x, 10, CellState::Occupied);
  for (int y = 10; y <= 14; ++y)
    expected.setState(12, y, CellState::Occupied);
  EXPECT_EQ(m_doc.map().cells(), expected.cells());
  EXPECT_EQ(m_doc.undoStack()->count(), 1);

  m_doc.undoStack()->undo();
  EXPECT_EQ(m_doc.map().cells().data(), before);
  m_doc.undoStack()->redo();
  EXPECT_EQ(m_doc.map().cells(), expected.cells());
}

TEST_F(CanvasTest, RightButtonErasesWithTheBrush) {
  m_doc.paintCells({{7, 7}, {8, 7}}, CellState::Occupied, m_doc.beginStroke());
  QTest::mousePress(m_canvas.get(), Qt::RightButton, {}, at(7.5, 7.5));
  QTest::mouseRelease(m_canvas.get(), Qt::RightButton, {}, at(7.5, 7.5));
  EXPECT_EQ(m_doc.map().state(7, 7), CellState::Free);
  EXPECT_EQ(m_doc.map().state(8, 7), CellState::Occupied);
}

TEST_F(CanvasTest, ShiftRectangleIsASquare) {
  RectangleTool rectangle;
  rectangle.setDocument(&m_doc);
  m_canvas->setTool(&rectangle);
  QTest::mousePress(m_canvas.get(), Qt::LeftButton, Qt::ShiftModifier, at(2.5, 2.5));
  QTest::mouseMove(m_canvas.get(), at(9.5, 5.5));
  QTest::mouseRelease(m_canvas.get(), Qt::LeftButton, Qt::ShiftModifier, at(9.5, 5.5));
  EXPECT_EQ(m_doc.map().count(CellState::Occupied), 64u);  // 8 x 8
  EXPECT_EQ(m_doc.map().state(9, 9), CellState::Occupied);
  EXPECT_EQ(m_doc.map().state(10, 9), CellState::Free);
}

TEST_F(CanvasTest, DraggingTheGoalMarkerWithAnyToolMovesItInOneUndoStep) {
  QTest::mousePress(m_canvas.get(), Qt::LeftButton, {}, at(38.5, 1.5));
  QTest::mouseMove(m_canvas.get(), at(30.5, 5.5));
  QTest::mouseMove(m_canvas.get(), at(20.2, 15.7));
  QTest::mouseRelease(m_canvas.get(), Qt::LeftButton, {}, at(20.2, 15.7));
  EXPECT_EQ(m_doc.goal(), (Point2{20.5, 15.5}));          // snapped to the pixel centre
  EXPECT_EQ(m_doc.map().count(CellState::Occupied), 0u);  // the brush painted nothing
  EXPECT_EQ(m_doc.undoStack()->count(), 1);
}

TEST_F(CanvasTest, CtrlWheelZoomsAroundTheCursor) {
  const double before = m_canvas->zoom();
  const QPoint anchor = at(10.5, 10.5);
  QWheelEvent wheel(anchor, m_canvas->mapToGlobal(anchor), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::ControlModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(m_canvas.get(), &wheel);
  EXPECT_NEAR(m_canvas->zoom(), before * 1.25, 1e-9);
  const Point2 p = m_canvas->widgetToMap(anchor);
  EXPECT_NEAR(p.x, 10.5, 0.2);
  EXPECT_NEAR(p.y, 10.5, 0.2);
}

// The grids are painted as one overlay in widget pixels: a block line is blue on the shown canvas,
// a pixel line darker than the cell beside it, and both go away when switched off.
TEST_F(CanvasTest, GridLinesAreDrawnWhereTheMapSaysAndCanBeSwitchedOff) {
  ASSERT_GE(m_canvas->zoom(), 8.0);  // the pixel grid shows from 8 widget px per map px
  auto pixel = [&](double x, double y) {
    const QImage shot = m_canvas->grab().toImage();
    const QPoint p = at(x, y);
    return QColor(shot.pixel(p));
  };
  const QColor cell = pixel(12.5, 5.5);
  QColor blockLine, pixelLine;
  // The lines are one widget pixel wide: look at the pixel columns around x = 10 and x = 12.
  for (int dx = -1; dx <= 1; ++dx) {
    const QImage shot = m_canvas->grab().toImage();
    const QColor b(shot.pixel(at(10.0, 5.5) + QPoint(dx, 0)));
    const QColor p(shot.pixel(at(12.0, 5.5) + QPoint(dx, 0)));
    if (b.blue() - b.red() > blockLine.blue() - blockLine.red())
      blockLine = b;
    if (!pixelLine.isValid() || p.lightness() < pixelLine.lightness())
      pixelLine = p;
  }
  EXPECT_GT(blockLine.blue() - blockLine.red(), cell.blue() - cell.red() + 20);
  EXPECT_LT(pixelLine.lightness(), cell.lightness());
  m_canvas->setBlockGridVisible(false);
  m_canvas->setPixelGridVisible(false);
  const QImage plain = m_canvas->grab().toImage();
  for (int dx = -1; dx <= 1; ++dx) {
    EXPECT_EQ(QColor(plain.pixel(at(10.0, 5.5) + QPoint(dx, 0))), cell);
    EXPECT_EQ(QColor(plain.pixel(at(12.0, 5.5) + QPoint(dx, 0))), cell);
  }
}

// Issue #11: the cells the robot's radius blocks are drawn lighter than the obstacle itself and
// darker than free space, and only while the robot has a radius.
TEST_F(CanvasTest, InflatedObstaclesAreDrawnLighterBesideTheRealOnes) {
  m_doc.paintCells({{20, 15}}, CellState::Occupied, 1);
  auto shade = [&](double x, double y) {
    const QImage shot = m_canvas->grab().toImage();
    return QColor(shot.pixel(at(x, y))).lightness();
  };
  const int free = shade(22.5, 15.5), obstacle = shade(20.5, 15.5);
  m_doc.changeParameter("robot-radius", "0.1");  // 2 px at 0.05 m/px
  const int inflated = shade(22.5, 15.5);
  EXPECT_LT(inflated, free);
  EXPECT_GT(inflated, obstacle);
  EXPECT_EQ(shade(26.5, 15.5), free);  // beyond the radius
  m_doc.changeParameter("robot-radius", "0");
  EXPECT_EQ(shade(22.5, 15.5), free);
}

}  // namespace
}  // namespace bd
