// SPDX-License-Identifier: MIT
// Issue #26: a plan that no longer belongs to the map (an edit, Undo, the robot, a re-plan on its
// way) is drawn dashed and grey, never in the plan's colours, until the new plan arrives; on a
// small map and on one the size of the warehouse (4000 x 4000, where plans wait for the release).
#include <gtest/gtest.h>

#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cstdlib>

#include "tests/widgets/canvas_fixture.h"
#include "tests/widgets/fake_planner.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"

namespace bd {
namespace {

bool near(QRgb pixel, QColor colour, int tolerance = 40) {
  return std::abs(qRed(pixel) - colour.red()) + std::abs(qGreen(pixel) - colour.green()) +
             std::abs(qBlue(pixel) - colour.blue()) <
         tolerance;
}

const QColor kPlanBlue(25, 110, 235);  // a fresh plan's straight segments
const QColor kStaleGrey(128, 128, 128);

int count(const QImage& image, QColor colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      n += near(image.pixel(x, y), colour) ? 1 : 0;
  return n;
}

// Runs of `colour` along row y between x0 and x1: a dashed line has many, a solid one one.
int runs(const QImage& image, int y, int x0, int x1, QColor colour) {
  int n = 0;
  bool in = false;
  for (int x = x0; x <= x1; ++x) {
    const bool on = near(image.pixel(x, y), colour);
    n += on && !in ? 1 : 0;
    in = on;
  }
  return n;
}

PlanResponse straightPlan(const MapDocument& doc, Point2 a, Point2 b) {
  PlanResponse response;
  response.plannerName = "fake";
  response.problem = Problem{doc.snapshot(), a, b, {}};
  response.result.status = PlanStatus::Success;
  response.result.path = {a, b};
  response.result.segmentKinds = {SegmentKind::Straight};
  return response;
}

class StalePlanCanvasTest : public test::CanvasFixture {};

TEST_F(StalePlanCanvasTest, AStalePlanIsDrawnDashedAndGreyNotInThePlansColour) {  // #26
  m_canvas->setPlan(straightPlan(m_doc, {2.5, 15.5}, {37.5, 15.5}));
  const QImage fresh = m_canvas->grab().toImage();
  EXPECT_GT(count(fresh, kPlanBlue), 100);
  EXPECT_EQ(count(fresh, kStaleGrey), 0);

  m_canvas->setPlanStale(true);
  const QImage stale = m_canvas->grab().toImage();
  EXPECT_EQ(count(stale, kPlanBlue), 0);
  EXPECT_GT(count(stale, kStaleGrey), 50);
  const int y = at(20, 15.5).y();
  const int x0 = at(3.5, 15.5).x(), x1 = at(36.5, 15.5).x();
  EXPECT_EQ(runs(fresh, y, x0, x1, kPlanBlue), 1);
  EXPECT_GE(runs(stale, y, x0, x1, kStaleGrey), 6);  // dashed

  m_canvas->setPlanStale(false);
  EXPECT_GT(count(m_canvas->grab().toImage(), kPlanBlue), 100);
}

class StalePlanWindowTest : public ::testing::Test {
 protected:
  // The plan in flight has arrived (planShown) and none is running.
  void waitShown(MainWindow& window) {
    QSignalSpy shown(&window, &MainWindow::planShown);
    while (window.planController()->isBusy() || window.planSession()->isStale())
      ASSERT_TRUE(shown.wait(10000));
  }
  QImage canvasImage(MainWindow& window) { return window.canvas()->grab().toImage(); }
  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
};

TEST_F(StalePlanWindowTest, OnAWarehouseSizeMapUndoRePlansAndTheOldPathIsStaleMeanwhile) {  // #26
  MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
  options.plannerFactory = [](const std::string&) {  // slow enough to look during the re-plan
    return std::make_unique<test::FakePlanner>(std::chrono::milliseconds(300));
  };
  MainWindow window(options);
  window.resize(900, 700);
  window.show();
  MapDocument* doc = window.document();
  doc->load(OccupancyGrid(4000, 4000), {200.5, 2000.5}, {3800.5, 2000.5}, "fake", {}, {});
  ASSERT_TRUE(window.plansOnRelease());  // larger than live mode's 1000 x 1000
  waitShown(window);
  MapCanvas* canvas = window.canvas();
  ASSERT_GT(count(canvasImage(window), kPlanBlue), 100);

  // A rectangle across the path: while its re-plan runs, the old path is stale, not blue.
  window.selectTool(QStringLiteral("rectangle"));
  const QPoint from = canvas->mapToWidget({1800, 1500}).toPoint();
  const QPoint to = canvas->mapToWidget({2200, 2500}).toPoint();
  QTest::mousePress(canvas, Qt::LeftButton, {}, from);
  QTest::mouseMove(canvas, (from + to) / 2);
  QTest::mouseMove(canvas, to);
  const quint64 before = window.planController()->latestId();
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
  ASSERT_EQ(window.planController()->latestId(), before + 1);
  ASSERT_EQ(doc->map().state(2000, 2000), CellState::Occupied);
  EXPECT_TRUE(canvas->isPlanStale());
  QImage image = canvasImage(window);
  EXPECT_EQ(count(image, kPlanBlue), 0);
  EXPECT_GT(count(image, kStaleGrey), 50);
  waitShown(window);  // NoPath: the straight line is blocked now
  EXPECT_FALSE(canvas->isPlanStale());

  // Undo: planned at once (not only on a release), and stale until the plan arrives.
  doc->undoStack()->undo();
  ASSERT_EQ(doc->map().state(2000, 2000), CellState::Free);
  EXPECT_EQ(window.planController()->latestId(), before + 2);
  EXPECT_TRUE(canvas->isPlanStale());
  waitShown(window);
  EXPECT_FALSE(canvas->isPlanStale());
  EXPECT_GT(count(canvasImage(window), kPlanBlue), 100);  // the path again, fresh

  // Redo, and then a robot change: stale at once, re-planned.
  doc->undoStack()->redo();
  EXPECT_EQ(window.planController()->latestId(), before + 3);
  EXPECT_TRUE(canvas->isPlanStale());
  waitShown(window);
  doc->undoStack()->undo();
  waitShown(window);
  doc->changeParameter("block", "12");
  EXPECT_EQ(window.planController()->latestId(), before + 5);
  image = canvasImage(window);
  EXPECT_EQ(count(image, kPlanBlue), 0);
  EXPECT_GT(count(image, kStaleGrey), 50);
  waitShown(window);
  EXPECT_GT(count(canvasImage(window), kPlanBlue), 100);
}

}  // namespace
}  // namespace bd
