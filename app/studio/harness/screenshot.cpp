// SPDX-License-Identifier: MIT
#include "app/studio/harness/screenshot.h"

#include <QDockWidget>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "app/studio/harness/animation_shot.h"
#include "app/studio/harness/compare_screenshot.h"
#include "app/studio/harness/dock_screenshot.h"
#include "app/studio/harness/robot_screenshot.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"

namespace bd {

namespace {

// The offscreen platform's notices that it cannot do what a window manager does ("This plugin
// does not support raise()"): they say nothing about the export, whose errors are one line.
QtMessageHandler standardHandler = nullptr;

void dropWindowManagerNotices(QtMsgType type, const QMessageLogContext& context,
                              const QString& message) {
  if (message.startsWith(QLatin1String("This plugin does not support")))
    return;
  if (standardHandler) {
    standardHandler(type, context, message);
  } else {
    std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
  }
}

// Waits until the window shows the newest plan (or `timeoutMs` passes).
void waitForPlan(MainWindow& window) {
  QEventLoop loop;
  QTimer timeout;
  timeout.setSingleShot(true);
  QObject::connect(&timeout, &QTimer::timeout, &loop, &QEventLoop::quit);
  QObject::connect(&window, &MainWindow::planShown, &loop, [&] {
    if (!window.planController()->isBusy())
      loop.quit();
  });
  window.plan();
  timeout.start(30000);
  loop.exec();
}

// Saves a grab of the window, once the last repaint and the docks that follow the plan after a
// short debounce have landed.
int grabWindow(MainWindow& window, const QString& out) {
  QEventLoop loop;
  QTimer::singleShot(600, &loop, &QEventLoop::quit);
  loop.exec();
  if (!window.grab().save(out)) {
    std::fprintf(stderr, "bulldozer-studio: cannot write the screenshot %s\n", qPrintable(out));
    return 1;
  }
  return 0;
}

}  // namespace

int takeScreenshot(MainWindow& window, const ScreenshotRequest& request) {
  const QStringList wh = request.size.split('x');
  window.resize(wh.value(0).toInt() > 0 ? wh.value(0).toInt() : 1400,
                wh.value(1).toInt() > 0 ? wh.value(1).toInt() : 900);
  DockShot dockShot;
  std::optional<AnimationRequest> animation;
  if (request.animation || request.steps || request.fps) {
    QString problem;
    AnimationRequest parsed;
    if (!parseAnimationShot(request, &parsed, &problem)) {
      std::fprintf(stderr, "bulldozer-studio: %s\n", qPrintable(problem));
      return 1;
    }
    animation = parsed;
    standardHandler = qInstallMessageHandler(dropWindowManagerNotices);
  }
  if (request.dock || request.tab || request.step || animation) {
    QString problem;
    const QString tab = animation ? animation->tab : request.tab.value_or(QString());
    if (!parseDockShot(request.dock.value_or(QString()), tab, request.step.has_value(),
                       request.step.value_or(QString()), &dockShot, &problem) ||
        !showDockForScreenshot(window, dockShot, window.width(), window.height(), &problem)) {
      std::fprintf(stderr, "bulldozer-studio: %s\n", qPrintable(problem));
      return 1;
    }
    // The Robot panel's log needs the column's height: History makes room for it.
    auto* history = window.findChild<QDockWidget*>(QStringLiteral("historyDock"));
    if (request.dock == QLatin1String("robot") && history)
      history->hide();
  }
  window.show();
  waitForPlan(window);
  if (request.dock == QLatin1String("compare") && !runCompareForScreenshot(window))
    return 1;
  if (animation)
    return exportDockAnimation(window, *animation);
  if (dockShot.viewOnly())
    return grabDockView(window, dockShot, request.out);
  const bool drove = !request.link || driveRobotForScreenshot(window, *request.link, 3000);
  const int grabbed = grabWindow(window, request.out);
  return grabbed != 0 ? grabbed : drove ? 0 : 2;
}

}  // namespace bd
