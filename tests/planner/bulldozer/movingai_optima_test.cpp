// SPDX-License-Identifier: MIT
// The Moving AI optima as an oracle (issue #25): on a sample of the shipped .scen queries
// (../shared/benchmarks/movingai), A* (8-connected, no corner cutting) equals the file's optimum to
// 1e-6, Bulldozer solves every query, and its length divided by the 8-connected optimum stays under
// what it was measured at (BENCHMARKS.md) plus a margin. The optimum comes from the file: no code
// of the planner library is asked what the right length is. Skipped when the files are not there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "planner/baselines/astar_planner.h"
#include "planner/map/movingai_io.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "tests/support/build_tree.h"
#include "tests/support/path_checks.h"

namespace bd {
namespace {

namespace fs = std::filesystem;

fs::path movingAiDir() {
  return fs::path(bd::test::sourceDir()) / ".." / "shared" / "benchmarks" / "movingai";
}

std::string describePath(const Path& path) {
  std::string text;
  char point[64];
  for (const Point2& p : path) {
    std::snprintf(point, sizeof point, " (%.17g, %.17g)", p.x, p.y);
    text += point;
  }
  return text;
}

struct Measured {
  std::vector<double> ratios;  // Bulldozer / the 8-connected optimum
  double worst = 0.0;
  std::string worstAt;
};

// `sample` queries spread evenly over the file (its buckets are in order, so every bucket of
// path lengths is met).
Measured runScenario(const std::string& scen, int sample, const ParameterSet& parameters) {
  Measured m;
  const auto queries = loadMovingAiScenarios((movingAiDir() / scen).string());
  EXPECT_FALSE(queries.empty());
  if (queries.empty())
    return m;
  const LoadedMap loaded = loadMovingAiMap((movingAiDir() / queries[0].map).string());
  const auto map = std::make_shared<const OccupancyGrid>(loaded.grid);
  BulldozerPlanner bulldozer;
  baselines::AStarPlanner astar;
  for (int k = 0; k < sample; ++k) {
    const MovingAiQuery& q = queries[static_cast<std::size_t>(k) * queries.size() / sample];
    if (q.optimalLength <= 0.0)
      continue;
    const std::string what = scen + " query " + std::to_string(k) + " (bucket " +
                             std::to_string(q.bucket) + ")";
    const Result a = astar.solve({map, q.start, q.goal, {}}, StopCondition::never());
    EXPECT_EQ(a.status, PlanStatus::Success) << what;
    EXPECT_NEAR(pathLength(a.path), q.optimalLength, 1e-6) << what;
    const Result b = bulldozer.solve({map, q.start, q.goal, parameters}, StopCondition::never());
    EXPECT_EQ(b.status, PlanStatus::Success) << what << ": " << b.message;
    if (!b.ok())
      continue;
    const auto collision = test::findCollision(*map, b.path);
    EXPECT_FALSE(collision.has_value()) << what << ": " << collision.value_or("") << "\n"
                                        << describePath(b.path);
    const double ratio = pathLength(b.path) / q.optimalLength;
    m.ratios.push_back(ratio);
    if (ratio > m.worst) {
      m.worst = ratio;
      m.worstAt = what;
    }
  }
  std::sort(m.ratios.begin(), m.ratios.end());
  return m;
}

void report(const char* what, const Measured& m) {
  if (m.ratios.empty())
    return;
  std::printf("[movingai %s] %zu queries; Bulldozer / 8-connected optimum: median %.4f, worst %.4f "
              "(%s)\n",
              what, m.ratios.size(), m.ratios[m.ratios.size() / 2], m.worst, m.worstAt.c_str());
}

constexpr int kSample = 25;
// Measured on the sample at 513a132+: maze worst 0.9262 (median 0.8984), random worst 1.0623
// (median 0.9853, 9 of 25 above 1.00; with --stages paper 1.3243 and 1.1413). Re-measured after
// the corridor retry's homotopy test and the taut pull round the clearance's pixels: the same
// (neither changes a path here). Why random512 is above 1.00: BENCHMARKS.md, Moving AI optima.
constexpr double kMazeWorst = 0.94;
constexpr double kRandomWorst = 1.075;
constexpr double kRandomMedian = 1.00;

// Bounds measured on the sample (issue #25, BENCHMARKS.md) with a margin of about 0.01. The
// issue's aim is <= 1.00 everywhere (a taut path in the right corridor is never longer than the
// grid optimum); random512's clutter is not there yet.
TEST(MovingAiOptima, MazeQueriesAreSolvedNoLongerThanTheGridOptimum) {
  if (!fs::exists(movingAiDir() / "maze512-4-0.map.scen"))
    GTEST_SKIP() << "no " << (movingAiDir() / "maze512-4-0.map.scen");
  const Measured m = runScenario("maze512-4-0.map.scen", kSample, {});
  report("maze512-4-0", m);
  ASSERT_EQ(m.ratios.size(), static_cast<std::size_t>(kSample));
  EXPECT_LE(m.worst, kMazeWorst) << m.worstAt;
}

TEST(MovingAiOptima, RandomQueriesAreSolvedWithinTheMeasuredBound) {
  if (!fs::exists(movingAiDir() / "random512-25-0.map.scen"))
    GTEST_SKIP() << "no " << (movingAiDir() / "random512-25-0.map.scen");
  const Measured m = runScenario("random512-25-0.map.scen", kSample, {});
  report("random512-25-0", m);
  ASSERT_EQ(m.ratios.size(), static_cast<std::size_t>(kSample));
  EXPECT_LE(m.worst, kRandomWorst) << m.worstAt;
  EXPECT_LE(m.ratios[m.ratios.size() / 2], kRandomMedian);
  const Measured paper = runScenario("random512-25-0.map.scen", kSample, {{"stages", "paper"}});
  report("random512-25-0, paper stages", paper);
}

// --reroute (off by default: 1.8x the paper stages' CPU time here): each stretch of six waypoints
// re-routed by the grid's shortest path in its box and pulled taut, and the aim (<= 1.00 on
// every query) is met on the random map: measured median 0.9242, worst 0.9864.
TEST(MovingAiOptima, RandomQueriesWithTheRerouteAreNoLongerThanTheGridOptimum) {
  if (!fs::exists(movingAiDir() / "random512-25-0.map.scen"))
    GTEST_SKIP() << "no " << (movingAiDir() / "random512-25-0.map.scen");
  const Measured m = runScenario("random512-25-0.map.scen", kSample, {{"reroute", "true"}});
  report("random512-25-0, reroute", m);
  ASSERT_EQ(m.ratios.size(), static_cast<std::size_t>(kSample));
  EXPECT_LE(m.worst, 1.00) << m.worstAt;
  EXPECT_LE(m.ratios[m.ratios.size() / 2], 0.93);
}

}  // namespace
}  // namespace bd
