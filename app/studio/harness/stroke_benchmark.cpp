// SPDX-License-Identifier: MIT
#include "app/studio/harness/stroke_benchmark.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QWindow>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_session.h"

namespace bd {

namespace {

void sendMouse(QWidget* target, QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent event(type, pos, target->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(target, &event);
}

// The GUI thread's CPU time: on a shared, loaded machine the wall time also counts other processes.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

}  // namespace

int measureStrokes(MainWindow& window, double seconds, double openMs) {
  MapCanvas* canvas = window.canvas();
  const OccupancyGrid& map = window.document()->map();
  QElapsedTimer clock;
  clock.start();
  // The first frame of the opened map (once the window is on screen), then the opening plan.
  while (!(window.windowHandle() && window.windowHandle()->isExposed()) && clock.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  QApplication::processEvents();  // the first paint: the map image and the inflation overlay
  const double shownMs = clock.nsecsElapsed() / 1e6;
  clock.start();
  canvas->repaint();
  const double firstPaintMs = clock.nsecsElapsed() / 1e6;
  clock.start();
  while (!window.planSession()->current() && clock.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::WaitForMoreEvents, 10);
  const double planShownMs = clock.nsecsElapsed() / 1e6;
  clock.start();
  QApplication::processEvents();
  const double afterPlanMs = clock.nsecsElapsed() / 1e6;
  canvas->actualSize();  // 100%, around the widget's centre
  window.selectTool(QStringLiteral("brush"));
  window.setBrushSize(3);
  canvas->repaint();

  // A brush dragged around a circle of 250 widget px, 3 px per mouse event, as long as asked.
  const QPointF centre(canvas->width() / 2.0, canvas->height() / 2.0);
  const double radius = std::min(250.0, 0.4 * std::min(canvas->width(), canvas->height()));
  auto at = [&](int i) {
    const double a = i * 3.0 / radius;
    return centre + QPointF(radius * std::cos(a), radius * std::sin(a));
  };
  std::vector<double> strokeMs, repaintMs, repaintCpuMs;
  sendMouse(canvas, QEvent::MouseButtonPress, at(0), Qt::LeftButton);
  QElapsedTimer total, one;
  total.start();
  for (int i = 1; total.elapsed() < seconds * 1000; ++i) {
    one.start();
    sendMouse(canvas, QEvent::MouseMove, at(i), Qt::LeftButton);
    strokeMs.push_back(one.nsecsElapsed() / 1e6);
    one.start();
    const double cpu = threadCpuMs();
    canvas->repaint();
    repaintMs.push_back(one.nsecsElapsed() / 1e6);
    repaintCpuMs.push_back(threadCpuMs() - cpu);
    QApplication::processEvents();  // what else the window does between two mouse events
  }
  const double elapsed = total.nsecsElapsed() / 1e9;
  sendMouse(canvas, QEvent::MouseButtonRelease, at(static_cast<int>(strokeMs.size())), Qt::NoButton);
  std::printf(
      "%s (%d x %d) at %.0f%% zoom, canvas %d x %d: opened in %.0f ms, shown %.0f ms later, a "
      "repaint then %.0f ms, the opening plan shown %.0f ms later (then %.0f ms of GUI work); "
      "brush stroke: %zu mouse moves in %.2f s = %.0f moves/s, each with a repaint; median %.2f "
      "ms stroke + %.2f ms repaint (%.0f repaints/s), 95th percentile %.2f + %.2f ms; repaint "
      "CPU time of the GUI thread median %.2f ms (%.0f repaints/s)\n",
      qPrintable(window.document()->filePath()), map.width(), map.height(), canvas->zoom() * 100,
      canvas->width(), canvas->height(), openMs, shownMs, firstPaintMs, planShownMs, afterPlanMs,
      strokeMs.size(), elapsed,
      strokeMs.size() / elapsed, percentile(strokeMs, 0.5), percentile(repaintMs, 0.5),
      1000.0 / std::max(1e-6, percentile(repaintMs, 0.5)), percentile(strokeMs, 0.95),
      percentile(repaintMs, 0.95), percentile(repaintCpuMs, 0.5),
      1000.0 / std::max(1e-6, percentile(repaintCpuMs, 0.5)));
  return 0;
}

}  // namespace bd
