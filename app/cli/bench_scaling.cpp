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

// The map scaled by nearest neighbour to `size` px on its longer side (start and goal scaled).
PaperMap scaledMap(const PaperMap& base, int size) {
  const OccupancyGrid& g = *base.grid;
  const double f = static_cast<double>(size) / std::max(g.width(), g.height());
  const int w = std::max(1, static_cast<int>(std::lround(g.width() * f)));
  const int h = std::max(1, static_cast<int>(std::lround(g.height() * f)));
  OccupancyGrid out(w, h, g.resolution() / f, g.origin());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      out.setState(c, r,
                   g.state(std::min(g.width() - 1, static_cast<int>(c / f)),
                           std::min(g.height() - 1, static_cast<int>(r / f))));
  auto inside = [&](Point2 p) {
    Point2 q = p * f;
    // Keep the scaled point in a free pixel: the centre of the pixel it falls in.
    return Point2{std::floor(q.x) + 0.5, std::floor(q.y) + 0.5};
  };
  return {base.name + "@" + std::to_string(size), std::make_shared<const OccupancyGrid>(out),
          inside(base.start), inside(base.goal)};
}

// `warehousePath` (maps/warehouse.yaml, issue #13), when it exists, adds its 4000 x 4000 SLAM-like
// map as rows after the resized ones, with its own start and goal.
BenchReport benchScaling(const QString& mapPath, const QString& warehousePath,
                         const BenchSettings& settings, const std::vector<int>& sizes,
                         const std::vector<std::string>& planners) {
  const PaperMap base = loadPaperMap(mapPath);
  const bool warehouse = !warehousePath.isEmpty() && QFileInfo::exists(warehousePath);
  BenchProgress progress(static_cast<long>((sizes.size() + warehouse) * planners.size()) *
                         (settings.runs + 1));
  std::vector<std::pair<std::string, Measurement>> results;
  std::vector<std::string> phases;
  std::vector<std::pair<std::string, std::string>> rowsKey;
  auto runPlanners = [&](const PaperMap& map, const std::string& label) {
    for (const std::string& name : planners) {
      auto planner = makePlanner(name);
      rowsKey.emplace_back(label, name);
      if (!planner) {
        for (int k = 0; k <= settings.runs; ++k)
          progress.tick();
        results.emplace_back(name, Measurement{});
        continue;
      }
      progress.setLabel(name + " " + label + " px");
      Measurement m = measure(*planner, {map.grid, map.start, map.goal, {}}, settings,
                              [&] { progress.tick(); });
      if (name == "bulldozer")
        for (const auto& [phase, ms] : m.phaseMedians)
          if (std::find(phases.begin(), phases.end(), phase) == phases.end())
            phases.push_back(phase);
      results.emplace_back(name, std::move(m));
    }
  };
  for (int size : sizes)
    runPlanners(scaledMap(base, size), std::to_string(size));
  if (warehouse) {
    const PaperMap w = loadPaperMap(warehousePath);
    runPlanners(w, std::to_string(w.grid->width()) + " " + w.name);
  }
  // Keep the planner's own phase order where it reports one.
  if (!results.empty()) {
    for (const auto& [name, m] : results)
      if (name == "bulldozer" && !m.last.timings.empty()) {
        std::vector<std::string> ordered;
        for (const auto& t : m.last.timings)
          ordered.push_back(t.phase);
        for (const auto& p : phases)
          if (std::find(ordered.begin(), ordered.end(), p) == ordered.end())
            ordered.push_back(p);
        phases = ordered;
        break;
      }
  }
  BenchTable table;
  table.title = "Scaling: " + base.name + " resized (nearest neighbour) to " +
                std::to_string(sizes.front()) + ".." + std::to_string(sizes.back()) + " px, s = 10";
  table.columns = {"Size (px)", "Planner", "Success", "Total median (ms)", "First run (ms)"};
  for (const auto& p : phases)
    table.columns.push_back(p + " (ms)");
  table.columns.push_back("Note");
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& [name, m] = results[i];
    std::vector<std::string> row = {rowsKey[i].first, name};
    if (m.runs == 0) {
      row.insert(row.end(), {"unavailable", "-", "-"});
      for (std::size_t k = 0; k < phases.size(); ++k)
        row.push_back("-");
      row.push_back("planner '" + name + "' is not registered");
    } else {
      row.insert(row.end(), {successText(m), timeMs(m.timeMedian), timeMs(m.firstMs)});
      for (const auto& p : phases) {
        const auto it = m.phaseMedians.find(p);
        row.push_back(name == "bulldozer" && it != m.phaseMedians.end() ? timeMs(it->second) : "");
      }
      row.push_back(m.failure.empty() ? "" : "first failure: " + m.failure);
    }
    table.rows.push_back(row);
  }
  table.notes = {
      "Phase columns are Bulldozer's own timings (medians over the warm runs). A warm run "
      "reuses what depends only on the map (the repulsive field and its block means, the "
      "inflated map, the free components, the block parts); a new goal costs the blocks' "
      "attraction means and the optimizer's samples, not a pass over the pixels. 'First run' "
      "shows the cold cost. Start and goal are map4's, scaled; the 'warehouse' rows are "
      "maps/warehouse.yaml (4000 x 4000, made by scripts/make-warehouse-map.py) with its own "
      "start and goal."};
  return {"scaling", "", "", {table}};
}

}  // namespace

BenchReport runScalingBench(const BenchArguments& arguments) {
  const QCommandLineParser& parser = arguments.parser;
  const BenchOptions& o = arguments.options;
  std::vector<int> sizeList = {100, 250, 500, 1000, 2000, 4000, 8000};
  if (parser.isSet(o.sizes)) {
    sizeList.clear();
    for (const QString& t : parser.value(o.sizes).split(',')) {
      bool ok = false;
      const int v = t.trimmed().toInt(&ok);
      if (!ok || v < 1 || v > 100000)
        throw InputError("--sizes: '" + t.toStdString() + "' is not a size in 1..100000 px");
      sizeList.push_back(v);
    }
  }
  std::vector<std::string> plannerList = {"bulldozer", "astar", "rrt-connect"};
  if (parser.isSet(o.planners)) {
    plannerList.clear();
    for (const QString& name : parser.value(o.planners).split(','))
      plannerList.push_back(name.trimmed().toStdString());
  }
  for (const std::string& name : plannerList)
    if (!makePlanner(name))
      throw InputError("--planners: unknown planner '" + name + "'");
  return benchScaling(arguments.mapFile, QDir(arguments.mapsDir).filePath("warehouse.yaml"),
                      arguments.settings, sizeList, plannerList);
}

}  // namespace bd::cli
