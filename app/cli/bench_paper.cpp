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

// One row of a comparison: which planner, how the row is labelled, which parameters.
struct Variant {
  std::string technique;  // "Bulldozer", "A*", ...
  std::string planner;    // registry name
  std::string parameter;  // the table's Parameter column
  ParameterSet parameters;
};

std::string defaultOf(const std::string& planner, const std::string& parameter) {
  auto p = makePlanner(planner);
  if (!p)
    return "";
  // Kept alive here: findSpec points into the list (parameters() returns a new one each call).
  const ParameterSpecs specs = p->parameters();
  const ParameterSpec* spec = findSpec(specs, parameter);
  return spec ? spec->defaultValue : "";
}

std::vector<Variant> paperVariants(int mapIndex) {
  std::vector<Variant> v;
  for (int s : {5, 10, 15})
    for (const char* fill : {"paper", "flood"})
      v.push_back({"Bulldozer",
                   "bulldozer",
                   "s=" + std::to_string(s) + ", " + fill,
                   {{"block", std::to_string(s)}, {"fill", fill}}});
  v.push_back({"A*", "astar", "native", {}});
  // The paper's A* resolutions (cells per side of its 100 px maps): 150/200/250 on maps 1 and 4,
  // 200/250/300 on maps 2 and 3.
  const bool fine = mapIndex == 2 || mapIndex == 3;
  for (int r : fine ? std::vector<int>{200, 250, 300} : std::vector<int>{150, 200, 250})
    v.push_back({"A*", "astar", std::to_string(r), {{"resolution", std::to_string(r)}}});
  for (int n : {150, 200, 250})
    v.push_back({"PRM", "prm", std::to_string(n) + " samples", {{"samples", std::to_string(n)}}});
  v.push_back({"RRT", "rrt", "default", {}});
  v.push_back({"RRT-Connect", "rrt-connect", "default", {}});
  v.push_back({"RRT*", "rrt-star", "1000 iterations", {{"samples", "1000"}}});
  for (int pct : {5, 10, 15})
    v.push_back({"Adaptive APF",
                 "adaptive-apf",
                 std::to_string(pct) + "%",
                 {{"adapt", std::to_string(pct)}}});
  for (const char* tol : {"1e-4", "1e-6", "1e-8"})
    v.push_back({"Fluid", "fluid", std::string("tol ") + tol, {{"tolerance", tol}}});
  v.push_back({"APF", "apf", "default", {}});
  return v;
}

BenchReport benchPaper(const QString& mapsDir, const BenchSettings& settings) {
  std::vector<PaperMap> maps;
  for (int i = 1; i <= 4; ++i)
    maps.push_back(loadPaperMap(QDir(mapsDir).filePath(QString("map%1.yaml").arg(i))));

  long total = 0;
  for (int i = 1; i <= 4; ++i)
    total += static_cast<long>(paperVariants(i).size());
  BenchProgress progress(total * (settings.runs + 1));

  BenchTable table;
  table.title = "Paper comparison on maps/map1..4 (default start and goal of each map)";
  table.columns = {"Map",           "Technique",      "Parameter",
                   "Success",       "Length (px)",    "Time median (ms)",
                   "Time p95 (ms)", "First run (ms)", "Note"};
  std::map<std::string, Measurement> byKey;  // map + planner + parameter
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const PaperMap& map = maps[i];
    for (const Variant& variant : paperVariants(static_cast<int>(i) + 1)) {
      std::vector<std::string> row = {map.name, variant.technique, variant.parameter};
      auto planner = makePlanner(variant.planner);
      if (!planner) {
        for (int k = 0; k <= settings.runs; ++k)
          progress.tick();
        row.insert(row.end(), {"unavailable", "-", "-", "-", "-",
                               "planner '" + variant.planner + "' is not registered"});
        table.rows.push_back(row);
        continue;
      }
      progress.setLabel(map.name + " " + variant.technique + " " + variant.parameter);
      const Measurement m = measure(*planner, {map.grid, map.start, map.goal, variant.parameters},
                                    settings, [&] { progress.tick(); });
      const auto cells = measurementCells(m);
      row.insert(row.end(), cells.begin(), cells.end());
      table.rows.push_back(row);
      byKey[map.name + "|" + variant.planner + "|" + variant.parameter] = m;
    }
  }
  table.notes = {
      "Success: successful runs / runs. Length: median over successful runs. Times: wall clock "
      "around solve(), warm (same planner instance, caches kept), median and 95th percentile of "
      "the runs; 'First run' is the first call on a fresh instance (includes per-map "
      "preparation such as the repulsive field or the resampled grid).",
      "Seeded planners run with seeds S, S+1, ...; A* resolutions are cells per map side (the "
      "paper's, finer than the 100 px maps); Adaptive APF's percentage is its gain step; "
      "Fluid's parameter is the SOR tolerance."};

  // The headline: Bulldozer at its defaults (s = 10) against A* native, PRM 200, RRT-Connect.
  const std::string fill = defaultOf("bulldozer", "fill");
  const std::string bdKey = "|bulldozer|s=10, " + (fill.empty() ? std::string("paper") : fill);
  BenchTable headline;
  headline.title = "Headline: Bulldozer (s=10, fill " + (fill.empty() ? "paper" : fill) +
                   ") against A* native, PRM (200 samples) and RRT-Connect";
  headline.columns = {"Map",
                      "Versus",
                      "Bulldozer (ms)",
                      "Other (ms)",
                      "Other / Bulldozer time",
                      "Success Bulldozer",
                      "Success other",
                      "Bulldozer / other length"};
  for (const PaperMap& map : maps) {
    const auto bd = byKey.find(map.name + bdKey);
    for (const auto& [planner, parameter, label] :
         {std::tuple<std::string, std::string, std::string>{"astar", "native", "A* native"},
          {"prm", "200 samples", "PRM 200"},
          {"rrt-connect", "default", "RRT-Connect"}}) {
      const auto other = byKey.find(map.name + "|" + planner + "|" + parameter);
      if (bd == byKey.end() || other == byKey.end()) {
        headline.rows.push_back({map.name, label, "unavailable", "-", "-", "-", "-", "-"});
        continue;
      }
      headline.rows.push_back(
          {map.name, label, timeMs(bd->second.timeMedian), timeMs(other->second.timeMedian),
           ratio(other->second.timeMedian, bd->second.timeMedian), successText(bd->second),
           successText(other->second),
           std::isfinite(bd->second.lengthMedian) && std::isfinite(other->second.lengthMedian)
               ? fixed(bd->second.lengthMedian / other->second.lengthMedian, 3)
               : "-"});
    }
  }
  headline.notes = {"Other / Bulldozer time above 1 means Bulldozer is faster (medians, warm)."};

  // Where Bulldozer's time goes: its own per-phase timings for the headline configuration.
  BenchTable phases;
  phases.title = "Where Bulldozer's time goes (s=10, fill " + (fill.empty() ? "paper" : fill) +
                 "): per-phase medians over the warm runs, ms";
  std::vector<std::string> phaseNames;
  for (const PaperMap& map : maps) {
    const auto bd = byKey.find(map.name + bdKey);
    if (bd == byKey.end())
      continue;
    for (const auto& t : bd->second.last.timings)
      if (std::find(phaseNames.begin(), phaseNames.end(), t.phase) == phaseNames.end())
        phaseNames.push_back(t.phase);
  }
  phases.columns = {"Map", "Total (ms)", "First run (ms)"};
  for (const auto& p : phaseNames)
    phases.columns.push_back(p);
  for (const PaperMap& map : maps) {
    const auto bd = byKey.find(map.name + bdKey);
    if (bd == byKey.end())
      continue;
    std::vector<std::string> row = {map.name, timeMs(bd->second.timeMedian),
                                    timeMs(bd->second.firstMs)};
    for (const auto& p : phaseNames) {
      const auto it = bd->second.phaseMedians.find(p);
      row.push_back(it == bd->second.phaseMedians.end() ? "-" : timeMs(it->second));
    }
    phases.rows.push_back(row);
  }
  BenchReport report{"paper", "", "", {headline}};
  if (!phases.rows.empty())
    report.tables.push_back(phases);
  report.tables.push_back(table);
  return report;
}

}  // namespace

BenchReport runPaperBench(const BenchArguments& arguments) {
  return benchPaper(arguments.mapsDir, arguments.settings);
}

}  // namespace bd::cli
