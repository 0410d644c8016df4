// SPDX-License-Identifier: MIT
#include "app/studio/harness/dock_screenshot.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QStringList>
#include <QTimer>
#include <cstdio>
#include <limits>

#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/fieldview/fill_stepper.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {

namespace {

void pause(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

// "fill, tracking, ...": the docks the window has, for the error message.
QString dockNames(MainWindow& window) {
  QStringList names;
  for (const QDockWidget* d : window.findChildren<QDockWidget*>()) {
    QString name = d->objectName();
    if (name.endsWith(QLatin1String("Dock")))
      names << name.chopped(4);
  }
  return names.join(QStringLiteral(", "));
}

}  // namespace

bool parseDockShot(const QString& dock, const QString& tab, bool stepSet, const QString& step,
                   DockShot* shot, QString* error) {
  shot->dock = dock;
  shot->tab = tab;
  if (stepSet) {
    bool ok = step == QLatin1String("last");  // the stepper clamps it to its last step
    shot->step = ok ? std::numeric_limits<int>::max() : step.toInt(&ok);
    if (!ok || shot->step < 0) {
      *error = QStringLiteral("--step: '%1' is not a step number (0, 1, 2, ...)").arg(step);
      return false;
    }
  }
  if (!tab.isEmpty() && !FillExplorer::tabNames().contains(tab)) {
    *error = QStringLiteral("--tab: no tab '%1' (%2)")
                 .arg(tab, FillExplorer::tabNames().join(QStringLiteral(", ")));
    return false;
  }
  if (shot->viewOnly() && dock != QLatin1String("fill")) {
    *error = QStringLiteral("--tab and --step need --dock fill");
    return false;
  }
  return true;
}

bool showDockForScreenshot(MainWindow& window, const DockShot& shot, int width, int height,
                           QString* error) {
  auto* dock = window.findChild<QDockWidget*>(shot.dock + QStringLiteral("Dock"));
  if (!dock) {
    *error = QStringLiteral("--dock: no dock '%1' (%2)").arg(shot.dock, dockNames(window));
    return false;
  }
  if (shot.viewOnly()) {
    // The view alone, at the screenshot's size: a floating dock is a window of its own.
    dock->setFloating(true);
    dock->resize(width, height);
  }
  dock->show();
  dock->raise();
  return true;
}

FillExplorer* waitForFill(MainWindow& window, QString* error) {
  auto* dock = window.findChild<FillExplorerDock*>();
  if (!dock) {
    *error = QStringLiteral("--dock fill: the window has no Fill dock");
    return nullptr;
  }
  QElapsedTimer clock;
  clock.start();
  while (!dock->shownArtifacts() && clock.elapsed() < 20000)
    pause(50);  // the dock follows the plan after a short debounce
  if (!dock->shownArtifacts()) {
    *error = QStringLiteral("--dock fill: no Bulldozer fill to show");
    return nullptr;
  }
  return dock->explorer();
}

int grabDockView(MainWindow& window, const DockShot& shot, const QString& out) {
  QString problem;
  FillExplorer* explorer = waitForFill(window, &problem);
  if (!explorer) {
    std::fprintf(stderr, "bulldozer-studio: %s\n", qPrintable(problem));
    return 1;
  }
  FillStepper* stepper = explorer->stepper();
  // Steps beyond the fill's last are the path construction's (clamped to what the stepper has);
  // a construction step brings its tab forward, so the tab asked for is chosen after it.
  if (shot.step >= 0)
    stepper->setStep(std::min(shot.step, stepper->stepCount()));
  if (!shot.tab.isEmpty())
    explorer->showTab(shot.tab);
  pause(600);  // the queued replots, the 3-D surface's first frames
  const QImage image = explorer->grabCurrentView();
  if (image.isNull() || !image.save(out)) {
    std::fprintf(stderr, "bulldozer-studio: cannot write the screenshot %s\n", qPrintable(out));
    return 1;
  }
  return 0;
}

}  // namespace bd
