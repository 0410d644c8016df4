// SPDX-License-Identifier: MIT
// Issue #13: live mode re-plans on every change up to 1000 x 1000 while a re-plan takes under
// 50 ms; on a bigger map (the shipped 4000 x 4000 warehouse) or with slow re-plans it plans once
// when the drag ends.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/build_tree_qt.h"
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

class LiveModeTest : public ::testing::Test {
 protected:
  void waitIdle(MainWindow& window) {
    for (int i = 0; i < 500 && window.planController()->isBusy(); ++i)
      QTest::qWait(10);
    QTest::qWait(20);  // the last result delivered
  }
  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
};

TEST_F(LiveModeTest, TheWarehouseMapPlansWhenTheGoalIsReleased) {  // #13
  MainWindow window(test::windowOptions(m_prompter, m_dir.path()));
  window.resize(900, 700);
  window.show();
  ASSERT_TRUE(window.openFile(test::qSourcePath("maps/warehouse.yaml")))
      << m_prompter.errors.join('\n').toStdString();
  MapDocument* doc = window.document();
  ASSERT_EQ(doc->map().width(), 4000);
  ASSERT_EQ(doc->map().height(), 4000);
  EXPECT_FALSE(window.liveMode());
  EXPECT_TRUE(window.plansOnRelease());
  waitIdle(window);  // the plan shown when the map opened

  MapCanvas* canvas = window.canvas();
  const QPoint from = canvas->mapToWidget(doc->goal()).toPoint();
  // Somewhere free a little below and left of the goal, in widget pixels.
  QPoint to;
  Point2 target;
  for (int d = 30; d < 120 && to.isNull(); ++d) {
    const Point2 p = centreOf(cellOf(canvas->widgetToMap(from + QPoint(-d, d))));
    if (doc->map().isFree(p))
      to = from + QPoint(-d, d), target = p;
  }
  ASSERT_FALSE(to.isNull());
  const quint64 before = window.planController()->latestId();
  QTest::mousePress(canvas, Qt::LeftButton, {}, from);
  for (int k = 1; k <= 4; ++k)
    QTest::mouseMove(canvas, from + (to - from) * k / 4);
  EXPECT_EQ(doc->goal(), target);
  EXPECT_EQ(window.planController()->latestId(), before);  // nothing planned during the drag
  QSignalSpy results(window.planController(), &PlanController::resultReady);
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
  EXPECT_EQ(window.planController()->latestId(), before + 1);  // one plan, on release
  ASSERT_TRUE(results.wait(10000));
  EXPECT_EQ(results.last().at(0).value<PlanResponse>().problem.goal, target);
  // A brush click on an obstacle changes nothing, so its release plans nothing.
  QPoint onRack;
  for (int x = 0; x < canvas->width() && onRack.isNull(); ++x) {
    const QPoint w(x, canvas->mapToWidget({0, 1800.5}).toPoint().y());
    if (doc->map().contains(canvas->widgetToMap(w)) &&
        doc->map().state(cellOf(canvas->widgetToMap(w))) == CellState::Occupied &&
        distance(canvas->widgetToMap(w), doc->start()) > 200)
      onRack = w;
  }
  ASSERT_FALSE(onRack.isNull());
  QTest::mouseClick(canvas, Qt::LeftButton, {}, onRack);
  EXPECT_EQ(window.planController()->latestId(), before + 1);
  // Issue #26: Undo re-plans like any other edit, and the plan is drawn stale until it arrives.
  waitIdle(window);
  ASSERT_FALSE(canvas->isPlanStale());
  doc->undoStack()->undo();
  EXPECT_NE(doc->goal(), target);  // the goal's move undone
  EXPECT_EQ(window.planController()->latestId(), before + 2);
  EXPECT_TRUE(canvas->isPlanStale());
  waitIdle(window);
  EXPECT_FALSE(canvas->isPlanStale());
}

TEST_F(LiveModeTest, SlowRePlansSwitchLiveModeToOnRelease) {  // #13
  MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
  options.plannerFactory = [](const std::string&) {
    return std::make_unique<test::FakePlanner>(std::chrono::milliseconds(70));
  };
  MainWindow window(options);
  window.document()->load(OccupancyGrid(60, 40), {5.5, 35.5}, {55.5, 5.5}, "fake", {}, {});
  ASSERT_TRUE(window.liveMode());  // a small map: live
  waitIdle(window);
  for (int k = 0; k < 3 && window.liveMode(); ++k) {
    window.document()->moveGoal({50.5 - k, 5.5});
    waitIdle(window);
  }
  EXPECT_FALSE(window.liveMode());
  EXPECT_TRUE(window.plansOnRelease());
  const quint64 before = window.planController()->latestId();
  window.planSession()->editStarted();  // a drag: its changes wait for its end
  window.document()->moveGoal({40.5, 5.5}, window.document()->beginStroke());
  EXPECT_EQ(window.planController()->latestId(), before);
  window.planSession()->editFinished();
  EXPECT_EQ(window.planController()->latestId(), before + 1);
}

TEST_F(LiveModeTest, FastRePlansStayLive) {  // #13
  MainWindow window(test::windowOptions(m_prompter, m_dir.path()));
  window.document()->load(OccupancyGrid(1000, 1000), {5.5, 5.5}, {900.5, 900.5}, "fake", {}, {});
  ASSERT_TRUE(window.liveMode());  // 1000 x 1000 is live
  waitIdle(window);
  for (int k = 0; k < 5; ++k) {
    const quint64 before = window.planController()->latestId();
    window.document()->moveGoal({800.5 - k, 900.5});
    EXPECT_EQ(window.planController()->latestId(), before + 1);
    waitIdle(window);
  }
  EXPECT_TRUE(window.liveMode());
}

}  // namespace
}  // namespace bd
