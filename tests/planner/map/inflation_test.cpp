// SPDX-License-Identifier: MIT
#include "planner/map/inflation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "planner/core/input_error.h"
#include "planner/map/distance_field.h"
#include "tests/support/path_checks.h"

namespace bd {
namespace {

// The distance between the closed squares of two cells, from the squares' corners: independent of
// the transform's "grown by the 8 neighbours" shortcut.
double squareGap(int c, int r, int c2, int r2) {
  const double gx = std::max({0.0, double(c2) - (c + 1), double(c) - (c2 + 1)});
  const double gy = std::max({0.0, double(r2) - (r + 1), double(r) - (r2 + 1)});
  return std::hypot(gx, gy);
}

TEST(Inflation, IsADiscAroundTheObstaclesSquareNotASquare) {
  OccupancyGrid map(11, 11, 0.1);
  map.setState(5, 5, CellState::Occupied);
  const OccupancyGrid out = inflate(map, 0.25);     // 2.5 cells
  EXPECT_EQ(out.state(8, 5), CellState::Occupied);  // squares 2 apart
  EXPECT_EQ(out.state(8, 7), CellState::Occupied);  // sqrt(5) = 2.24
  EXPECT_EQ(out.state(8, 8), CellState::Free);      // sqrt(8) = 2.83: a square would block it
  EXPECT_EQ(out.state(9, 5), CellState::Free);      // 3
  EXPECT_EQ(out.count(CellState::Occupied), 45u);   // 7 x 7 less the four corners
}

// Issue #11: with the P3-DX's 0.25 m on a 0.05 m/px map the old rule (centre to centre) left cell
// (4, 4) free beside an obstacle at (0, 0): its centre is 4.95 px from the obstacle's square and
// its corner 4.24 px, so a path through it passed 0.21-0.245 m from the obstacle.
TEST(Inflation, HoldsTheRadiusAgainstTheObstaclesSquare) {
  OccupancyGrid map(12, 12, 0.05);
  map.setState(0, 0, CellState::Occupied);
  const OccupancyGrid out = inflate(map, 0.25);  // r = 5 cells
  EXPECT_EQ(out.state(4, 4), CellState::Occupied);
  EXPECT_EQ(out.state(5, 0), CellState::Occupied);  // its square 4 px from the obstacle's
  EXPECT_EQ(out.state(6, 0), CellState::Free);      // exactly 5: keeps the radius
  EXPECT_EQ(out.state(5, 4), CellState::Free);      // exactly 5 (3-4-5)
  EXPECT_EQ(out.state(4, 5), CellState::Free);
  // Every point of every free square keeps 5 px from the obstacle's square [0, 1]^2.
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c)
      if (out.isFree(c, r))
        EXPECT_GE(squareGap(c, r, 0, 0), 5.0 - 1e-12) << c << "," << r;
}

TEST(Inflation, MatchesBruteForceOnRandomMaps) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 30), h = 5 + static_cast<int>(rng() % 30);
    OccupancyGrid map(w, h, 0.05);
    const double density = (rng() % 10) / 100.0;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& c : map.cells().data()) {
      const double x = u(rng);
      c = x < density ? CellState::Occupied
                      : (x < density * 1.3 ? CellState::Unknown : CellState::Free);
    }
    for (double radiusCells : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.3, 5.0, 7.0, 12.0}) {
      for (bool fromUnknown : {true, false}) {
        const OccupancyGrid fast = inflate(map, radiusCells * 0.05, fromUnknown);
        const OccupancyGrid slow = test::inflateBruteForce(map, radiusCells, fromUnknown);
        ASSERT_EQ(fast, slow) << "trial " << trial << " r " << radiusCells << " unknown "
                              << fromUnknown;
      }
    }
  }
}

TEST(Inflation, SquareDistancesMatchBruteForce) {
  OccupancyGrid map(9, 7);
  map.setState(1, 1, CellState::Occupied);
  map.setState(8, 6, CellState::Occupied);
  const Grid2D<double> d = squaredSquareDistance(map);
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 9; ++c) {
      const double g = std::min(squareGap(c, r, 1, 1), squareGap(c, r, 8, 6));
      EXPECT_NEAR(d(c, r), g * g, 1e-12) << c << "," << r;
    }
}

TEST(Inflation, SquaredDistancesMatchBruteForce) {
  OccupancyGrid map(9, 7);
  map.setState(1, 1, CellState::Occupied);
  map.setState(8, 6, CellState::Occupied);
  const Grid2D<double> d = squaredCentreDistance(map);
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 9; ++c) {
      const double a = (c - 1) * (c - 1) + (r - 1) * (r - 1);
      const double b = (c - 8) * (c - 8) + (r - 6) * (r - 6);
      EXPECT_EQ(d(c, r), std::min(a, b)) << c << "," << r;
    }
  }
  EXPECT_GT(squaredCentreDistance(OccupancyGrid(3, 3))(1, 1), 1e12) << "no obstacle";
}

TEST(Inflation, KeepsUnknownAndRejectsBadRadii) {
  OccupancyGrid map(5, 1, 1.0);
  map.setState(0, 0, CellState::Unknown);
  EXPECT_EQ(inflate(map, 1.0).state(0, 0), CellState::Unknown);
  EXPECT_EQ(inflate(map, 1.0).state(1, 0), CellState::Occupied);
  EXPECT_EQ(inflate(map, 1.0, false).state(1, 0), CellState::Free);
  EXPECT_EQ(inflate(map, 0.0), map);
  EXPECT_THROW(inflate(map, -1.0), InputError);
  EXPECT_THROW(inflate(map, std::nan("")), InputError);
}

}  // namespace
}  // namespace bd
