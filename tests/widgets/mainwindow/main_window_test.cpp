// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/main_window.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "tests/widgets/fake_planner.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/common/prompter.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {
namespace {

using test::ScriptedPrompter;

class MainWindowTest : public ::testing::Test {
 protected:
  std::unique_ptr<MainWindow> makeWindow() {
    const MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
    auto window = std::make_unique<MainWindow>(options);
    window->document()->load(OccupancyGrid(60, 40), {5.5, 35.5}, {55.5, 5.5}, "fake", {}, {});
    window->resize(900, 700);
    window->show();
    return window;
  }
  QString file(const QString& name) const { return QDir(m_dir.path()).filePath(name); }

  QTemporaryDir m_dir;
  ScriptedPrompter m_prompter;
};

// Issue #11: the application plans for the robot its Tracking panel simulates and its link drives.
TEST_F(MainWindowTest, TheDefaultRobotIsThePioneer3dx) {
  const MainWindow window(test::windowOptions(m_prompter, m_dir.path()));
  ASSERT_EQ(window.document()->plannerName(), "bulldozer");
  EXPECT_EQ(window.document()->parameters().raw("robot-radius").value_or(""), "0.25");
  EXPECT_EQ(window.document()->parameters().raw("clearance").value_or(""), "0.1");
}

TEST_F(MainWindowTest, DraggingTheGoalRePlansInLiveMode) {
  auto window = makeWindow();
  ASSERT_TRUE(window->liveMode());
  QSignalSpy spy(window->planController(), &PlanController::resultReady);
  MapCanvas* canvas = window->canvas();
  const QPoint from = canvas->mapToWidget(window->document()->goal()).toPoint();
  const QPoint to = canvas->mapToWidget({30.5, 20.5}).toPoint();
  QTest::mousePress(canvas, Qt::LeftButton, {}, from);
  QTest::mouseMove(canvas, (from + to) / 2);
  QTest::mouseMove(canvas, to);
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
  EXPECT_EQ(window->document()->goal(), (Point2{30.5, 20.5}));
  // Wait until the plan of the final goal arrives (earlier ones may arrive first or be dropped).
  for (int i = 0; i < 50; ++i) {
    if (!spy.isEmpty() && spy.last().at(0).value<PlanResponse>().problem.goal == Point2{30.5, 20.5})
      break;
    spy.wait(100);
  }
  ASSERT_FALSE(spy.isEmpty());
  const auto response = spy.last().at(0).value<PlanResponse>();
  EXPECT_EQ(response.problem.goal, (Point2{30.5, 20.5}));
  EXPECT_TRUE(response.result.ok());
  ASSERT_TRUE(window->planSession()->current().has_value());
  EXPECT_EQ(window->planSession()->current()->result.path.back(), (Point2{30.5, 20.5}));
}

TEST_F(MainWindowTest, AFailedPlanSaysWhyOnTheCanvas) {
  auto window = makeWindow();
  QSignalSpy spy(window->planController(), &PlanController::resultReady);
  window->document()->paintCells({{5, 35}}, CellState::Occupied, window->document()->beginStroke());
  for (int i = 0; i < 50 && (spy.isEmpty() || spy.last().at(0).value<PlanResponse>().result.ok());
       ++i)
    spy.wait(100);
  ASSERT_TRUE(window->planSession()->current().has_value());
  EXPECT_EQ(window->planSession()->current()->result.status, PlanStatus::StartInvalid);
  // The canvas draws the reason in a red box: look for its colour near the top centre.
  const QImage image = window->canvas()->grab().toImage();
  bool red = false;
  for (int y = 0; y < 60 && !red; ++y)
    for (int x = image.width() / 3; x < 2 * image.width() / 3 && !red; ++x) {
      const QColor c = image.pixelColor(x, y);
      red = c.red() > 150 && c.green() < 80 && c.blue() < 80;
    }
  EXPECT_TRUE(red);
}

}  // namespace
}  // namespace bd

namespace bd {
namespace {

TEST_F(MainWindowTest, LiveModeTurnsOffForLargeMapsAndF5StillPlans) {
  MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
  options.liveMaxCells = 50 * 50;
  MainWindow window(options);
  window.document()->load(OccupancyGrid(40, 40), {1.5, 1.5}, {38.5, 38.5}, "fake", {}, {});
  EXPECT_TRUE(window.liveMode());
  QSignalSpy spy(window.planController(), &PlanController::resultReady);
  window.document()->load(OccupancyGrid(60, 60), {1.5, 1.5}, {58.5, 58.5}, "fake", {}, {});
  EXPECT_FALSE(window.liveMode());
  ASSERT_TRUE(spy.wait(5000));  // the plan shown when a map is opened
  while (window.planController()->isBusy())
    spy.wait(100);
  spy.clear();
  window.planSession()->editStarted();  // a drag: no live re-plan during it
  window.document()->moveGoal({30.5, 30.5}, window.document()->beginStroke());
  EXPECT_FALSE(spy.wait(200));
  window.plan();
  ASSERT_TRUE(spy.wait(5000));
  EXPECT_EQ(spy.last().at(0).value<PlanResponse>().problem.goal, (Point2{30.5, 30.5}));
}

TEST_F(MainWindowTest, EveryToolHasItsShortcut) {
  auto window = makeWindow();
  const std::pair<const char*, Qt::Key> expected[] = {
      {"brush", Qt::Key_B},     {"eraser", Qt::Key_E},  {"line", Qt::Key_L},
      {"rectangle", Qt::Key_R}, {"ellipse", Qt::Key_O}, {"polygon", Qt::Key_P},
      {"bucket", Qt::Key_F},    {"start", Qt::Key_S},   {"goal", Qt::Key_G}};
  for (const auto& [id, key] : expected) {
    AbstractTool* tool = window->toolById(QString::fromLatin1(id));
    ASSERT_NE(tool, nullptr) << id;
    EXPECT_EQ(tool->shortcut(), QKeySequence(key)) << id;
    window->selectTool(QString::fromLatin1(id));
    EXPECT_EQ(window->canvas()->tool(), tool) << id;
  }
}

}  // namespace
}  // namespace bd
