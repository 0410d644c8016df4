// SPDX-License-Identifier: MIT
// Dev program, not a test: what recording the path construction costs. Plans each map (its own
// start and goal) with every optimizer, alternating recording off and on over warm runs of one
// planner per setting, and prints the median and the fastest solve() time of each in a Markdown
// table (BENCHMARKS.md, "Pipeline recording"). No assertion: speed is measured, never tested.
//   bulldozer_recording_bench [RUNS=21] [MAP.yaml ...]   (default: maps/map1..4.yaml)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"

namespace {

double solveMs(bd::BulldozerPlanner& planner, const bd::Problem& problem) {
  const auto t = std::chrono::steady_clock::now();
  const bd::Result r = planner.solve(problem, bd::StopCondition::never());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  if (!r.ok())
    std::fprintf(stderr, "%s\n", r.message.c_str());
  return ms;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double fastest(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 21;
  std::vector<std::string> maps;
  for (int a = 2; a < argc; ++a)
    maps.emplace_back(argv[a]);
  if (maps.empty())
    for (const char* m : {"map1", "map2", "map3", "map4"})
      maps.push_back(bd::test::sourceDir() + "/maps/" + m + ".yaml");
  std::printf(
      "| Map | Optimizer | off: median ms | on: median ms | off: fastest ms | on: fastest "
      "ms | recorded rounds | expanded pixels |\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : maps) {
    const bd::LoadedMap m = bd::loadMap(path);
    const bd::Problem base{
        std::make_shared<const bd::OccupancyGrid>(m.grid), *m.start, *m.goal, {}};
    for (const char* optimizer : {"gwo", "pso", "ga", "abc", "exact"}) {
      bd::Problem problem = base;
      problem.parameters.set("optimizer", optimizer);
      bd::Problem recorded = problem;
      recorded.record = true;
      bd::BulldozerPlanner off, on;
      solveMs(off, problem);  // warm: the per-map cache
      solveMs(on, recorded);
      std::vector<double> offMs, onMs;
      for (int k = 0; k < runs; ++k) {  // alternating, so a slow spell hits both
        offMs.push_back(solveMs(off, problem));
        onMs.push_back(solveMs(on, recorded));
      }
      const bd::Result last = on.solve(recorded, bd::StopCondition::never());
      std::size_t rounds = 0, expanded = 0;
      for (const bd::BlockSearch& s : last.artifacts->construction->searches)
        rounds += s.history.rounds.size();
      for (const bd::DetourRecord& d : last.artifacts->construction->detours)
        for (const bd::DetourWindow& w : d.windows)
          expanded += w.expanded.size();
      const std::string name = path.substr(path.find_last_of('/') + 1);
      std::printf("| %s | %s | %.3f | %.3f | %.3f | %.3f | %zu | %zu |\n", name.c_str(), optimizer,
                  median(offMs), median(onMs), fastest(offMs), fastest(onMs), rounds, expanded);
    }
  }
  return 0;
}
