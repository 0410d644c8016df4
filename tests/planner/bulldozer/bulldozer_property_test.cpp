// SPDX-License-Identifier: MIT
// The product's promise, checked on maps the tests make: on every solvable random map the Bulldozer
// planner returns a collision-free path from start to goal (checked by dense sampling, not by the
// planner's own test), and NoPath on every unsolvable one. Also reports the path length relative
// to an any-angle reference (8-connected Dijkstra shortened by line of sight).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "planner/bulldozer/bulldozer_planner.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

struct Outcome {
  int solvable = 0, unsolvable = 0;
  std::vector<double> ratios;
  std::vector<std::string> worst;
};

void runFamily(test::MapFamily family, int count, const ParameterSet& parameters, Outcome& out) {
  BulldozerPlanner planner;
  for (int i = 0; i < count; ++i) {
    test::Scenario s = test::makeScenario(family, static_cast<std::uint64_t>(i));
    s.map.setResolution(0.05);
    auto map = std::make_shared<const OccupancyGrid>(s.map);
    // Every fourth map with a robot radius, to exercise the inflation (narrow gaps may close).
    const double radiusPx = i % 4 == 3 ? 1.5 : 0.0;
    ParameterSet p = parameters;
    p.set("robot-radius", std::to_string(radiusPx * 0.05));
    const OccupancyGrid inflated = test::inflateBruteForce(s.map, radiusPx);
    const Result r = planner.solve({map, s.start, s.goal, p}, StopCondition::never());
    if (!inflated.isFree(s.start) || !inflated.isFree(s.goal)) {
      EXPECT_TRUE(r.status == PlanStatus::StartInvalid || r.status == PlanStatus::GoalInvalid)
          << s.describe() << " " << toString(r.status);
      continue;
    }
    if (!test::reachable(inflated, s.start, s.goal)) {
      ++out.unsolvable;
      // Too narrow for the robot when free space joins them, else no path at all.
      const bool joined = test::reachable(s.map, s.start, s.goal);
      EXPECT_EQ(r.status, joined && radiusPx > 0 ? PlanStatus::TooNarrow : PlanStatus::NoPath)
          << s.describe();
      continue;
    }
    ++out.solvable;
    ASSERT_EQ(r.status, PlanStatus::Success) << s.describe() << ": " << r.message;
    // The block descent itself reaches the goal's block: the grid Dijkstra that finishes a stuck
    // descent (the "fallback" parameter) would hide a broken descent behind a found path.
    EXPECT_EQ(r.diagnostics.count("fallback"), 0u)
        << s.describe() << ": the descent got stuck and the fallback finished it";
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.front(), s.start) << s.describe();
    EXPECT_EQ(r.path.back(), s.goal) << s.describe();
    const auto collision = test::findCollision(inflated, r.path);
    EXPECT_FALSE(collision.has_value()) << s.describe() << ": " << collision.value_or("");
    // The radius holds against the obstacles' squares on the map as it is.
    const auto tooClose = test::findClearanceBelow(s.map, r.path, radiusPx - 1e-9, 0.05);
    EXPECT_FALSE(tooClose.has_value()) << s.describe() << ": " << tooClose.value_or("");
    const auto reference = test::anyAngleReferenceLength(inflated, s.start, s.goal);
    ASSERT_TRUE(reference.has_value());
    const double ratio = *reference > 1e-9 ? pathLength(r.path) / *reference : 1.0;
    out.ratios.push_back(ratio);
    if (ratio > 1.3)
      out.worst.push_back(s.describe() + " ratio " + std::to_string(ratio));
  }
}

// Runs every family with `parameters`, checks success, collision-freedom and NoPath (in
// runFamily), prints the length ratios and returns them sorted.
std::vector<double> runAll(const ParameterSet& parameters, const char* what) {
  Outcome out;
  const int perFamily = 75;  // 7 families x 75 = 525 maps
  for (int f = 0; f < test::kMapFamilyCount; ++f)
    runFamily(static_cast<test::MapFamily>(f), perFamily, parameters, out);
  EXPECT_GE(out.solvable + out.unsolvable, 500);
  EXPECT_GE(out.unsolvable, test::kMapFamilyCount);  // the Sealed family at least
  std::sort(out.ratios.begin(), out.ratios.end());
  if (out.ratios.empty())
    return out.ratios;
  std::printf(
      "[bulldozer %s] %d solvable, %d unsolvable maps; length / any-angle reference: median "
      "%.4f, 90%% %.4f, worst %.4f\n",
      what, out.solvable, out.unsolvable, out.ratios[out.ratios.size() / 2],
      out.ratios[out.ratios.size() * 9 / 10], out.ratios.back());
  for (const auto& w : out.worst)
    std::printf("  %s\n", w.c_str());
  return out.ratios;
}

// The defaults (paper ramp, free connectivity, GWO): what the planner achieves plus a margin,
// median within 1.05 and worst within 1.30 of the any-angle reference, is asserted (measured in
// BENCHMARKS.md; a descent that leaves the way, or a detour that is not the shortest, shows here).
TEST(BulldozerProperty, SolvesEverySolvableRandomMapWithACollisionFreePath) {
  const std::vector<double> ratios = runAll({}, "defaults");
  ASSERT_FALSE(ratios.empty());
  EXPECT_LE(ratios[ratios.size() / 2], 1.05);
  EXPECT_LE(ratios.back(), 1.30);
}

// Priority-Flood fills a basin only to its spill level, so the descent leaves by the lowest exit,
// not the nearest: paths are longer (the ratios are printed, not held to the aim), but every one
// must still be found and collision-free.
TEST(BulldozerProperty, FloodFillAlsoSolvesEverySolvableMap) {
  const std::vector<double> ratios = runAll({{"fill", "flood"}}, "flood");
  ASSERT_FALSE(ratios.empty());
}

}  // namespace
}  // namespace bd
