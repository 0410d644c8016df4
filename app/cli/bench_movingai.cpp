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

}  // namespace

BenchReport runMovingAiBench(const BenchArguments& arguments) {
  const QCommandLineParser& parser = arguments.parser;
  const BenchOptions& o = arguments.options;
  if (arguments.positional.size() < 2)
    throw InputError("movingai: give the .scen file");
  QStringList list = parser.isSet(o.planners) ? parser.value(o.planners).split(',') : QStringList();
  if (list.isEmpty())
    for (const auto& n : plannerNames())
      list << QString::fromStdString(n);
  for (const QString& name : list)
    if (!makePlanner(name.trimmed().toStdString()) && name.trimmed() != "bulldozer")
      throw InputError("--planners: unknown planner '" + name.toStdString() + "'");
  return benchMovingAi(arguments.positional[1],
                       static_cast<int>(arguments.integer(o.sample, 0, 100000000)), list,
                       arguments.settings);
}

}  // namespace bd::cli
