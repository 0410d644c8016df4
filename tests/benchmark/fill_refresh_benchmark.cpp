// SPDX-License-Identifier: MIT
// Benchmark, not a test (BENCHMARKS.md, "Fill dock refresh"): plans FILE once with the Bulldozer
// planner, then times what the Fill dock does with the plan: the scene made from the plan
// (fillSceneOf) and the explorer shown with it (its three views, replots included), median of
// --runs, and the process's peak memory. Offscreen, so the 3-D view is its label:
//   QT_QPA_PLATFORM=offscreen build/tests/fill_refresh_benchmark maps/warehouse.yaml
#include <sys/resource.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTabWidget>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <vector>

#include "planner/map/map_io.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/planning/plan_worker.h"

namespace {

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double peakMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  const QStringList args = QApplication::arguments();
  if (args.size() < 2) {
    std::fprintf(stderr, "usage: fill_refresh_benchmark FILE [RUNS]\n");
    return 1;
  }
  const int runs = args.size() > 2 ? std::max(1, args[2].toInt()) : 5;
  bd::PlanResponse plan;
  try {
    bd::LoadedMap loaded = bd::loadMap(args[1].toStdString());
    if (!loaded.goal || !loaded.start)
      throw std::runtime_error("the map file has no start or goal");
    plan.problem.map = std::make_shared<const bd::OccupancyGrid>(std::move(loaded.grid));
    plan.problem.start = *loaded.start;
    plan.problem.goal = *loaded.goal;
    plan.problem.parameters = loaded.parameters;
    bd::BulldozerPlanner planner;
    plan.result = planner.solve(plan.problem, bd::StopCondition());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fill_refresh_benchmark: %s\n", e.what());
    return 1;
  }
  const double afterPlan = peakMb();
  bd::FillExplorer explorer;
  explorer.resize(900, 700);
  explorer.tabs()->setCurrentIndex(1);  // the 2-D heat map, the costly one
  explorer.show();
  QApplication::processEvents();
  std::vector<double> sceneMs, showMs;
  for (int i = 0; i < runs; ++i) {
    QElapsedTimer clock;
    clock.start();
    const bd::FillScene scene = bd::fillSceneOf(plan);
    sceneMs.push_back(clock.nsecsElapsed() / 1e6);
    clock.restart();
    explorer.setScene(scene);
    QApplication::processEvents();  // the queued replots
    showMs.push_back(clock.nsecsElapsed() / 1e6);
  }
  const bd::OccupancyGrid& map = *plan.problem.map;
  std::printf("%s: %dx%d, %d blocks, %zu fill steps, %d runs\n", qPrintable(args[1]), map.width(),
              map.height(), plan.result.artifacts->blocks.count(), plan.result.artifacts->fill.trace.size(), runs);
  std::printf("scene (fillSceneOf)   median %8.1f ms\n", medianOf(sceneMs));
  std::printf("explorer.setScene     median %8.1f ms\n", medianOf(showMs));
  std::printf("refresh total         median %8.1f ms\n", medianOf(sceneMs) + medianOf(showMs));
  std::printf("peak RSS after the plan %.0f MB, after the refreshes %.0f MB\n", afterPlan,
              peakMb());
  return 0;
}
