// SPDX-License-Identifier: MIT
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <map>

#include "app/cli/bench_maps.h"
#include "app/cli/bench_modes.h"
#include "app/cli/bench_progress.h"
#include "app/cli/bench_runner.h"
#include "app/cli/bench_table.h"
#include "app/cli/cli_common.h"
#include "planner/core/input_error.h"
#include "planner/map/movingai_io.h"
#include "planner/registry/planner_registry.h"

namespace bd::cli {

namespace {

BenchReport benchOptimizers(const QString& mapPath, const BenchSettings& settings) {
  const PaperMap map = loadPaperMap(mapPath);
  const std::vector<std::string> optimizers = {"gwo", "pso", "ga", "abc", "exact"};
  BenchProgress progress(static_cast<long>(4 * 10 + 1) * (settings.runs + 1));
  BenchTable table;
  table.title = "Optimizers inside the blocks on " + map.name + " (s = 10, the paper's figure)";
  table.columns = {"Optimizer",        "Population",    "Success",        "Length (px)",
                   "Time median (ms)", "Time p95 (ms)", "First run (ms)", "Note"};
  auto planner = makePlanner("bulldozer");
  for (const std::string& optimizer : optimizers) {
    const bool exact = optimizer == "exact";
    for (int population = 10; population <= 100; population += 10) {
      if (exact && population > 10)
        break;
      std::vector<std::string> row = {optimizer, exact ? "-" : std::to_string(population)};
      if (!planner) {
        for (int k = 0; k <= settings.runs; ++k)
          progress.tick();
        row.insert(row.end(), {"unavailable", "-", "-", "-", "-", "'bulldozer' not registered"});
        table.rows.push_back(row);
        continue;
      }
      ParameterSet params{{"optimizer", optimizer}};
      if (!exact)
        params.set("population", std::to_string(population));
      progress.setLabel(optimizer + " " + std::to_string(population));
      auto fresh = makePlanner("bulldozer");
      const Measurement m = measure(*fresh, {map.grid, map.start, map.goal, params}, settings,
                                    [&] { progress.tick(); });
      const auto cells = measurementCells(m);
      row.insert(row.end(), cells.begin(), cells.end());
      table.rows.push_back(row);
    }
  }
  table.notes = {
      "The optimizers share one evaluation budget per block (see the bulldozer "
      "planner); 'exact' evaluates every free cell of the block."};
  return {"optimizers", "", "", {table}};
}

}  // namespace

BenchReport runOptimizersBench(const BenchArguments& arguments) {
  return benchOptimizers(arguments.mapFile, arguments.settings);
}

}  // namespace bd::cli
