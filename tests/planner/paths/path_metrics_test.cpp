// SPDX-License-Identifier: MIT
#include "planner/paths/path_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace bd {
namespace {

TEST(PathMetrics, LengthTurnsAndTurning) {
  OccupancyGrid g(20, 20, 0.05);
  const Path p{{1, 1}, {11, 1}, {11, 11}, {1, 11}};
  const PathMetrics m = computePathMetrics(g, p);
  EXPECT_DOUBLE_EQ(m.lengthPx, 30.0);
  EXPECT_DOUBLE_EQ(m.lengthM, 1.5);
  EXPECT_EQ(m.turns, 2);
  EXPECT_NEAR(m.totalTurningRad, std::numbers::pi, 1e-12);
  EXPECT_TRUE(std::isinf(m.minClearancePx));  // nothing blocked
}

TEST(PathMetrics, SmoothnessIsTurningPerMetreWhateverTheSampling) {
  OccupancyGrid g(200, 200, 0.05);
  // A quarter circle of radius 50 px (2.5 m), n chords: n - 1 turns of pi / 2n over n chords of
  // 2 R sin(pi / 4n); densely sampled it tends to the curvature 1 / 2.5 m = 0.4 rad per metre.
  auto arc = [](int n) {
    Path p;
    for (int i = 0; i <= n; ++i) {
      const double a = std::numbers::pi / 2 * i / n;
      p.push_back({100 + 50 * std::cos(a), 100 + 50 * std::sin(a)});
    }
    return p;
  };
  const PathMetrics coarse = computePathMetrics(g, arc(8)), dense = computePathMetrics(g, arc(200));
  const double pi = std::numbers::pi;
  EXPECT_NEAR(coarse.turningPerMetre, 7 * pi / 16 / (8 * 100 * std::sin(pi / 32) * 0.05), 1e-9);
  EXPECT_NEAR(dense.turningPerMetre, 0.4, 0.005);
  EXPECT_GT(dense.turns, coarse.turns);
  EXPECT_DOUBLE_EQ(computePathMetrics(g, {{1, 1}, {9, 1}}).turningPerMetre, 0.0);
  EXPECT_DOUBLE_EQ(computePathMetrics(g, {}).turningPerMetre, 0.0);
}

TEST(PathMetrics, CollinearPointsAreNoTurn) {
  OccupancyGrid g(20, 20);
  const PathMetrics m = computePathMetrics(g, {{1, 1}, {5, 5}, {9, 9}});
  EXPECT_EQ(m.turns, 0);
  EXPECT_DOUBLE_EQ(m.totalTurningRad, 0.0);
}

TEST(PathMetrics, ClearanceIsALowerBoundThatGrowsWithDistance) {
  OccupancyGrid g(40, 40, 0.1);
  for (int r = 0; r < 40; ++r)
    g.setState(20, r, CellState::Occupied);
  const Path near{{15.5, 5.5}, {15.5, 30.5}};  // 4.5 px from the wall's square
  const Path far{{5.5, 5.5}, {5.5, 30.5}};     // 14.5 px
  const PathMetrics a = computePathMetrics(g, near), b = computePathMetrics(g, far);
  EXPECT_NEAR(a.minClearancePx, 4.5, 1e-6);
  EXPECT_NEAR(b.minClearancePx, 14.5, 1e-6);
  EXPECT_NEAR(a.minClearanceM, 0.45, 1e-6);
}

}  // namespace
}  // namespace bd
