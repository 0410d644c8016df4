// SPDX-License-Identifier: MIT
// #26: the stepper's keys stopped once a plot or the 3-D view had the focus, and the warehouse's
// 9,151 steps had no way to jump. The keys work wherever the focus is in the Fill panel; PgUp /
// PgDown jump by phase, Ctrl+Left / Ctrl+Right by block (past a search's rounds).
#include <gtest/gtest.h>

#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include "tests/support/construction_fixture.h"
#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {
namespace {

// The plot inside a view (QCustomPlot's header is the widgets library's own).
QWidget* plotOf(QWidget* view) {
  for (QWidget* w : view->findChildren<QWidget*>())
    if (QByteArray(w->metaObject()->className()) == "QCustomPlot")
      return w;
  return nullptr;
}

TEST(StepperKeys, WorkWhileAPlotOrTheTabBarHasTheFocus) {
  const FillScene scene = testing::uSceneWithConstruction();
  FillExplorer explorer;
  explorer.resize(900, 700);
  explorer.setScene(scene);
  explorer.show();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&explorer));
  ASSERT_TRUE(explorer.showTab(QStringLiteral("field2d")));
  QWidget* plot = plotOf(explorer.fieldView2D());
  ASSERT_NE(plot, nullptr);
  plot->setFocus();
  ASSERT_TRUE(plot->hasFocus());
  FillStepper* stepper = explorer.stepper();
  QTest::keyClick(plot, Qt::Key_Right);
  EXPECT_EQ(stepper->step(), 1);
  QTest::keyClick(plot, Qt::Key_End);
  EXPECT_EQ(stepper->step(), stepper->stepCount());
  QTest::keyClick(plot, Qt::Key_Left);
  EXPECT_EQ(stepper->step(), stepper->stepCount() - 1);
  QTest::keyClick(plot, Qt::Key_Home);
  EXPECT_EQ(stepper->step(), 0);
  // The tab bar keeps its tab: the arrows step.
  QTabBar* bar = explorer.tabs()->tabBar();
  bar->setFocus();
  const int tab = explorer.tabs()->currentIndex();
  QTest::keyClick(bar, Qt::Key_Right);
  EXPECT_EQ(stepper->step(), 1);
  EXPECT_EQ(explorer.tabs()->currentIndex(), tab);
  // A text field keeps its own keys: Home moves its cursor, the step stays.
  auto* speed = stepper->findChild<QSpinBox*>();
  ASSERT_NE(speed, nullptr);
  speed->setFocus();
  QTest::keyClick(speed, Qt::Key_Home);
  EXPECT_EQ(stepper->step(), 1);
}

TEST(StepperKeys, PageKeysJumpByPhaseAndCtrlArrowsByBlock) {
  const FillScene scene = testing::uSceneWithConstruction();
  FillExplorer explorer;
  explorer.resize(900, 700);
  explorer.setScene(scene);
  explorer.show();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&explorer));
  FillStepper* stepper = explorer.stepper();
  QWidget* plot = plotOf(explorer.fieldView2D());
  ASSERT_NE(plot, nullptr);
  explorer.showTab(QStringLiteral("field2d"));
  plot->setFocus();
  auto stage = [&] { return stepper->constructionStep(); };
  QTest::keyClick(plot, Qt::Key_PageDown);  // the filled field: the fill's last step
  EXPECT_EQ(stepper->step(), stepper->fillStepCount());
  QTest::keyClick(plot, Qt::Key_PageDown);  // the descent
  ASSERT_TRUE(stage());
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Descent, 0, 0}));
  explorer.showTab(QStringLiteral("field2d"));  // the descent brought the Blocks tab forward
  plot->setFocus();
  QTest::keyClick(plot, Qt::Key_PageDown);  // the searches, block 1's round 0
  ASSERT_TRUE(stage());
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Search, 0, 0}));
  explorer.showTab(QStringLiteral("field2d"));
  plot->setFocus();
  QTest::keyClick(plot, Qt::Key_Right, Qt::ControlModifier);  // past its rounds: the next block
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Search, 1, 0}));
  QTest::keyClick(plot, Qt::Key_Right);
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Search, 1, 1}));
  QTest::keyClick(plot, Qt::Key_Left, Qt::ControlModifier);  // this block's first round
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Search, 1, 0}));
  QTest::keyClick(plot, Qt::Key_Left, Qt::ControlModifier);  // the previous block's
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Search, 0, 0}));
  QTest::keyClick(plot, Qt::Key_PageUp);  // back to the descent's start
  EXPECT_EQ(*stage(), (ConstructionStep{ConstructionStage::Descent, 0, 0}));
  // The stops, from the record: 0, the fill's end, each stage's first step, the last step.
  const int f = stepper->fillStepCount();
  EXPECT_EQ(stepper->phaseStops(),
            (std::vector<int>{0, f, f + 1, f + 4, f + 10, f + 12, stepper->stepCount()}));
}

}  // namespace
}  // namespace bd
