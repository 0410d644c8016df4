// SPDX-License-Identifier: MIT
// The path-construction record (Problem::record, construction_record.h): recording
// changes nothing of the result, and what it recorded agrees with the run, checked against the
// artifacts, the map and the final path rather than against the recording code.
#include "planner/bulldozer/construction_record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "planner/optimizers/optimizer.h"
#include "tests/support/build_tree.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

struct Case {
  std::string name;
  std::shared_ptr<const OccupancyGrid> map;
  Point2 start, goal;
  ParameterSet parameters;
};

std::vector<Case> mapCases() {
  std::vector<Case> out;
  for (const char* name : {"map1", "map2", "map3", "map4", "nested_u", "narrow_gap"}) {
    const LoadedMap m = loadMap(test::sourceDir() + "/maps/" + name + ".yaml");
    out.push_back({name, std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, {}});
  }
  return out;
}

// The map cases with each optimizer, with geometric connectivity, with a robot radius and a
// clearance, with the literal ramp (stuck: the fallback's detour), and some random maps.
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const Case& c : mapCases()) {
    for (const char* optimizer : {"gwo", "pso", "ga", "abc", "exact"}) {
      Case o = c;
      o.name += std::string(" optimizer ") + optimizer;
      o.parameters.set("optimizer", optimizer);
      out.push_back(o);
    }
    Case g = c;
    g.name += " geometric";
    g.parameters.set("connectivity", "geometric");
    out.push_back(g);
    Case r = c;
    r.name += " radius and clearance";
    r.parameters.set("robot-radius", "0.05");
    r.parameters.set("clearance", "0.1");
    out.push_back(r);
    Case l = c;
    l.name += " literal";
    l.parameters.set("fill", "literal");
    out.push_back(l);
  }
  // A pocket the geometric descent sees through a wall (test::sealedPocketMap): stuck in
  // block 2, the fallback's detour finishes the path.
  const OccupancyGrid pocket = test::sealedPocketMap();
  out.push_back({"sealed pocket, geometric",
                 std::make_shared<const OccupancyGrid>(pocket),
                 {15.5, 5.5},
                 {35.5, 5.5},
                 {{"connectivity", "geometric"}}});
  for (int f = 0; f < test::kMapFamilyCount; ++f)
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      test::Scenario s = test::makeScenario(static_cast<test::MapFamily>(f), seed);
      s.map.setResolution(0.05);
      out.push_back({s.describe(), std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal,
                     seed == 2 ? ParameterSet{{"robot-radius", "0.075"}} : ParameterSet{}});
    }
  return out;
}

struct PlanRun {
  Result result;
  std::shared_ptr<const BulldozerArtifacts> artifacts;  // the result's, when it has them
};

PlanRun plan(const Case& c, bool record) {
  BulldozerPlanner planner;
  PlanRun run;
  Problem problem{c.map, c.start, c.goal, c.parameters};
  problem.record = record;
  run.result = planner.solve(problem, StopCondition::never());
  run.artifacts = run.result.artifacts;
  return run;
}

// The recorded runs that built a path (the record is complete then).
struct Recorded {
  const Case* c;
  PlanRun run;
};

const std::vector<Recorded>& recordedRuns() {
  static const std::vector<Case> all = cases();
  static const std::vector<Recorded> runs = [] {
    std::vector<Recorded> out;
    for (const Case& c : all) {
      PlanRun r = plan(c, true);
      if (r.result.ok())
        out.push_back({&c, std::move(r)});
    }
    return out;
  }();
  return runs;
}

TEST(ConstructionRecord, RecordingChangesNothingOfTheResult) {
  int successes = 0;
  for (const Case& c : cases()) {
    const PlanRun off = plan(c, false);
    const PlanRun on = plan(c, true);
    SCOPED_TRACE(c.name);
    EXPECT_EQ(on.result.status, off.result.status);
    EXPECT_EQ(on.result.message, off.result.message);
    EXPECT_EQ(on.result.path, off.result.path);
    EXPECT_EQ(on.result.segmentKinds, off.result.segmentKinds);
    EXPECT_EQ(on.result.keyPoints, off.result.keyPoints);
    EXPECT_EQ(on.result.diagnostics, off.result.diagnostics);
    EXPECT_EQ(on.result.trap, off.result.trap);
    if (off.artifacts) {
      EXPECT_FALSE(off.artifacts->construction.has_value()) << "recorded while off";
    }
    if (on.result.ok()) {
      ++successes;
      ASSERT_TRUE(on.artifacts && on.artifacts->construction.has_value());
    }
  }
  EXPECT_GT(successes, 40);
}

TEST(ConstructionRecord, OneInstanceTurnedOnAndOffAgain) {
  const Case c = mapCases()[2];  // map3: detours and shortcuts
  BulldozerPlanner planner;
  Problem problem{c.map, c.start, c.goal, c.parameters};
  const Result first = planner.solve(problem, StopCondition::never());
  problem.record = true;
  const Result recorded = planner.solve(problem, StopCondition::never());
  ASSERT_TRUE(recorded.artifacts->construction.has_value());
  problem.record = false;
  const Result again = planner.solve(problem, StopCondition::never());
  EXPECT_FALSE(again.artifacts->construction.has_value());
  EXPECT_EQ(recorded.path, first.path);
  EXPECT_EQ(again.path, first.path);
}

// ---- Block searches: the optimizers' histories ------------------------------------------------

TEST(ConstructionRecord, EveryOptimizersHistoryEndsAtTheKeyPointAndNeverGetsWorse) {
  std::map<std::string, int> searched;
  for (const Recorded& rec : recordedRuns()) {
    SCOPED_TRACE(rec.c->name);
    const ConstructionRecord& record = *rec.run.artifacts->construction;
    const BulldozerSettings settings = BulldozerSettings::from(rec.c->parameters);
    const int budget = OptimizerSettings{settings.population, settings.iterations, 0}.budget();
    std::vector<Point2> chosen;
    for (const BlockSearch& search : record.searches) {
      if (!search.found)
        continue;
      chosen.push_back(search.chosen);
      const OptimizerHistory& h = search.history;
      EXPECT_EQ(h.optimizer, settings.optimizer);
      ASSERT_FALSE(h.rounds.empty());
      ++searched[h.optimizer];
      const OptimizerRound& last = h.rounds.back();
      EXPECT_EQ(last.best, search.chosen);
      EXPECT_EQ(last.bestValue, search.value);
      EXPECT_EQ(search.value, rec.run.artifacts->field.sample(search.chosen));
      for (std::size_t t = 0; t < h.rounds.size(); ++t) {
        const OptimizerRound& round = h.rounds[t];
        if (t > 0) {
          EXPECT_LE(round.bestValue, h.rounds[t - 1].bestValue) << "round " << t;
          EXPECT_GE(round.evaluations, h.rounds[t - 1].evaluations) << "round " << t;
        }
        EXPECT_LE(round.evaluations, h.optimizer == "exact" ? round.evaluations : budget);
        ASSERT_EQ(round.agents.size(), round.fitness.size());
        EXPECT_FALSE(round.agents.empty());
        EXPECT_FALSE(round.leaders.empty());
        for (std::size_t i = 0; i < round.agents.size(); ++i) {
          const Point2 p = round.agents[i];
          EXPECT_TRUE(p.x >= search.rect.x0 && p.x < search.rect.x1 && p.y >= search.rect.y0 &&
                      p.y < search.rect.y1)
              << "round " << t << " agent " << i << " at " << p.x << "," << p.y;
          // The fitness is the potential there, or infinity for a rejected candidate.
          if (std::isfinite(round.fitness[i])) {
            EXPECT_EQ(round.fitness[i], rec.run.artifacts->field.sample(p));
          }
          EXPECT_GE(round.fitness[i], round.bestValue);
        }
        // The leader the method steers by first is the best point seen so far, for the methods
        // that keep it (GWO's alpha, PSO's global best, exact's best pixel centre).
        if (h.optimizer == "gwo" || h.optimizer == "pso" || h.optimizer == "exact") {
          EXPECT_EQ(round.leaders.front(), round.best) << "round " << t;
        }
        if (h.optimizer == "gwo") {
          EXPECT_EQ(round.leaders.size(), 3u);
        }
      }
      if (h.optimizer == "exact")
        EXPECT_EQ(h.rounds.size(), static_cast<std::size_t>(last.evaluations));
      else if (last.evaluations < budget)  // the budget allowed every iteration
        EXPECT_EQ(h.rounds.size(), static_cast<std::size_t>(settings.iterations) + 1);
      else
        EXPECT_LE(h.rounds.size(), static_cast<std::size_t>(settings.iterations) + 1);
    }
    EXPECT_EQ(chosen, rec.run.result.keyPoints);
  }
  for (const char* name : {"gwo", "pso", "ga", "abc", "exact"})
    EXPECT_GT(searched[name], 20) << name;
}

// ---- Descent --------------------------------------------------------------------------------

TEST(ConstructionRecord, DescentStepsFollowTheArtifactsAndTheFilledValues) {
  int stuckRuns = 0;
  for (const Recorded& rec : recordedRuns()) {
    SCOPED_TRACE(rec.c->name);
    const BulldozerArtifacts& a = *rec.run.artifacts;
    const std::vector<DescentStep>& steps = a.construction->descent;
    const std::vector<int>& descent = a.descent;
    const bool stuck = descent.back() != a.goalBlock;
    stuckRuns += stuck ? 1 : 0;
    ASSERT_EQ(steps.size(), stuck ? descent.size() : descent.size() - 1);
    if (stuck) {
      ASSERT_FALSE(steps.empty());
      EXPECT_EQ(steps.back().to, 0);  // no enterable lower neighbour
    }
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const DescentStep& step = steps[k];
      EXPECT_EQ(step.from, descent[k]);
      EXPECT_EQ(step.to, k + 1 < descent.size() ? descent[k + 1] : 0);
      EXPECT_EQ(step.fromValue, a.fill.values[step.from - 1]);
      const std::vector<int>& neighbours = a.blocks.neighbours(step.from);
      ASSERT_EQ(step.neighbours.size(), neighbours.size());
      int lowest = 0;
      for (std::size_t n = 0; n < neighbours.size(); ++n) {
        const DescentNeighbour& nb = step.neighbours[n];
        EXPECT_EQ(nb.node, neighbours[n]);
        EXPECT_EQ(nb.value, a.fill.values[nb.node - 1]);
        if (!a.blocks.passable(nb.node)) {
          EXPECT_FALSE(nb.enterable) << "impassable node " << nb.node;
        }
        if (nb.enterable && nb.value < step.fromValue &&
            (lowest == 0 || nb.value < a.fill.values[lowest - 1]))
          lowest = nb.node;
      }
      EXPECT_EQ(step.to, lowest) << "step " << k << " from " << step.from;
    }
  }
  EXPECT_GT(stuckRuns, 0);
}

// ---- Detours ------------------------------------------------------------------------------

TEST(ConstructionRecord, DetoursEndInAnAcceptedWindowAndMakeUpTheDetouredPath) {
  int detours = 0, windows = 0, keptStraight = 0;
  for (const Recorded& rec : recordedRuns()) {
    SCOPED_TRACE(rec.c->name);
    const BulldozerArtifacts& a = *rec.run.artifacts;
    const ConstructionRecord& record = *a.construction;
    const OccupancyGrid& map = *a.planningMap;
    const CellWindow whole = CellWindow::whole(map);

    Path joined{rec.c->start};
    joined.insert(joined.end(), rec.run.result.keyPoints.begin(), rec.run.result.keyPoints.end());
    joined.push_back(rec.c->goal);
    EXPECT_EQ(record.joined, joined);

    // The detoured path, put together from the joined points and the recorded detours.
    Path detoured{joined.front()};
    std::size_t next = 0;
    double expanded = 0;
    for (std::size_t i = 1; i < joined.size(); ++i) {
      if (next < record.detours.size() && record.detours[next].segment == static_cast<int>(i - 1)) {
        const DetourRecord& d = record.detours[next++];
        ++detours;
        EXPECT_EQ(d.from, joined[i - 1]);
        EXPECT_EQ(d.to, joined[i]);
        ASSERT_GE(d.detour.size(), 2u);
        EXPECT_EQ(d.detour.front(), d.from);
        EXPECT_EQ(d.detour.back(), d.to);
        EXPECT_FALSE(test::findCollision(map, d.detour).has_value());
        ASSERT_FALSE(d.windows.empty());
        for (std::size_t w = 0; w < d.windows.size(); ++w) {
          const DetourWindow& win = d.windows[w];
          ++windows;
          expanded += static_cast<double>(win.expandedCount);
          const bool accepted = win.outcome == GridDijkstra::Outcome::Found &&
                                (win.window == whole || win.cost < win.boundOutside - 1e-9);
          EXPECT_EQ(accepted, w + 1 == d.windows.size()) << "window " << w;
          if (w > 0) {  // each window holds the one before
            const CellWindow& p = d.windows[w - 1].window;
            EXPECT_TRUE(win.window.x0 <= p.x0 && win.window.y0 <= p.y0 && win.window.x1 >= p.x1 &&
                        win.window.y1 >= p.y1);
            EXPECT_FALSE(win.window == p);
          }
          EXPECT_EQ(win.window == whole, std::isinf(win.boundOutside));
          EXPECT_EQ(win.expanded.size(),
                    std::min(win.expandedCount, DetourWindow::kMaxExpandedRecorded));
          ASSERT_FALSE(win.expanded.empty());
          EXPECT_EQ(win.expanded.front(), cellOf(d.from));  // the search starts at the source
          if (win.outcome == GridDijkstra::Outcome::Found &&
              win.expanded.size() == win.expandedCount) {
            EXPECT_EQ(win.expanded.back(), cellOf(d.to));  // and stops at the target
          }
          for (Cell c : win.expanded)
            EXPECT_TRUE(win.window.contains(c) && map.isFree(c));
        }
        if (d.keptStraight) {
          ++keptStraight;
          EXPECT_EQ(d.detour, (Path{d.from, d.to}));
          EXPECT_GE(d.rejected.size(), 2u);
        }
        detoured.insert(detoured.end(), d.detour.begin() + 1, d.detour.end());
      } else {
        detoured.push_back(joined[i]);
      }
    }
    EXPECT_EQ(next, record.detours.size()) << "detours of no segment";
    EXPECT_EQ(record.detoured, detoured);
    EXPECT_EQ(expanded, rec.run.result.diagnostics.at("detour_expanded"));
  }
  EXPECT_GT(detours, 20);
  EXPECT_GT(windows, detours);  // some windows grew
  EXPECT_GT(keptStraight, 0);
}

// ---- Shortcuts -----------------------------------------------------------------------------

TEST(ConstructionRecord, ShortcutDropsAreFreeAndTurnTheDetouredPathIntoTheFinalOne) {
  int drops = 0;
  for (const Recorded& rec : recordedRuns()) {
    SCOPED_TRACE(rec.c->name);
    const BulldozerArtifacts& a = *rec.run.artifacts;
    const ConstructionRecord& record = *a.construction;
    Path path = record.detoured;
    int pass = 0;
    for (const ShortcutDrop& drop : record.shortcuts) {
      ++drops;
      EXPECT_GE(drop.pass, pass);  // in the order of the passes
      pass = drop.pass;
      EXPECT_FALSE(test::findCollision(*a.planningMap, {drop.from, drop.to}).has_value())
          << "drop of " << drop.dropped.x << "," << drop.dropped.y;
      // The first interior waypoint, from the last drop's place on, with these neighbours.
      auto it = std::find_if(path.begin() + 1, path.end() - 1, [&](const Point2& p) {
        const std::size_t i = static_cast<std::size_t>(&p - path.data());
        return p == drop.dropped && path[i - 1] == drop.from && path[i + 1] == drop.to;
      });
      ASSERT_NE(it, path.end() - 1) << "no waypoint " << drop.dropped.x << "," << drop.dropped.y
                                    << " between the drop's neighbours";
      path.erase(it);
    }
    // The taut stage (on by default) takes the path from there; its record says so.
    ASSERT_TRUE(record.taut.ran);
    EXPECT_EQ(path, record.taut.before);
    EXPECT_EQ(record.taut.after, rec.run.result.path);
    EXPECT_LE(record.taut.lengthAfter, record.taut.lengthBefore);
  }
  EXPECT_GT(drops, 50);
}

}  // namespace
}  // namespace bd
