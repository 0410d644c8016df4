// SPDX-License-Identifier: MIT
// Issue #26: a comparison that no longer belongs to the map (the map, start, goal or robot changed
// since it ran) is drawn stale until it runs again, as the plan is: its paths greyed and dashed on
// the canvas, its table rows and chart bars greyed, the rows with a note to run again. A map of
// another size holds none of its paths: they go.
#include <gtest/gtest.h>

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <algorithm>
#include <functional>
#include <memory>

#include "tests/widgets/compare/compare_fixture.h"
#include "tests/widgets/fake_planner.h"
#include "widgets/compare/compare_chart.h"
#include "widgets/compare/compare_table_model.h"

namespace bd {
namespace {

class CompareStaleTest : public test::ComparePanelFixture {
 protected:
  CompareStaleTest() {
    make([](const std::string&) { return std::make_unique<test::FakePlanner>(); });
    m_canvas->setBlockGridVisible(false);
    m_canvas->setPixelGridVisible(false);
    m_panel->setRepeats(1);
  }
  // The scene's pixels along the middle of the fake's straight path (start to goal), 10 image
  // pixels per map pixel, the plan itself not drawn.
  std::vector<QColor> pathPixels() {
    m_canvas->clearPlan();
    QImage image(400, 300, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
      QPainter painter(&image);
      m_canvas->renderScene(painter, QRectF(0, 0, 400, 300));
    }
    const Point2 a = m_doc.start(), b = m_doc.goal();
    std::vector<QColor> pixels;
    for (double t = 0.25; t <= 0.75; t += 0.0025) {
      const Point2 p = a + (b - a) * t;
      pixels.emplace_back(image.pixel(static_cast<int>(p.x * 10), static_cast<int>(p.y * 10)));
    }
    return pixels;
  }
};

bool near(const QColor& a, const QColor& b, int tolerance = 12) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

// Greyed: less than half the colour's saturation, and darker than the free map.
bool greyed(const QColor& c, const QColor& colour) {
  return c.hsvSaturation() < colour.hsvSaturation() / 2 && c.value() < 200;
}

const QColor kFreeMap(250, 250, 247);

int count(const std::vector<QColor>& pixels, const std::function<bool(const QColor&)>& is) {
  return static_cast<int>(std::count_if(pixels.begin(), pixels.end(), is));
}

TEST_F(CompareStaleTest, ARobotChangeDrawsThePathsGreyedAndDashedAndGreysTheRows) {  // #26
  runToEnd({"apf"});
  const QColor colour = m_panel->rows()[0].colour;
  const std::vector<QColor> fresh = pathPixels();
  const int n = static_cast<int>(fresh.size());
  ASSERT_GT(count(fresh, [&](const QColor& c) { return near(c, colour); }), n * 9 / 10);
  const CompareTableModel& model = *m_panel->tableModel();
  const QModelIndex length = model.index(0, CompareTableModel::LengthPx);
  ASSERT_FALSE(model.data(length, Qt::ForegroundRole).isValid());

  m_doc.changeRobot(ParameterSet{{"robot-radius", "0.25"}});
  ASSERT_EQ(m_canvas->overlayPaths().size(), 1u);  // still drawn, as stale
  EXPECT_TRUE(m_canvas->overlayPaths()[0].stale);
  const std::vector<QColor> stale = pathPixels();
  EXPECT_EQ(count(stale, [&](const QColor& c) { return near(c, colour, 30); }), 0);
  EXPECT_GT(count(stale, [&](const QColor& c) { return greyed(c, colour); }), n / 3);
  EXPECT_GT(count(stale, [](const QColor& c) { return near(c, kFreeMap, 4); }), n / 5);  // dashed
  // The rows: greyed, italic, every cell's tooltip saying to run again; the figures kept.
  EXPECT_TRUE(model.isStale());
  EXPECT_EQ(model.data(length, Qt::ForegroundRole).value<QColor>(), QColor(128, 128, 128));
  EXPECT_TRUE(model.data(length, Qt::FontRole).value<QFont>().italic());
  EXPECT_TRUE(greyed(
      model.data(model.index(0, CompareTableModel::Planner), Qt::DecorationRole).value<QColor>(),
      colour));
  EXPECT_TRUE(model.data(length, Qt::UserRole).isValid());
  for (int column = 0; column < CompareTableModel::ColumnCount; ++column)
    EXPECT_TRUE(model.data(model.index(0, column), Qt::ToolTipRole)
                    .toString()
                    .contains(CompareTableModel::staleNote()))
        << column;
  EXPECT_TRUE(m_panel->statusText().contains(QStringLiteral("Run again")))
      << m_panel->statusText().toStdString();
  // The chart's bars: greyed as the paths are.
  ASSERT_EQ(m_panel->chart()->bars().size(), 1u);
  EXPECT_TRUE(greyed(m_panel->chart()->bars()[0].colour, colour));

  // Run again: fresh colours, rows no longer stale.
  runToEnd({"apf"});
  EXPECT_FALSE(model.isStale());
  EXPECT_FALSE(m_canvas->overlayPaths()[0].stale);
  EXPECT_EQ(m_panel->chart()->bars()[0].colour, colour);
  EXPECT_GT(count(pathPixels(), [&](const QColor& c) { return near(c, colour); }), n * 9 / 10);
}

TEST_F(CompareStaleTest, AnEditOrAMovedMarkerMakesItStaleToo) {  // #26
  runToEnd({"apf", "astar"});
  m_doc.paintCells({{20, 5}}, CellState::Occupied, m_doc.beginStroke());
  ASSERT_EQ(m_canvas->overlayPaths().size(), 2u);
  for (const OverlayPath& overlay : m_canvas->overlayPaths())
    EXPECT_TRUE(overlay.stale);
  runToEnd({"apf"});
  m_doc.moveGoal({37.5, 2.5});
  ASSERT_EQ(m_canvas->overlayPaths().size(), 1u);
  EXPECT_TRUE(m_canvas->overlayPaths()[0].stale);
}

TEST_F(CompareStaleTest, AMapOfAnotherSizeClearsThePaths) {  // #26
  runToEnd({"apf"});
  m_doc.resizeMap(60, 30);
  EXPECT_TRUE(m_canvas->overlayPaths().empty());
  EXPECT_TRUE(m_panel->tableModel()->isStale());
}

}  // namespace
}  // namespace bd
