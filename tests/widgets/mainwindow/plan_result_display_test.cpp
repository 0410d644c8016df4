// SPDX-License-Identifier: MIT
// Issue #26: how the window says a plan's result. The status bar's summary is short enough to fit
// (it cut "...wanted ("), the details in its tooltip; a plan too narrow for the robot rings the
// narrowest passage, says the width the robot needs in the banner and offers the fixes there as
// buttons, each an undoable robot change; map3, made for the point robot, opens with it and plans.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <cstdlib>

#include "planner/core/robot_footprint.h"
#include "tests/support/build_tree_qt.h"
#include "tests/widgets/fake_planner.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"
#include "widgets/planning/plan_summary.h"

namespace bd {
namespace {

// The fake's straight line, with a robot: TooNarrow (the passage at (50.5, 30.5), 6 px wide) for
// a robot-radius above 0.14 m; a success says its clearance at length, as Bulldozer does.
class NarrowFake : public Planner {
 public:
  std::string name() const override { return "narrow"; }
  std::string description() const override { return "fake with a robot"; }
  ParameterSpecs parameters() const override {
    return {{"robot-radius", ParameterSpec::Type::Double, 0, 100, "0", {}, "radius"},
            {"clearance", ParameterSpec::Type::Double, 0, 100, "0", {}, "clearance"}};
  }
  Result solve(const Problem& problem, const StopCondition& stop) override {
    const double radius = robotFootprint(problem.parameters).radius;
    if (radius > 0.14) {
      Result r;
      r.status = PlanStatus::TooNarrow;
      r.narrowest = NarrowPassage{{50.5, 30.5}, 6.0};
      r.message = "too narrow for the robot: the narrowest passage on the way is 0.300 m wide";
      return r;
    }
    Result r = test::FakePlanner().solve(problem, stop);
    r.totalMs = 12.3456;
    r.message = "a long sentence of the planner's own, with its numbers 1, 2, 3 and more of them";
    r.diagnostics = {{"min_clearance_px", 14.2},
                     {"wanted_clearance_px", 7.0},
                     {"clearance_met", 1.0},
                     {"min_clearance_x", 71.6},
                     {"min_clearance_y", 24.9}};
    return r;
  }
};

class PlanResultDisplayTest : public ::testing::Test {
 protected:
  MainWindow::Options options() {
    MainWindow::Options o = test::windowOptions(m_prompter, m_dir.path());
    o.plannerFactory = [](const std::string&) { return std::make_unique<NarrowFake>(); };
    return o;
  }
  void waitShown(MainWindow& window) {
    QSignalSpy shown(&window, &MainWindow::planShown);
    while (window.planController()->isBusy() || window.planSession()->isStale() ||
           !window.planSession()->current())
      ASSERT_TRUE(shown.wait(10000));
  }
  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
};

TEST_F(PlanResultDisplayTest, TheStatusBarSummaryFitsAndTheDetailsAreInItsTooltip) {  // #26
  MainWindow window(options());
  window.resize(1024, 768);
  window.show();
  window.document()->load(OccupancyGrid(100, 100), {5.5, 95.5}, {95.5, 5.5}, "narrow",
                          {{"robot-radius", "0.1"}}, {});
  waitShown(window);
  ASSERT_TRUE(window.planSession()->current()->result.ok());
  MapCanvas* canvas = window.canvas();
  QTest::mouseMove(canvas, canvas->mapToWidget({50.5, 50.5}).toPoint());  // the cursor read-out
  QApplication::processEvents();
  auto* label = window.statusBar()->findChild<QLabel*>(QStringLiteral("planStatus"));
  ASSERT_NE(label, nullptr);
  EXPECT_FALSE(label->text().contains(QStringLiteral("wanted"))) << label->text().toStdString();
  EXPECT_LE(label->text().size(), 40) << label->text().toStdString();
  EXPECT_GE(label->width(), label->sizeHint().width()) << label->text().toStdString();
  EXPECT_TRUE(label->toolTip().contains(QStringLiteral("wanted")))
      << label->toolTip().toStdString();
  EXPECT_TRUE(label->toolTip().contains(QStringLiteral("a long sentence")));
}

TEST_F(PlanResultDisplayTest, TooNarrowRingsThePassageSaysTheWidthNeededAndOffersTheFixes) {  // #26
  MainWindow window(options());
  window.resize(1024, 768);
  window.show();
  MapDocument* doc = window.document();
  doc->load(OccupancyGrid(100, 100), {5.5, 95.5}, {95.5, 5.5}, "narrow",
            {{"robot-radius", "0.25"}, {"clearance", "0.1"}}, {});
  waitShown(window);
  const PlanResponse& plan = *window.planSession()->current();
  ASSERT_EQ(plan.result.status, PlanStatus::TooNarrow);
  EXPECT_TRUE(failureText(plan).contains(QStringLiteral("needs 0.500 m")))
      << failureText(plan).toStdString();
  auto* label = window.statusBar()->findChild<QLabel*>(QStringLiteral("planStatus"));
  EXPECT_TRUE(label->text().contains(QStringLiteral("needs 0.500 m")))
      << label->text().toStdString();

  // The passage ringed in orange on the canvas.
  MapCanvas* canvas = window.canvas();
  const QImage image = canvas->grab().toImage();
  const QPoint c = canvas->mapToWidget({50.5, 30.5}).toPoint();
  int ring = 0;
  for (int y = c.y() - 40; y <= c.y() + 40; ++y)
    for (int x = c.x() - 40; x <= c.x() + 40; ++x) {
      const QRgb p = image.pixel(x, y);
      ring += std::abs(qRed(p) - 240) + std::abs(qGreen(p) - 90) + std::abs(qBlue(p)) < 60;
    }
  EXPECT_GT(ring, 30);

  // The fixes as buttons under the banner: the point robot, and one that passes (0.12 m).
  QWidget* bar = canvas->bannerBar();
  ASSERT_NE(bar, nullptr);
  EXPECT_TRUE(bar->isVisible());
  const auto buttons = bar->findChildren<QToolButton*>();
  ASSERT_EQ(buttons.size(), 2);
  EXPECT_EQ(buttons[0]->text(), QStringLiteral("Robot: Point"));
  EXPECT_TRUE(buttons[1]->text().contains(QStringLiteral("0.12")))
      << buttons[1]->text().toStdString();
  const int steps = doc->undoStack()->count();
  QTest::mouseClick(buttons[0], Qt::LeftButton);
  EXPECT_EQ(doc->undoStack()->count(), steps + 1);
  EXPECT_EQ(robotFootprint(doc->parameters()).radius, 0.0);
  EXPECT_TRUE(canvas->isPlanStale());
  EXPECT_FALSE(bar->isVisible());  // the fixes of a map that changed
  waitShown(window);
  EXPECT_TRUE(window.planSession()->current()->result.ok());

  doc->undoStack()->undo();  // the Pioneer again: too narrow again
  waitShown(window);
  ASSERT_EQ(window.planSession()->current()->result.status, PlanStatus::TooNarrow);
  bar = canvas->bannerBar();
  ASSERT_NE(bar, nullptr);
  QTest::mouseClick(bar->findChildren<QToolButton*>().at(1), Qt::LeftButton);
  EXPECT_DOUBLE_EQ(robotFootprint(doc->parameters()).radius, 0.12);
  EXPECT_DOUBLE_EQ(robotFootprint(doc->parameters()).clearance, 0.1);  // kept
  waitShown(window);
  EXPECT_TRUE(window.planSession()->current()->result.ok());
  EXPECT_FALSE(canvas->bannerBar() && canvas->bannerBar()->isVisible());
}

TEST_F(PlanResultDisplayTest, Map3OpensWithThePointRobotItIsMadeForAndPlans) {  // #26
  MainWindow::Options o = test::windowOptions(m_prompter, m_dir.path());
  o.plannerFactory = {};  // the registry's Bulldozer, with the window's Pioneer 3-DX
  MainWindow window(o);
  ASSERT_GT(robotFootprint(window.document()->parameters()).radius, 0.0);
  ASSERT_TRUE(window.openFile(test::qSourcePath("maps/map3.yaml")))
      << m_prompter.errors.join('\n').toStdString();
  EXPECT_EQ(robotFootprint(window.document()->parameters()).radius, 0.0);
  waitShown(window);
  EXPECT_TRUE(window.planSession()->current()->result.ok())
      << window.planSession()->current()->result.message;
  // map4 names no robot: the one in use stays.
  ASSERT_TRUE(window.openFile(test::qSourcePath("maps/map4.yaml")));
  EXPECT_EQ(robotFootprint(window.document()->parameters()).radius, 0.0);
}

}  // namespace
}  // namespace bd
