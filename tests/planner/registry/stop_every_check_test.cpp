// SPDX-License-Identifier: MIT
// A stop condition that fires at the n-th check, for every n from 1 to the number of checks an
// uninterrupted plan makes: every such run ends Cancelled (or Timeout) with no path, whatever
// phase it was in, for the Bulldozer planner (every phase of its pipeline) and every baseline.
// The checks are counted by the condition itself (StopCondition::withProbe), not by the planner.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/registry/planner_registry.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

using Reason = StopCondition::Reason;

// Counts its checks in `calls`; from the `fireAt`-th on (1-based, 0: never) it says `reason`,
// as a real cancel or deadline keeps saying once it has fired.
StopCondition stopAtCheck(const std::shared_ptr<std::atomic<long>>& calls, long fireAt,
                          Reason reason) {
  return StopCondition::withProbe([calls, fireAt, reason] {
    const long n = ++*calls;
    return fireAt > 0 && n >= fireAt ? reason : Reason::None;
  });
}

// The checks an uninterrupted solve of `problem` makes; the run must be the one `never` gives.
long countChecks(Planner& planner, const Problem& problem, const Result& uninterrupted) {
  auto calls = std::make_shared<std::atomic<long>>(0);
  const Result counted = planner.solve(problem, stopAtCheck(calls, 0, Reason::None));
  EXPECT_EQ(counted.status, uninterrupted.status);
  EXPECT_EQ(counted.path, uninterrupted.path);
  return calls->load();
}

// Stops `planner` at every check in turn, alternating Cancelled and Timeout, and checks each run
// ends with that status and nothing of a path. Returns how often each phase saw the stop.
std::map<std::string, int> stopAtEveryCheck(Planner& planner, const Problem& problem, long total) {
  std::map<std::string, int> phases;
  auto calls = std::make_shared<std::atomic<long>>(0);
  for (long n = 1; n <= total; ++n) {
    calls->store(0);
    const Reason reason = n % 2 ? Reason::Cancelled : Reason::Timeout;
    const Result r = planner.solve(problem, stopAtCheck(calls, n, reason));
    const PlanStatus want =
        reason == Reason::Cancelled ? PlanStatus::Cancelled : PlanStatus::Timeout;
    EXPECT_EQ(r.status, want) << planner.name() << ": stopped at check " << n << " of " << total
                              << " (" << r.stoppedIn << "): " << toString(r.status) << ", "
                              << r.message;
    EXPECT_TRUE(r.path.empty()) << planner.name() << ": check " << n << " left " << r.path.size()
                                << " waypoints";
    EXPECT_TRUE(r.segmentKinds.empty()) << planner.name() << ": check " << n;
    // The points chosen so far are a partial path too (the canvas draws them).
    EXPECT_TRUE(r.keyPoints.empty()) << planner.name() << ": check " << n << " (" << r.stoppedIn
                                     << ") left " << r.keyPoints.size() << " key points";
    EXPECT_GE(calls->load(), n) << planner.name() << ": stopped before check " << n;
    ++phases[r.stoppedIn];
  }
  return phases;
}

// A U-trap with the start inside: the fill raises the trap, the descent leaves it, and the
// points chosen in the blocks need detours around the U's arms.
Problem bulldozerProblem() {
  test::Scenario s = test::makeScenario(test::MapFamily::UTrapInside, 4);
  s.map.setResolution(0.05);
  return {std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, {}};
}

TEST(StopEveryCheck, BulldozerEndsCancelledWithNoPathAtEveryCheckOfEveryPhase) {
  BulldozerPlanner planner;
  const Problem problem = bulldozerProblem();
  const Result full = planner.solve(problem, StopCondition::never());
  ASSERT_EQ(full.status, PlanStatus::Success) << full.message;
  ASSERT_GT(full.diagnostics.at("detours"), 0) << "the map must exercise the detours";
  const long total = countChecks(planner, problem, full);
  const std::map<std::string, int> phases = stopAtEveryCheck(planner, problem, total);
  std::printf("[bulldozer] %ld checks:", total);
  for (const auto& [phase, n] : phases)
    std::printf(" %s %d", phase.c_str(), n);
  std::printf("\n");
  const std::set<std::string> pipeline{"inflate",      "field",   "blocks",    "fill",
                                       "descent",      "corridor", "optimisation", "detours",
                                       "shortcuts",    "taut"};
  for (const std::string& phase : pipeline)
    EXPECT_GT(phases.count(phase) ? phases.at(phase) : 0, 0) << "no check in the " << phase;
  for (const auto& [phase, n] : phases)
    EXPECT_TRUE(pipeline.count(phase)) << "a stop in \"" << phase << "\", not a phase";
  // The stopped runs left nothing behind in the planner's caches: the same path again.
  EXPECT_EQ(planner.solve(problem, StopCondition::never()).path, full.path);
}

Problem withSmallBudget(const Planner& planner, Problem problem) {
  for (const ParameterSpec& spec : planner.parameters())
    if (spec.name == "samples")
      problem.parameters.set("samples", "60");
  return problem;
}

// Every baseline on a map they all solve or fail on quickly: a short wall across the way.
TEST(StopEveryCheck, EveryBaselineEndsCancelledWithNoPathAtEveryCheck) {
  auto map = std::make_shared<OccupancyGrid>(100, 100, 0.05);
  for (int y = 44; y < 56; ++y)
    for (int x = 48; x < 52; ++x)
      map->setState(x, y, CellState::Occupied);
  const Problem problem{map, {20.5, 45.5}, {85.5, 52.5}, {}};
  int baselines = 0;
  for (const std::string& name : plannerNames()) {
    if (name == "bulldozer")
      continue;
    ++baselines;
    auto planner = makePlanner(name);
    // The sampling planners with a small budget: every one of their checks is a run of its own.
    const Problem small = withSmallBudget(*planner, problem);
    const Result full = planner->solve(small, StopCondition::never());
    const long total = countChecks(*planner, small, full);
    std::printf("[%s] %s, %ld checks\n", name.c_str(), toString(full.status), total);
    EXPECT_GT(total, 0) << name << " never checks its stop condition";
    stopAtEveryCheck(*planner, small, total);
  }
  EXPECT_GE(baselines, 4);
}

}  // namespace
}  // namespace bd
