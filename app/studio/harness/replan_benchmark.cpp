// SPDX-License-Identifier: MIT
#include "app/studio/harness/replan_benchmark.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QObject>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"

namespace bd {

int measureReplans(MainWindow& window, double seconds) {
  MapDocument* doc = window.document();
  const OccupancyGrid& map = doc->map();
  // Goals: free pixel centres on a ring around the map's centre, as a user dragging the goal.
  std::vector<Point2> goals;
  const double cx = map.width() / 2.0, cy = map.height() / 2.0,
               r = 0.35 * std::min(map.width(), map.height());
  for (int i = 0; i < 720; ++i) {
    const double a = i * 3.14159265358979 / 360;
    const Point2 p = centreOf(cellOf({cx + r * std::cos(a), cy + r * std::sin(a)}));
    if (map.isFree(p) && (goals.empty() || !(goals.back() == p)))
      goals.push_back(p);
  }
  if (goals.size() < 2) {
    std::fprintf(stderr, "bulldozer-studio: no free cell on the measuring ring\n");
    return 1;
  }
  window.setLiveMode(true);
  PlanController* controller = window.planController();
  QEventLoop loop;
  std::vector<double> latencies;
  int ok = 0;
  std::size_t next = 0;
  QElapsedTimer total, one;
  const int drag = doc->beginStroke();
  auto step = [&] {
    one.start();
    doc->moveGoal(goals[next++ % goals.size()], drag);  // live mode re-plans on this signal
  };
  QObject::connect(controller, &PlanController::resultReady, &loop,
                   [&](const PlanResponse& response) {
                     latencies.push_back(one.nsecsElapsed() / 1e6);
                     ok += response.result.ok();
                     if (total.elapsed() >= seconds * 1000)
                       loop.quit();
                     else
                       step();
                   });
  total.start();
  step();
  loop.exec();
  const double elapsed = total.nsecsElapsed() / 1e9;
  std::sort(latencies.begin(), latencies.end());
  std::printf(
      "%s (%d x %d), planner %s: %zu re-plans in %.2f s = %.0f re-plans/s through the GUI "
      "worker; median %.3f ms, 95th percentile %.3f ms from goal move to result shown; %d "
      "succeeded\n",
      qPrintable(doc->filePath()), map.width(), map.height(), doc->plannerName().c_str(),
      latencies.size(), elapsed, latencies.size() / elapsed, latencies[latencies.size() / 2],
      latencies[latencies.size() * 95 / 100], ok);
  return 0;
}

}  // namespace bd
