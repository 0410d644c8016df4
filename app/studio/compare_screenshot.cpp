// SPDX-License-Identifier: MIT
#include "app/studio/compare_screenshot.h"

#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "widgets/compare/compare_panel.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {

bool runCompareForScreenshot(MainWindow& window, int timeoutMs) {
  auto* panel = window.findChild<ComparePanel*>();
  if (!panel) {
    std::fprintf(stderr, "bulldozer-studio: the window has no Compare dock\n");
    return false;
  }
  QEventLoop loop;
  bool done = false;
  QObject::connect(panel, &ComparePanel::runFinished, &loop, [&] {
    done = true;
    loop.quit();
  });
  if (!panel->run()) {
    std::fprintf(stderr, "bulldozer-studio: cannot compare: %s\n",
                 qPrintable(panel->statusText()));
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
