// SPDX-License-Identifier: MIT
// Issue #26: the Robot panel in the window: the Emergency Stop in view at any width and in every
// language, View > Robot brings the panel to the front, and the robot's marks on the canvas (its
// pose, trail and current waypoint) go with the link and with the map.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenuBar>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/robot/robot_panel.h"

namespace bd {
namespace {

class RobotWindowTest : public test::WindowTest {
 protected:
  void TearDown() override {
    setLanguage(QStringLiteral("en"));
    QApplication::processEvents();
  }
};

// The button is shown, lies wholly inside the window, and sits in no toolbar (whose overflow menu
// a narrow window's last buttons go into).
void expectInView(const MainWindow& window, const QString& where) {
  auto* button = window.findChild<QToolButton*>(QStringLiteral("emergencyToolButton"));
  ASSERT_NE(button, nullptr) << where.toStdString();
  EXPECT_EQ(button->defaultAction(), window.robotPanel()->emergencyStopAction());
  EXPECT_TRUE(button->isVisible()) << where.toStdString();
  const QRect inWindow(button->mapTo(&window, QPoint(0, 0)), button->size());
  EXPECT_TRUE(window.rect().contains(inWindow))
      << where.toStdString() << ": the button at " << inWindow.x() << "," << inWindow.y() << " "
      << inWindow.width() << "x" << inWindow.height() << " in a window " << window.width();
  EXPECT_GT(button->width(), button->fontMetrics().horizontalAdvance(QStringLiteral("Stop")));
  for (const QWidget* w = button; w; w = w->parentWidget())
    EXPECT_EQ(qobject_cast<const QToolBar*>(w), nullptr) << where.toStdString();
}

TEST_F(RobotWindowTest, EmergencyStopStaysInViewAt1024PxInGermanAndArabic) {
  for (const QString code : {"en", "de", "ar"}) {
    setLanguage(code);
    auto window = makeWindow();
    window->resize(1024, 768);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    EXPECT_LE(window->width(), 1024) << code.toStdString();
    expectInView(*window, code + QStringLiteral(" 1024 px"));
    // The Robot dock open beside it, and a narrower window still.
    window->findChild<QDockWidget*>(QStringLiteral("robotDock"))->show();
    window->resize(800, 600);
    QApplication::processEvents();
    expectInView(*window, code + QStringLiteral(" 800 px, the dock open"));
  }
}

TEST_F(RobotWindowTest, ViewRobotBringsThePanelToTheFront) {
  auto window = makeWindow();
  window->resize(1400, 900);
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  auto* dock = window->findChild<QDockWidget*>(QStringLiteral("robotDock"));
  ASSERT_NE(dock, nullptr);
  ASSERT_FALSE(window->robotPanel()->isVisible());
  ASSERT_FALSE(window->parametersPanel()->visibleRegion().isEmpty());
  dock->toggleViewAction()->trigger();  // View > Robot
  QApplication::processEvents();
  EXPECT_TRUE(window->robotPanel()->isVisible());
  EXPECT_FALSE(window->robotPanel()->visibleRegion().isEmpty());
  // A dock behind another's tab keeps isVisible() but has nothing on the screen.
  EXPECT_TRUE(window->parametersPanel()->visibleRegion().isEmpty())
      << "the panel opened behind Parameters";
}

TEST_F(RobotWindowTest, TheRobotsMarksGoWithTheLinkAndWithTheMap) {
  auto window = makeWindow();
  MapDocument* document = window->document();
  document->newMap(100, 80, 0.05);  // 5 m x 4 m: one metre is 20 pixels
  MapCanvas* canvas = window->canvas();
  RobotPanel* panel = window->robotPanel();
  const Path sent{{10.5, 10.5}, {50.5, 10.5}, {50.5, 60.5}};
  auto drive = [&] {
    canvas->setMissionPath(sent);
    emit panel->missionCurrentChanged(1);
    const Point2 a = document->map().toWorld({10.5, 10.5});
    for (int i = 0; i < 10; ++i)
      emit panel->poseChanged(Pose2{a.x + 0.05 * i, a.y, 0.0});
  };
  drive();
  ASSERT_EQ(canvas->missionCurrent(), 1);
  ASSERT_EQ(canvas->trail().size(), 10u);
  ASSERT_TRUE(canvas->trailBreaks().empty());
  // A jump of 2 m between two reports (10 Hz): a restart or a relocalisation, not a drive.
  const Point2 far = document->map().toWorld({70.5, 50.5});
  emit panel->poseChanged(Pose2{far.x, far.y, 0.0});
  EXPECT_EQ(canvas->trailBreaks(), (std::vector<std::size_t>{10}));

  emit panel->linkStateChanged(LinkState::Disconnected);
  EXPECT_EQ(canvas->missionCurrent(), -1) << "the ring stays after the disconnect";
  EXPECT_FALSE(canvas->robotPose().has_value());
  emit panel->linkStateChanged(LinkState::Online);  // connected again: the trail goes on apart
  emit panel->poseChanged(Pose2{far.x + 0.1, far.y, 0.0});
  EXPECT_EQ(canvas->trailBreaks().size(), 2u);

  drive();
  ASSERT_EQ(canvas->missionCurrent(), 1);
  document->newMap(60, 60, 0.05);  // another map: the old one's marks go
  EXPECT_EQ(canvas->missionCurrent(), -1);
  EXPECT_TRUE(canvas->trail().empty());
  EXPECT_EQ(panel->uploadText(), QStringLiteral("No path sent"));
}

}  // namespace
}  // namespace bd
