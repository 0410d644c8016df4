// SPDX-License-Identifier: MIT
#include "app/cli/bench_command.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <thread>

#include "app/cli/bench_progress.h"
#include "app/cli/bench_runner.h"
#include "app/cli/bench_table.h"
#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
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

struct PaperMap {
  std::string name;  // "map1"
  std::shared_ptr<const OccupancyGrid> grid;
  Point2 start, goal;
};

std::string machineDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return std::to_string(std::thread::hardware_concurrency()) + " cores (nproc), " + model + ", " +
         date + ", one process, single-threaded planners";
}

std::string successText(const Measurement& m) {
  return std::to_string(m.successes) + "/" + std::to_string(m.runs);
}

std::string defaultOf(const std::string& planner, const std::string& parameter) {
  auto p = makePlanner(planner);
  if (!p)
    return "";
  // Kept alive here: findSpec points into the list (parameters() returns a new one each call).
  const ParameterSpecs specs = p->parameters();
  const ParameterSpec* spec = findSpec(specs, parameter);
  return spec ? spec->defaultValue : "";
}

PaperMap loadPaperMap(const QString& path) {
  LoadedMap loaded = loadMapForCli(path);
  if (!loaded.start || !loaded.goal)
    throw InputError(path.toStdString() + ": the map has no default start and goal");
  PaperMap m;
  m.name = QFileInfo(path).baseName().toStdString();
  m.grid = std::make_shared<const OccupancyGrid>(std::move(loaded.grid));
  m.start = *loaded.start;
  m.goal = *loaded.goal;
  return m;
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

std::vector<std::string> measurementCells(const Measurement& m) {
  return {successText(m),       fixed(m.lengthMedian, 2),
          timeMs(m.timeMedian), timeMs(m.timeP95),
          timeMs(m.firstMs),    m.failure.empty() ? "" : "first failure: " + m.failure};
}

// "x" ratios for the headline: how many times slower the other planner is than Bulldozer.
std::string ratio(double other, double bulldozer) {
  if (!std::isfinite(other) || !std::isfinite(bulldozer) || bulldozer <= 0)
    return "-";
  return fixed(other / bulldozer, 2) + "x";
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

// Evenly spaced picks inside each bucket, taken round-robin over the buckets, `sample` in all;
// with more buckets than `sample`, the middle query of `sample` evenly spaced buckets.
std::vector<MovingAiQuery> stratifiedSample(const std::vector<MovingAiQuery>& queries, int sample) {
  std::map<int, std::vector<const MovingAiQuery*>> buckets;
  for (const auto& q : queries)
    buckets[q.bucket].push_back(&q);
  std::vector<MovingAiQuery> out;
  if (sample <= 0 || sample >= static_cast<int>(queries.size()))
    return queries;
  const auto perBucket = static_cast<std::size_t>(
      std::ceil(static_cast<double>(sample) / static_cast<double>(buckets.size())));
  // More buckets than queries wanted: take evenly spaced buckets (short to long queries alike).
  if (buckets.size() > static_cast<std::size_t>(sample)) {
    std::vector<const std::vector<const MovingAiQuery*>*> lists;
    for (const auto& [bucket, list] : buckets)
      lists.push_back(&list);
    for (int k = 0; k < sample; ++k) {
      const auto& list = *lists[(2 * static_cast<std::size_t>(k) + 1) * lists.size() /
                                (2 * static_cast<std::size_t>(sample))];
      out.push_back(*list[list.size() / 2]);
    }
    return out;
  }
  std::vector<std::vector<const MovingAiQuery*>> picks;
  for (auto& [bucket, list] : buckets) {
    std::vector<const MovingAiQuery*> chosen;
    const std::size_t n = std::min(perBucket, list.size());
    for (std::size_t k = 0; k < n; ++k)
      chosen.push_back(list[(2 * k + 1) * list.size() / (2 * n)]);
    picks.push_back(chosen);
  }
  for (std::size_t k = 0; static_cast<int>(out.size()) < sample; ++k) {
    bool any = false;
    for (const auto& chosen : picks)
      if (k < chosen.size() && static_cast<int>(out.size()) < sample) {
        out.push_back(*chosen[k]);
        any = true;
      }
    if (!any)
      break;
  }
  return out;
}

BenchReport benchMovingAi(const QString& scenPath, int sample, const QStringList& plannerList,
                          const BenchSettings& settings) {
  const auto all = loadMovingAiScenarios(scenPath.toStdString());
  if (all.empty())
    throw InputError(scenPath.toStdString() + ": no queries");
  const QString mapPath = QFileInfo(scenPath).dir().filePath(QString::fromStdString(all[0].map));
  LoadedMap loaded =
      loadMovingAiMap(QFileInfo::exists(mapPath) ? mapPath.toStdString() : all[0].map);
  auto grid = std::make_shared<const OccupancyGrid>(std::move(loaded.grid));
  const auto queries = stratifiedSample(all, sample);

  std::vector<std::string> planners;
  for (const QString& p : plannerList)
    planners.push_back(p.trimmed().toStdString());
  BenchProgress progress(static_cast<long>(planners.size() * queries.size()) * (settings.runs + 1));
  const std::string mapName = QFileInfo(mapPath).fileName().toStdString();
  BenchTable table;
  table.title = "Moving AI " + mapName + ": " + std::to_string(queries.size()) + " of " +
                std::to_string(all.size()) + " queries, stratified by bucket";
  table.columns = {"Planner",
                   "Queries",
                   "Success",
                   "Length / optimal (median)",
                   "Length / optimal (max)",
                   "Time median (ms)",
                   "Time p95 (ms)",
                   "Preparation (ms)",
                   "Note"};
  struct Summary {
    int successes = 0;
    double timeMedian = NAN;
    double ratioMedian = NAN;
  };
  std::map<std::string, Summary> summaries;
  BenchTable phases;
  phases.title = "Where Bulldozer's time goes on " + mapName +
                 ": per-phase medians over the queries (warm), ms";
  for (const std::string& name : planners) {
    auto planner = makePlanner(name);
    if (!planner) {
      table.rows.push_back({name, "-", "unavailable", "-", "-", "-", "-", "-",
                            "planner '" + name + "' is not registered"});
      for (std::size_t k = 0; k < queries.size() * (settings.runs + 1); ++k)
        progress.tick();
      continue;
    }
    std::vector<double> times, ratios;
    std::vector<std::string> phaseOrder;
    std::map<std::string, std::vector<double>> phaseTimes;
    int successes = 0, astarExact = 0, astarChecked = 0;
    double astarWorst = 0.0, preparation = NAN;
    std::string failure;
    for (std::size_t qi = 0; qi < queries.size(); ++qi) {
      const MovingAiQuery& q = queries[qi];
      progress.setLabel(name + " query " + std::to_string(qi + 1));
      const Measurement m =
          measure(*planner, {grid, q.start, q.goal, {}}, settings, [&] { progress.tick(); });
      if (qi == 0)
        preparation = std::max(0.0, m.firstMs - m.timeMedian);
      times.push_back(m.timeMedian);
      for (const auto& t : m.last.timings)
        if (std::find(phaseOrder.begin(), phaseOrder.end(), t.phase) == phaseOrder.end())
          phaseOrder.push_back(t.phase);
      for (const auto& [phase, ms] : m.phaseMedians)
        phaseTimes[phase].push_back(ms);
      if (m.successes == m.runs) {
        ++successes;
        if (q.optimalLength > 0)
          ratios.push_back(m.lengthMedian / q.optimalLength);
        if (name == "astar") {
          ++astarChecked;
          const double diff = std::abs(m.lengthMedian - q.optimalLength);
          astarWorst = std::max(astarWorst, diff);
          if (diff <= 1e-6 * std::max(1.0, q.optimalLength))
            ++astarExact;
        }
      } else if (failure.empty()) {
        failure = "query " + std::to_string(qi + 1) + ": " + m.failure;
      }
    }
    summaries[name] = {successes, median(times), median(ratios)};
    if (name == "bulldozer" && !phaseOrder.empty()) {
      phases.columns = {"Planner"};
      std::vector<std::string> row = {name};
      for (const auto& p : phaseOrder) {
        phases.columns.push_back(p);
        row.push_back(timeMs(median(phaseTimes[p])));
      }
      phases.rows.push_back(row);
    }
    table.rows.push_back(
        {name, std::to_string(queries.size()),
         fixed(100.0 * successes / static_cast<double>(queries.size()), 1) + "%",
         fixed(median(ratios), 4),
         ratios.empty() ? "-" : fixed(*std::max_element(ratios.begin(), ratios.end()), 4),
         timeMs(median(times)), timeMs(percentile(times, 0.95)), timeMs(preparation),
         failure.empty() ? "" : "first failure: " + failure});
    if (name == "astar")
      table.notes.push_back("A* (native) matched the .scen optimal length to 1e-6 on " +
                            std::to_string(astarExact) + " of " + std::to_string(astarChecked) +
                            " solved queries (largest difference " + fixed(astarWorst, 9) +
                            " px).");
  }
  table.notes.push_back(
      "Each query runs once cold, then --runs times warm on the same instance (the map is "
      "prepared once: the planner keeps its per-map caches); the per-query time is the warm "
      "median, the table gives the median and p95 over queries. Preparation = the first query's "
      "cold time minus its warm median. A query counts as a success when every run succeeds.");

  BenchTable headline;
  headline.title = "Headline on " + mapName +
                   ": Bulldozer (defaults) against A* native, PRM and "
                   "RRT-Connect";
  headline.columns = {"Versus",
                      "Bulldozer (ms)",
                      "Other (ms)",
                      "Other / Bulldozer time",
                      "Success Bulldozer",
                      "Success other",
                      "Bulldozer / other length ratio"};
  const auto bd = summaries.find("bulldozer");
  for (const char* other : {"astar", "prm", "rrt-connect"}) {
    const auto o = summaries.find(other);
    if (bd == summaries.end() || o == summaries.end())
      continue;
    auto pct = [&](int n) {
      return fixed(100.0 * n / static_cast<double>(queries.size()), 1) + "%";
    };
    headline.rows.push_back({other, timeMs(bd->second.timeMedian), timeMs(o->second.timeMedian),
                             ratio(o->second.timeMedian, bd->second.timeMedian),
                             pct(bd->second.successes), pct(o->second.successes),
                             fixed(bd->second.ratioMedian / o->second.ratioMedian, 3)});
  }
  BenchReport report{"movingai", "", "", {}};
  if (!headline.rows.empty())
    report.tables.push_back(headline);
  if (!phases.rows.empty())
    report.tables.push_back(phases);
  report.tables.push_back(table);
  return report;
}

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

int runBench(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Reproduces the paper's comparisons and benchmarks the planners.\n"
      "  paper               maps/map1..4: Bulldozer, A*, PRM, RRT, RRT-Connect, RRT*, APFs, "
      "fluid\n"
      "  optimizers          GWO, PSO, GA, ABC and exact at population 10..100\n"
      "  movingai FILE.scen  every listed planner on a stratified sample of the queries\n"
      "  scaling             map sizes 100..8000 px and maps/warehouse.yaml, time per phase\n"
      "Markdown on stdout; exit 0 when the benchmark ran (failures of planners are rows), 1 for "
      "bad input.");
  parser.addHelpOption();
  parser.addPositionalArgument("mode", "paper | optimizers | movingai | scaling");
  parser.addPositionalArgument("file", "movingai: the .scen file", "[FILE.scen]");
  const QCommandLineOption runs("runs", "warm runs per measurement (default 5)", "N", "5");
  const QCommandLineOption seed("seed", "first seed of the seeded planners (default 1)", "S", "1");
  const QCommandLineOption timeout("timeout", "seconds per plan before Timeout (default 10)", "SEC",
                                   "10");
  const QCommandLineOption csv("csv", "also write the tables as CSV", "F");
  const QCommandLineOption json("json", "also write the tables as JSON", "F");
  const QCommandLineOption sample("sample", "movingai: queries to sample, by bucket (0 = all)", "K",
                                  "50");
  const QCommandLineOption maps("maps", "paper: the folder with map1..4.yaml (default maps)", "DIR",
                                "maps");
  const QCommandLineOption map("map", "optimizers, scaling: the map (default DIR/map4.yaml)",
                               "FILE");
  const QCommandLineOption planners(
      "planners",
      "movingai, scaling: comma-separated planners (default all registered; scaling: "
      "bulldozer,astar,rrt-connect)",
      "LIST");
  const QCommandLineOption sizes(
      "sizes", "scaling: comma-separated map sizes in px (default 100,250,500,1000,2000,4000,8000)",
      "LIST");
  parser.addOptions({runs, seed, timeout, csv, json, sample, maps, map, planners, sizes});
  if (!parser.parse(arguments))
    throw InputError(parser.errorText().toStdString());
  if (parser.isSet("help")) {
    printCommandHelp(parser,
                     "bulldozer bench paper|optimizers|movingai FILE.scen|scaling [options]");
    return kOk;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.isEmpty())
    throw InputError("which benchmark? paper, optimizers, movingai FILE.scen or scaling");

  auto integer = [&](const QCommandLineOption& o, long long lo, long long hi) {
    bool ok = false;
    const long long v = parser.value(o).toLongLong(&ok);
    if (!ok || v < lo || v > hi)
      throw InputError("--" + o.names().front().toStdString() + ": '" +
                       parser.value(o).toStdString() + "' is not a whole number in " +
                       std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  };
  BenchSettings settings;
  settings.runs = static_cast<int>(integer(runs, 1, 100000));
  settings.seed = integer(seed, 0, 2000000000);
  bool ok = false;
  settings.timeoutSeconds = parser.value(timeout).toDouble(&ok);
  if (!ok || !(settings.timeoutSeconds > 0))
    throw InputError("--timeout: '" + parser.value(timeout).toStdString() +
                     "' is not a positive number of seconds");
  const QString mapsDir = parser.value(maps);
  const QString mapFile =
      parser.isSet(map) ? parser.value(map) : QDir(mapsDir).filePath("map4.yaml");

  const QString mode = positional.front();
  BenchReport report;
  if (mode == "paper") {
    report = benchPaper(mapsDir, settings);
  } else if (mode == "optimizers") {
    report = benchOptimizers(mapFile, settings);
  } else if (mode == "movingai") {
    if (positional.size() < 2)
      throw InputError("movingai: give the .scen file");
    QStringList list = parser.isSet(planners) ? parser.value(planners).split(',') : QStringList();
    if (list.isEmpty())
      for (const auto& n : plannerNames())
        list << QString::fromStdString(n);
    for (const QString& name : list)
      if (!makePlanner(name.trimmed().toStdString()) && name.trimmed() != "bulldozer")
        throw InputError("--planners: unknown planner '" + name.toStdString() + "'");
    report = benchMovingAi(positional[1], static_cast<int>(integer(sample, 0, 100000000)), list,
                           settings);
  } else if (mode == "scaling") {
    std::vector<int> sizeList = {100, 250, 500, 1000, 2000, 4000, 8000};
    if (parser.isSet(sizes)) {
      sizeList.clear();
      for (const QString& t : parser.value(sizes).split(',')) {
        bool ok = false;
        const int v = t.trimmed().toInt(&ok);
        if (!ok || v < 1 || v > 100000)
          throw InputError("--sizes: '" + t.toStdString() + "' is not a size in 1..100000 px");
        sizeList.push_back(v);
      }
    }
    std::vector<std::string> plannerList = {"bulldozer", "astar", "rrt-connect"};
    if (parser.isSet(planners)) {
      plannerList.clear();
      for (const QString& name : parser.value(planners).split(','))
        plannerList.push_back(name.trimmed().toStdString());
    }
    for (const std::string& name : plannerList)
      if (!makePlanner(name))
        throw InputError("--planners: unknown planner '" + name + "'");
    report = benchScaling(mapFile, QDir(mapsDir).filePath("warehouse.yaml"), settings, sizeList,
                          plannerList);
  } else {
    throw InputError("unknown benchmark '" + mode.toStdString() +
                     "' (paper, optimizers, movingai or scaling)");
  }
  report.machine = machineDescription();
  report.settings = "--runs " + std::to_string(settings.runs) + " --seed " +
                    std::to_string(settings.seed) + " --timeout " +
                    fixed(settings.timeoutSeconds, 1) + " s";
  std::fputs(toMarkdown(report).c_str(), stdout);
  if (parser.isSet(csv))
    writeTextFileAtomically(parser.value(csv).toStdString(), toCsv(report));
  if (parser.isSet(json))
    writeTextFileAtomically(parser.value(json).toStdString(), toJson(report));
  return kOk;
}

}  // namespace bd::cli
