// SPDX-License-Identifier: MIT
// Issue #11: what the robot's footprint and the clearance cost. The Bulldozer planner (defaults,
// warm: the per-map cache filled) on the paper's maps, the office and two Moving AI maps (the query
// of bucket 60, 1 m/cell), for four robots: a point (the paper), a point keeping 0.10 m, the
// P3-DX's 0.25 m radius alone, and the P3-DX profile (0.25 m + 0.10 m). Counters: the path's length
// (px), its least clearance from the obstacles' squares (m, on the map as it is) and whether it met
// the wanted one, and the planner's own time (ms). Results: BENCHMARKS.md, "Robot footprint and
// clearance".
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "planner/map/movingai_io.h"
#include "planner/paths/path_metrics.h"
#include "tests/support/build_tree.h"

namespace {

using namespace bd;

struct Case {
  std::shared_ptr<const OccupancyGrid> map;
  Point2 start, goal;
  std::string name;
};

const char* const kMaps[] = {"map1",   "map2",        "map3",          "map4",
                             "office", "maze512-4-0", "random512-25-0"};

const Case& mapCase(int index) {
  static std::map<int, Case> cache;
  if (auto it = cache.find(index); it != cache.end())
    return it->second;
  const std::string name = kMaps[index];
  Case c;
  c.name = name;
  if (index <= 4) {
    const LoadedMap m = loadMap(test::sourceDir() + "/maps/" + name + ".yaml");
    c = {std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, name};
  } else {
    const std::string dir = "/work/shared/benchmarks/movingai/";
    const LoadedMap m = loadMap(dir + name + ".map");
    const auto queries = loadMovingAiScenarios(dir + name + ".map.scen");
    const MovingAiQuery* q = &queries.front();
    for (const auto& query : queries)
      if (query.bucket == 60) {
        q = &query;
        break;
      }
    c = {std::make_shared<const OccupancyGrid>(m.grid), q->start, q->goal, name};
  }
  return cache.emplace(index, c).first->second;
}

struct Robot {
  const char* label;
  const char* radius;
  const char* clearance;
};
const Robot kRobots[] = {{"point", "0", "0"},
                         {"point+0.10", "0", "0.1"},
                         {"r0.25", "0.25", "0"},
                         {"p3dx", "0.25", "0.1"}};

void BM_RobotPlan(benchmark::State& state) {
  const Case* c = nullptr;
  try {
    c = &mapCase(static_cast<int>(state.range(0)));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const Robot& robot = kRobots[state.range(1)];
  const ParameterSet params{{"robot-radius", robot.radius}, {"clearance", robot.clearance}};
  BulldozerPlanner planner;
  Result r = planner.solve({c->map, c->start, c->goal, params}, StopCondition::never());
  double ms = 0, plans = 0;
  for (auto _ : state) {
    r = planner.solve({c->map, c->start, c->goal, params}, StopCondition::never());
    benchmark::DoNotOptimize(r.path.data());
    ms += r.totalMs;
    plans += 1;
  }
  state.SetLabel(c->name + " " + robot.label + " " + toString(r.status));
  state.counters["plan_ms"] = ms / plans;
  if (!r.ok())
    return;
  const PathMetrics m = computePathMetrics(*c->map, r.path);
  const double wanted = std::stod(robot.radius) + std::stod(robot.clearance);
  state.counters["length_px"] = m.lengthPx;
  state.counters["min_clear_m"] = m.minClearanceM;
  state.counters["met"] = m.minClearanceM >= wanted - 1e-9 ? 1 : 0;
}

BENCHMARK(BM_RobotPlan)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {0, 1, 2, 3}})
    ->ArgNames({"map", "robot"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);

}  // namespace
