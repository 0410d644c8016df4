// SPDX-License-Identifier: MIT
// The full Bulldozer pipeline (validate, inflate, field, blocks, fill, descent, optimisation,
// detours, shortcuts) on the paper's four maps at s = 10 and on 1000 x 1000 maps, with the time
// split by phase as counters (ms per plan). "Warm" plans reuse the planner's per-map cache (a new
// goal on the same map: the repulsive field is not recomputed); "Cold" plans get a fresh map each
// time. Speed is measured here, never asserted in tests. Results: BENCHMARKS.md, "Planning".
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/support/random_maps.h"

namespace {

using namespace bd;

struct Case {
  std::shared_ptr<const OccupancyGrid> map;
  Point2 start, goal;
};

const Case& paperMap(int index) {
  static std::map<int, Case> cache;
  auto it = cache.find(index);
  if (it != cache.end())
    return it->second;
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/map" + std::to_string(index) + ".yaml");
  Case c{std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal};
  return cache.emplace(index, c).first->second;
}

const Case& bigMap(int kind) {
  static std::map<int, Case> cache;
  auto it = cache.find(kind);
  if (it != cache.end())
    return it->second;
  // 0: a U-trap with the start inside; 1: a maze with corridors of 10-20 px.
  test::Scenario s = kind == 0 ? test::makeUTrap(1000, 1000, 0, true, 3)
                               : test::makeScenario(test::MapFamily::Maze, 5);
  if (kind == 1) {
    // Scale the maze up to 1000 x 1000 by tiling its cells (keeps corridor widths).
    const OccupancyGrid& small = s.map;
    OccupancyGrid big(1000, 1000);
    for (int r = 0; r < 1000; ++r)
      for (int c = 0; c < 1000; ++c)
        big.setState(c, r, small.state(c % small.width(), r % small.height()));
    s.map = big;
    s.goal = {s.goal.x + small.width() * (1000 / small.width() - 1),
              s.goal.y + small.height() * (1000 / small.height() - 1)};
  }
  Case c{std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal};
  return cache.emplace(kind, c).first->second;
}

void report(benchmark::State& state, const std::map<std::string, double>& sums, double plans) {
  for (const auto& [phase, ms] : sums)
    state.counters[phase + "_ms"] = ms / plans;
}

void runPlans(benchmark::State& state, const Case& c, bool warm, const ParameterSet& params) {
  BulldozerPlanner planner;
  std::map<std::string, double> sums, diag;
  double plans = 0, fails = 0;
  if (warm)  // fill the per-map cache first: warm plans measure a new goal on a known map
    planner.solve({c.map, c.start, c.goal, params}, StopCondition::never());
  for (auto _ : state) {
    auto map = warm ? c.map : std::make_shared<const OccupancyGrid>(*c.map);
    const Result r = planner.solve({map, c.start, c.goal, params}, StopCondition::never());
    benchmark::DoNotOptimize(r.path.data());
    for (const auto& t : r.timings)
      sums[t.phase] += t.ms;
    for (const char* d : {"detours", "detour_expanded", "region_fallbacks", "descent_blocks"}) {
      auto it = r.diagnostics.find(d);
      if (it != r.diagnostics.end())
        diag[d] += it->second;
    }
    sums["total"] += r.totalMs;
    plans += 1;
    fails += r.ok() ? 0 : 1;
  }
  report(state, sums, plans);
  for (const auto& [name, v] : diag)
    state.counters[name] = v / plans;
  state.counters["failed"] = fails;
}

void BM_PaperMapWarm(benchmark::State& state) {
  runPlans(state, paperMap(static_cast<int>(state.range(0))), true, {});
}
void BM_PaperMapCold(benchmark::State& state) {
  runPlans(state, paperMap(static_cast<int>(state.range(0))), false, {});
}
BENCHMARK(BM_PaperMapWarm)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMapCold)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);

// 1000 x 1000: U-trap (0) and maze (1), at s = 10 and s = 20.
void BM_Big1000Warm(benchmark::State& state) {
  runPlans(state, bigMap(static_cast<int>(state.range(0))), true,
           {{"block", std::to_string(state.range(1))}});
}
void BM_Big1000Cold(benchmark::State& state) {
  runPlans(state, bigMap(static_cast<int>(state.range(0))), false,
           {{"block", std::to_string(state.range(1))}});
}
BENCHMARK(BM_Big1000Warm)
    ->ArgsProduct({{0, 1}, {10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK(BM_Big1000Cold)
    ->ArgsProduct({{0, 1}, {10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
