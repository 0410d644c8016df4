// SPDX-License-Identifier: MIT
// The pipeline as named stages: an observer sees them in order with what each built, and
// bulldoze() runs the same field, blocks and fill stages as the planner.
#include "planner/bulldozer/stages.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "planner/bulldozer/bulldoze.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

// Writes down every stage it is shown and what the state held then.
class StageLog : public PipelineObserver {
 public:
  struct Entry {
    std::string stage;
    bool hasArtifacts = false;
    std::size_t filled = 0;   // fill.values
    std::size_t descent = 0;  // descent's nodes
    std::size_t keyPoints = 0;
    std::size_t pathPoints = 0;
    PlanStatus status = PlanStatus::NoPath;
  };
  void stageDone(std::string_view stage, const PipelineState& s) override {
    Entry e;
    e.stage = std::string(stage);
    e.hasArtifacts = s.artifacts != nullptr;
    if (s.artifacts) {
      e.filled = s.artifacts->fill.values.size();
      e.descent = s.artifacts->descent.size();
    }
    e.keyPoints = s.result.keyPoints.size();
    e.pathPoints = s.result.path.size();
    e.status = s.result.status;
    entries.push_back(e);
  }
  std::vector<std::string> stages() const {
    std::vector<std::string> out;
    for (const Entry& e : entries)
      out.push_back(e.stage);
    return out;
  }
  std::vector<Entry> entries;
};

LoadedMap paperMap(const char* name) {
  return loadMap(test::sourceDir() + "/maps/" + name + ".yaml");
}

TEST(PipelineStages, AnObserverSeesEveryStageInOrderWithWhatItBuilt) {
  const LoadedMap m = paperMap("map3");
  BulldozerPlanner planner;
  StageLog log;
  planner.setObserver(&log);
  const Result r =
      planner.solve({std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, {}},
                    StopCondition::never());
  ASSERT_EQ(r.status, PlanStatus::Success) << r.message;
  EXPECT_EQ(log.stages(),
            (std::vector<std::string>{"inflate", "field", "blocks", "fill", "descent", "corridor",
                                      "optimisation", "detours", "shortcuts", "taut"}));
  // The timings name the same stages in the same order.
  ASSERT_EQ(r.timings.size(), log.entries.size());
  for (std::size_t k = 0; k < r.timings.size(); ++k)
    EXPECT_EQ(r.timings[k].phase, log.entries[k].stage);
  const auto& e = log.entries;
  EXPECT_FALSE(e[0].hasArtifacts);  // inflate: nothing for the goal yet
  EXPECT_TRUE(e[1].hasArtifacts);
  EXPECT_EQ(e[2].filled, 0u);  // blocks: not filled yet
  EXPECT_GT(e[3].filled, 0u);  // fill
  EXPECT_EQ(e[3].descent, 0u);
  EXPECT_GT(e[4].descent, 1u);  // descent
  EXPECT_EQ(e[4].keyPoints, 0u);
  EXPECT_EQ(e[5].keyPoints, 0u);                  // corridor
  EXPECT_EQ(e[6].keyPoints, r.keyPoints.size());  // optimisation
  EXPECT_EQ(e[6].pathPoints, 0u);
  EXPECT_GT(e[7].pathPoints, r.path.size());  // detours, before the shortcuts
  EXPECT_NE(e[8].status, PlanStatus::Success);  // shortcuts: the taut stage is still to come
  EXPECT_EQ(e[9].pathPoints, r.path.size());  // taut
  EXPECT_EQ(e[9].status, PlanStatus::Success);
}

// --stages paper: exactly the paper's stage list (no corridor, no taut), ending with the shortcuts.
TEST(PipelineStages, ThePaperStagesEndWithTheShortcuts) {
  const LoadedMap m = paperMap("map3");
  BulldozerPlanner planner;
  StageLog log;
  planner.setObserver(&log);
  const Result r = planner.solve({std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal,
                                  {{"stages", "paper"}}},
                                 StopCondition::never());
  ASSERT_EQ(r.status, PlanStatus::Success) << r.message;
  const std::vector<std::string> paper{"inflate", "field",        "blocks",  "fill",
                                       "descent", "optimisation", "detours", "shortcuts"};
  EXPECT_EQ(log.stages(), paper);
  // The timings and the progress ("k of 8") count the paper's stages only.
  ASSERT_EQ(r.timings.size(), paper.size());
  for (std::size_t k = 0; k < paper.size(); ++k)
    EXPECT_EQ(r.timings[k].phase, paper[k]);
  EXPECT_EQ(log.entries.back().status, PlanStatus::Success);
  EXPECT_EQ(r.diagnostics.count("taut_moves"), 0u);
  EXPECT_EQ(r.diagnostics.count("corridor_switched"), 0u);
}

TEST(PipelineStages, TheObserverSeesTheStageWhereTheRunEnded) {
  const LoadedMap m = paperMap("map4");
  const auto map = std::make_shared<const OccupancyGrid>(m.grid);
  BulldozerPlanner planner;
  StageLog blocked;
  planner.setObserver(&blocked);
  const Point2 inWall{-5, -5};
  EXPECT_NE(planner.solve({map, inWall, *m.goal, {}}, StopCondition::never()).status,
            PlanStatus::Success);
  EXPECT_EQ(blocked.stages(), std::vector<std::string>{"inflate"});

  // A pocket the geometric descent sees through a wall (test::sealedPocketMap): stuck.
  const OccupancyGrid pocket = test::sealedPocketMap();
  StageLog stuck;
  planner.setObserver(&stuck);
  const Result r = planner.solve({std::make_shared<const OccupancyGrid>(pocket),
                                  {15.5, 5.5},
                                  {35.5, 5.5},
                                  {{"connectivity", "geometric"}, {"fallback", "false"}}},
                                 StopCondition::never());
  ASSERT_EQ(r.status, PlanStatus::LocalMinimum) << r.message;
  EXPECT_EQ(stuck.stages().back(), "descent");
  EXPECT_EQ(stuck.entries.back().status, PlanStatus::LocalMinimum);
}

// `bulldozer bulldoze` and the views run the planner's stages: the same field, blocks and fill.
TEST(PipelineStages, BulldozeBuildsWhatThePlannerBuilds) {
  for (const char* name : {"map1", "map3", "map4", "nested_u"})
    for (const char* fill : {"paper", "flood", "literal"})
      for (const char* connectivity : {"free", "geometric"}) {
        SCOPED_TRACE(std::string(name) + " " + fill + " " + connectivity);
        const LoadedMap m = paperMap(name);
        BulldozerPlanner planner;
        const ParameterSet p{{"fill", fill}, {"connectivity", connectivity}, {"fallback", "false"}};
        const Result r = planner.solve(
            {std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, p},
            StopCondition::never());
        const BulldozerArtifacts* a = r.artifacts.get();
        ASSERT_TRUE(a);
        const BulldozerSettings settings = BulldozerSettings::from(p);
        const Result run = bulldoze(m.grid, *m.goal, settings.blockSize, settings.connectivity,
                                    fillOptionsFor(settings.fill, settings.field), settings.field);
        ASSERT_TRUE(run.artifacts);
        const BulldozerArtifacts& b = *run.artifacts;
        EXPECT_EQ(b.goalBlock, a->goalBlock);
        EXPECT_EQ(b.blocks.values(), a->blocks.values());
        EXPECT_EQ(b.blocks.nodeCount(), a->blocks.nodeCount());
        EXPECT_EQ(b.fill.values, a->fill.values);
        EXPECT_EQ(b.fill.unreachable, a->fill.unreachable);
        EXPECT_EQ(b.fill.initialMinima, a->fill.initialMinima);
        EXPECT_EQ(b.fill.rampTop, a->fill.rampTop);
        EXPECT_EQ(b.fill.cycle.has_value(), a->fill.cycle.has_value());
        ASSERT_EQ(b.fill.trace.size(), a->fill.trace.size());
        for (std::size_t k = 0; k < b.fill.trace.size(); ++k) {
          EXPECT_EQ(b.fill.trace[k].block, a->fill.trace[k].block);
          EXPECT_EQ(b.fill.trace[k].after, a->fill.trace[k].after);
          EXPECT_EQ(b.fill.trace[k].neighbours, a->fill.trace[k].neighbours);
        }
        EXPECT_EQ(b.field.full().data(), a->field.full().data());
      }
}

}  // namespace
}  // namespace bd

namespace bd {
namespace {

std::vector<std::string> phasesOf(const Result& r) {
  std::vector<std::string> out;
  for (const PhaseTiming& t : r.timings)
    out.push_back(t.phase);
  return out;
}

// runStages keeps the books from the list it runs: the timings name exactly those stages, and the
// progress counts them ("k of n" with n the list's length), for the planner's eight and for
// bulldoze()'s three alike; a stage stopped in is named and not reported done.
TEST(PipelineStages, TimingsAndProgressFollowTheListBeingRun) {
  const LoadedMap m = paperMap("map3");
  const Result three = bulldoze(m.grid, *m.goal, 10, Connectivity::Free, FillOptions{});
  EXPECT_EQ(phasesOf(three), (std::vector<std::string>{"field", "blocks", "fill"}));
  ASSERT_TRUE(three.artifacts);
  EXPECT_FALSE(three.artifacts->fill.values.empty());

  std::vector<PlanProgress> seen;
  StopCondition stop = StopCondition::never();
  stop.setProgressObserver([&](const PlanProgress& p) { seen.push_back(p); });
  BulldozerPlanner planner;
  const Result all = planner.solve(
      {std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, {}}, stop);
  ASSERT_TRUE(all.ok()) << all.message;
  EXPECT_EQ(phasesOf(all), bulldozerStageNames());
  ASSERT_EQ(seen.size(), bulldozerStageNames().size());
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].done, static_cast<int>(k) + 1);
    EXPECT_EQ(seen[k].total, static_cast<int>(seen.size()));
    EXPECT_EQ(seen[k].phase, bulldozerStageNames()[k]);
  }
}

}  // namespace
}  // namespace bd
