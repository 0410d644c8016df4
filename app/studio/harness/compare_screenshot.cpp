// SPDX-License-Identifier: MIT
#include "app/studio/harness/compare_screenshot.h"

#include <QComboBox>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "widgets/compare/compare_panel.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {

namespace {

// The paper compares the planners for a point robot; the application's default robot (a Pioneer
// 3-DX, 0.5 m across) does not fit through map 3's 0.3 m gaps. One undoable edit, as the
// Parameters panel's Robot selector makes it.
void choosePointRobot(MainWindow& window) {
  MapDocument* document = window.document();
  const auto planner = makePlanner(document->plannerName());
  auto* selector = window.findChild<QComboBox*>(QStringLiteral("robotSelector"));
  if (!planner || !selector || selector->findData(QStringLiteral("point")) < 0)
    return;
  ParameterSet parameters = document->parameters();
  applyRobot(RobotProfile{}, planner->parameters(), parameters);
  if (parameters == document->parameters())
    return;
  document->changeRobot(parameters);
}

}  // namespace

bool runCompareForScreenshot(MainWindow& window, int timeoutMs) {
  auto* panel = window.findChild<ComparePanel*>();
  if (!panel) {
    std::fprintf(stderr, "bulldozer-studio: the window has no Compare dock\n");
    return false;
  }
  choosePointRobot(window);
  QEventLoop loop;
  bool done = false;
  QObject::connect(panel, &ComparePanel::runFinished, &loop, [&] {
    done = true;
    loop.quit();
  });
  if (!panel->run()) {
    std::fprintf(stderr, "bulldozer-studio: cannot compare: %s\n", qPrintable(panel->statusText()));
    return false;
  }
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  loop.exec();
  if (!done) {
    panel->cancel();
    std::fprintf(stderr, "bulldozer-studio: the comparison did not finish in %d s\n",
                 timeoutMs / 1000);
  }
  return done;
}

}  // namespace bd
