// SPDX-License-Identifier: MIT
// What the benchmarks of `bulldozer bench` share: a map with its own start and goal (the paper's
// maps, the scaled maps) and the cells a measurement fills in a table.
#pragma once

#include <QString>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/bench_runner.h"
#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd::cli {

struct PaperMap {
  std::string name;  // "map1"
  std::shared_ptr<const OccupancyGrid> grid;
  Point2 start, goal;
};

// The map at `path` with its default start and goal (InputError when it has none).
PaperMap loadPaperMap(const QString& path);

// "3/5": successes of runs.
std::string successText(const Measurement& m);

// Success, length, time median, p95 and first run, and the first failure's note.
std::vector<std::string> measurementCells(const Measurement& m);

// "x" ratios for the headline: how many times slower the other planner is than Bulldozer.
std::string ratio(double other, double bulldozer);

}  // namespace bd::cli
