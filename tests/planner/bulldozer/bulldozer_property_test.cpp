// SPDX-License-Identifier: MIT
// The product's promise, checked on maps the tests make: on every solvable random map the Bulldozer
// planner returns a collision-free path from start to goal (checked by dense sampling, not by the
// planner's own test), and NoPath on every unsolvable one. The path length is held against the
// exact any-angle optimum (tests/support/any_angle_oracle.h: a visibility graph with its own
// segment test, no planner code; issue #25), no block search may fall back to a Dijkstra region,
// and the share of the joined path made of detours is bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "planner/bulldozer/bulldozer_planner.h"
#include "tests/support/any_angle_oracle.h"
#include "tests/support/path_checks.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

struct Case {
  double ratio = 0.0;
  std::string what;
};

struct Outcome {
  int solvable = 0, unsolvable = 0;
  std::vector<double> ratios;
  std::vector<Case> cases;
  double worstDetourShare = 0.0;
  std::string worstDetourShareAt;
  double oracleMs = 0.0;
};

double diagnostic(const Result& r, const char* name) {
  const auto it = r.diagnostics.find(name);
  return it == r.diagnostics.end() ? 0.0 : it->second;
}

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
    // Every block of the descent offered its own pixels to the optimiser (no Dijkstra region).
    EXPECT_EQ(diagnostic(r, "region_fallbacks"), 0.0) << s.describe();
    const double detoured = diagnostic(r, "detoured_length_px");
    const double share = detoured > 0.0 ? diagnostic(r, "detour_length_px") / detoured : 0.0;
    if (share > out.worstDetourShare) {
      out.worstDetourShare = share;
      out.worstDetourShareAt = s.describe();
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto optimum = test::anyAngleOptimumLength(inflated, s.start, s.goal);
    out.oracleMs +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(optimum.has_value()) << s.describe();
    // No path is shorter than the optimum (up to the taut path's corner offsets).
    EXPECT_GE(pathLength(r.path), *optimum - 1e-6) << s.describe();
    const double ratio = *optimum > 1e-9 ? pathLength(r.path) / *optimum : 1.0;
    out.ratios.push_back(ratio);
    out.cases.push_back({ratio, s.describe() + (radiusPx > 0 ? " radius 1.5 px" : "")});
  }
}

// Measured 0.606 (Maze seed 37, the defaults and --stages paper alike: the share is taken when the
// detours are joined, before the shortcuts and the taut path could hide it).
constexpr double kMaxDetourShare = 0.65;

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
      "[bulldozer %s] %d solvable, %d unsolvable maps; length / any-angle optimum: median "
      "%.4f, 90%% %.4f, worst %.4f; largest detour share %.3f (%s); oracle %.0f ms\n",
      what, out.solvable, out.unsolvable, out.ratios[out.ratios.size() / 2],
      out.ratios[out.ratios.size() * 9 / 10], out.ratios.back(), out.worstDetourShare,
      out.worstDetourShareAt.c_str(), out.oracleMs);
  std::sort(out.cases.begin(), out.cases.end(),
            [](const Case& a, const Case& b) { return a.ratio > b.ratio; });
  for (std::size_t k = 0; k < std::min<std::size_t>(10, out.cases.size()); ++k)
    std::printf("  %.4f %s\n", out.cases[k].ratio, out.cases[k].what.c_str());
  // Measured (BENCHMARKS.md, issue #25) and held with a margin: detours make at most this share
  // of the joined path.
  EXPECT_LE(out.worstDetourShare, kMaxDetourShare) << out.worstDetourShareAt;
  return out.ratios;
}

// The defaults (paper ramp, free connectivity, GWO, the taut path): issue #25's targets, median
// within 1.02 and worst within 1.05 of the exact any-angle optimum, are asserted (measured in
// BENCHMARKS.md; a descent that leaves the way, or a detour that is not the shortest, shows here).
TEST(BulldozerProperty, SolvesEverySolvableRandomMapWithACollisionFreePath) {
  const std::vector<double> ratios = runAll({}, "defaults");
  ASSERT_FALSE(ratios.empty());
  EXPECT_LE(ratios[ratios.size() / 2], 1.02);
  EXPECT_LE(ratios.back(), 1.05);
}

// The paper's construction alone (--stages paper): what it achieved before issue #25, held where it
// was (median within 1.05, worst within 1.30).
TEST(BulldozerProperty, ThePaperStagesAloneSolveEverySolvableMap) {
  const std::vector<double> ratios = runAll({{"stages", "paper"}}, "paper stages");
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

// The P3-DX profile (robot-radius 0.25 m + clearance 0.10 m: 5 + 2 px at 0.05 m/px) against the
// optimum where the robot keeps radius + clearance, on the maps where the start and the goal are
// joined there. The radius is kept as the inflation measures it (pixel squares), the clearance as
// the clearance field does (from the path's points, test-checked here with the test's own
// distance): the exact optimum of that space lies between the optima on the map inflated (pixel
// squares, the test's brute force) by 7 - sqrt(2) px and by 7 px, so the ratio is taken against
// both: against 7 - sqrt(2) px it is never below the true one, against 7 px never above. Issue
// #25's aim (median within 1.02, worst within 1.05) is met for the median and nearly for the
// worst: measured (BENCHMARKS.md) the true median lies in [1.0000, 1.0183], the worst in [1.0158,
// 1.0537] (Clutter seed 34), held at 1.019 / 1.0005 (the medians against 7 - sqrt 2 and 7 px) and
// 1.06 / 1.02 (the worst). Before the fourth session: median [1.0025, 1.0220], worst [1.0885,
// 1.1324] (Clutter seed 73): the taut pull refused moves in stretches whose pixels' lower bound
// lacks the clearance, and the corridor took gaps between the radius and the radius plus the
// clearance (comfort_edges.h). Paths lacking the clearance somewhere (the cost lets the path
// through a narrow stretch) are counted, not compared.
TEST(BulldozerProperty, TheP3dxProfileAgainstTheOptimumWithRadiusAndClearance) {
  BulldozerPlanner planner;
  constexpr double kRadiusPx = 5.0, kWantPx = 7.0;
  ParameterSet p;
  p.set("robot-radius", "0.25");
  p.set("clearance", "0.10");
  std::vector<double> high, low;  // against 7 - sqrt(2) px (>= the true ratio) and 7 px (<=)
  std::vector<Case> cases;
  int compared = 0, lacking = 0;
  for (int f = 0; f < test::kMapFamilyCount; ++f)
    for (int i = 0; i < 75; ++i) {
      test::Scenario s =
          test::makeScenario(static_cast<test::MapFamily>(f), static_cast<std::uint64_t>(i));
      s.map.setResolution(0.05);
      const OccupancyGrid radius = test::inflateBruteForce(s.map, kRadiusPx);
      if (!radius.isFree(s.start) || !radius.isFree(s.goal) ||
          !test::reachable(radius, s.start, s.goal))
        continue;  // the radius alone closes it (the defaults' test covers TooNarrow)
      const Result r =
          planner.solve({std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, p},
                        StopCondition::never());
      ASSERT_EQ(r.status, PlanStatus::Success) << s.describe() << ": " << r.message;
      const auto collision = test::findCollision(radius, r.path);
      ASSERT_FALSE(collision.has_value()) << s.describe() << ": " << collision.value_or("");
      EXPECT_EQ(diagnostic(r, "region_fallbacks"), 0.0) << s.describe();
      const OccupancyGrid wide = test::inflateBruteForce(s.map, kWantPx);
      if (!wide.isFree(s.start) || !wide.isFree(s.goal) || !test::reachable(wide, s.start, s.goal))
        continue;  // no room for the clearance somewhere on every way
      ++compared;
      if (diagnostic(r, "clearance_met") != 1.0) {
        ++lacking;
        continue;
      }
      // The planner's claim, checked with the test's own distance to the obstacles' squares.
      const auto close = test::findClearanceBelow(s.map, r.path, kWantPx - 1e-6, 0.05);
      EXPECT_FALSE(close.has_value()) << s.describe() << ": " << close.value_or("");
      const OccupancyGrid narrow = test::inflateBruteForce(s.map, kWantPx - std::sqrt(2.0));
      const auto below = test::anyAngleOptimumLength(narrow, s.start, s.goal);
      const auto above = test::anyAngleOptimumLength(wide, s.start, s.goal);
      ASSERT_TRUE(below && above) << s.describe();
      const double length = pathLength(r.path);
      EXPECT_GE(length, *below - 1e-6) << s.describe();
      high.push_back(length / *below);
      low.push_back(length / *above);
      cases.push_back({high.back(), s.describe()});
    }
  ASSERT_FALSE(high.empty());
  std::sort(high.begin(), high.end());
  std::sort(low.begin(), low.end());
  std::sort(cases.begin(), cases.end(),
            [](const Case& a, const Case& b) { return a.ratio > b.ratio; });
  std::printf(
      "[bulldozer p3dx] %d maps joined with the clearance, %d paths lacking it somewhere; length / "
      "optimum with radius + clearance, at most (against 7 - sqrt 2 px): median %.4f, 90%% %.4f, "
      "worst %.4f; at least (against 7 px): median %.4f, worst %.4f\n",
      compared, lacking, high[high.size() / 2], high[high.size() * 9 / 10], high.back(),
      low[low.size() / 2], low.back());
  for (std::size_t k = 0; k < std::min<std::size_t>(10, cases.size()); ++k)
    std::printf("  %.4f %s\n", cases[k].ratio, cases[k].what.c_str());
  EXPECT_GT(compared, 100);
  EXPECT_LE(high[high.size() / 2], 1.019);
  EXPECT_LE(low[low.size() / 2], 1.0005);
  EXPECT_LE(high.back(), 1.06);
  EXPECT_LE(low.back(), 1.02);
}

// Two P3-DX plans whose path kept the clearance but touched pixels whose lower bound lacks it:
// the taut stage refused every move there (pulled round the radius' obstacles they cost more), so
// Maze seed 32 stayed at 1.0101 and Clutter seed 21 at 1.0556 of the optimum on the map inflated
// by 7 px. Pulled round the pixels short of the clearance first, both reach it.
TEST(BulldozerProperty, AnUncomfortableStretchIsPulledRoundTheClearancesPixels) {
  BulldozerPlanner planner;
  ParameterSet p;
  p.set("robot-radius", "0.25");
  p.set("clearance", "0.10");
  for (auto [family, seed] : {std::pair{test::MapFamily::Maze, 32},
                              std::pair{test::MapFamily::Clutter, 21}}) {  // (see below: 73)
    test::Scenario s = test::makeScenario(family, static_cast<std::uint64_t>(seed));
    s.map.setResolution(0.05);
    const Result r = planner.solve(
        {std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, p}, StopCondition::never());
    ASSERT_EQ(r.status, PlanStatus::Success) << s.describe();
    EXPECT_EQ(diagnostic(r, "clearance_met"), 1.0) << s.describe();
    const auto wide =
        test::anyAngleOptimumLength(test::inflateBruteForce(s.map, 7.0), s.start, s.goal);
    ASSERT_TRUE(wide) << s.describe();
    EXPECT_LE(pathLength(r.path), *wide * (1.0 + 1e-6)) << s.describe();
  }
}

// Clutter seed 73 with the P3-DX: the block graph (on the map inflated by the radius alone) has a
// chain through a gap between 5 and 7 px wide; the path built through it kept the clearance the
// long way round (1.0885 of the 7 px optimum; pulled taut on the 7 px map it did not move). The
// corridor stage now also takes the shortest chain on the edges that keep the clearance, builds
// both and keeps the shorter: the 7 px optimum.
TEST(BulldozerProperty, TheCorridorKeepsTheClearanceWhereAGapDoesNot) {
  test::Scenario s = test::makeScenario(test::MapFamily::Clutter, 73);
  s.map.setResolution(0.05);
  ParameterSet p;
  p.set("robot-radius", "0.25");
  p.set("clearance", "0.10");
  BulldozerPlanner planner;
  const Result r = planner.solve({std::make_shared<const OccupancyGrid>(s.map), s.start, s.goal, p},
                                 StopCondition::never());
  ASSERT_EQ(r.status, PlanStatus::Success);
  EXPECT_EQ(diagnostic(r, "clearance_met"), 1.0);
  EXPECT_GT(diagnostic(r, "corridor_comfort_px"), 0.0);
  const auto wide =
      test::anyAngleOptimumLength(test::inflateBruteForce(s.map, 7.0), s.start, s.goal);
  ASSERT_TRUE(wide);
  EXPECT_LE(pathLength(r.path), *wide * (1.0 + 1e-6));
}

}  // namespace
}  // namespace bd
