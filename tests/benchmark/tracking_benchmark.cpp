// SPDX-License-Identifier: MIT
// Tracking the planned paths (the paper's "Traceability" check): on maps/map1..4 the Bulldozer
// planner's path (A* when Bulldozer is not registered) is followed by the default P3-DX profile
// under Kanayama's controller. Counters are the tracking figures (metres, seconds), not speed:
// max_pos_m and final_pos_m are the maximum and final distance to the reference point of the
// moment, cross_track_m the maximum distance to the reference curve. Three conditions: no offset
// (the benchmark of issue 6), a 0.1 m / 0.1 m / 0.1 rad initial offset, and process noise of
// 0.02 m/s and 0.02 rad/s (seed 1), and (condition 3) the path planned for the P3-DX's footprint
// and clearance (issue #11), no offset. Results: BENCHMARKS.md, "Tracking".
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "planner/map/map_io.h"
#include "planner/registry/planner_registry.h"
#include "planner/tracking/track_path.h"
#include "tests/support/build_tree.h"

namespace {

using namespace bd;

struct PlannedMap {
  OccupancyGrid grid;
  Path path;
  std::string planner;
};

// `robot`: plan for the P3-DX's footprint and clearance (issue #11) instead of a point.
const PlannedMap& plannedMap(int index, bool robot = false) {
  static std::map<int, PlannedMap> cache;
  const int key = index + (robot ? 100 : 0);
  if (auto it = cache.find(key); it != cache.end())
    return it->second;
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/map" + std::to_string(index) + ".yaml");
  std::string name = "bulldozer";
  std::unique_ptr<Planner> planner = makePlanner(name);
  if (!planner) {
    name = "astar";
    planner = makePlanner(name);
  }
  Problem problem{std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, {}};
  if (robot)
    applyRobot(pioneer3dxProfile(), planner->parameters(), problem.parameters);
  const Result result = planner->solve(problem, StopCondition::never());
  return cache.emplace(key, PlannedMap{m.grid, result.ok() ? result.path : Path{}, name})
      .first->second;
}

void BM_Tracking(benchmark::State& state) {
  const PlannedMap& m = plannedMap(static_cast<int>(state.range(0)), state.range(1) == 3);
  if (m.path.size() < 2) {
    state.SkipWithError("the planner found no path");
    return;
  }
  TrackingSetup setup;
  if (state.range(1) == 1)
    setup.simulation.initialOffset = {0.1, 0.1, 0.1};
  if (state.range(1) == 2)
    setup.simulation.noiseStd = 0.02;
  TrackingRun run;
  for (auto _ : state) {
    run = trackPath(m.grid, m.path, setup);
    benchmark::DoNotOptimize(run.result.steps.data());
  }
  const TrackingMetrics& t = run.result.metrics;
  state.SetLabel(m.planner + (state.range(1) == 0   ? " no offset"
                              : state.range(1) == 1 ? " offset 0.1,0.1,0.1"
                              : state.range(1) == 2 ? " noise 0.02"
                                                    : " p3dx footprint path, no offset"));
  state.counters["max_pos_m"] = t.maxPositionError;
  state.counters["final_pos_m"] = t.finalPositionError;
  state.counters["cross_track_m"] = t.maxCrossTrack;
  state.counters["x_rmse_m"] = t.x.rmse;
  state.counters["y_rmse_m"] = t.y.rmse;
  state.counters["theta_max_rad"] = t.theta.maxAbs;
  state.counters["length_m"] = run.reference.length();
  state.counters["completion_s"] = t.completionTime;
}

BENCHMARK(BM_Tracking)
    ->ArgsProduct({{1, 2, 3, 4}, {0, 1, 2, 3}})
    ->ArgNames({"map", "condition"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
