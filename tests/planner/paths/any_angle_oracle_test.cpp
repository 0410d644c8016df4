// SPDX-License-Identifier: MIT
// The test oracle itself (tests/support/any_angle_oracle.h), on maps whose optimum is known by hand,
// and its segment test against dense sampling (issue #25).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/any_angle_oracle.h"

namespace bd {
namespace {

OccupancyGrid openMap(int w, int h) { return OccupancyGrid(w, h, 0.05); }

void block(OccupancyGrid& map, int c0, int r0, int c1, int r1) {  // inclusive
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      map.setState(c, r, CellState::Occupied);
}

TEST(AnyAngleOracle, OnAnOpenMapTheOptimumIsTheStraightLine) {
  const OccupancyGrid map = openMap(30, 20);
  const auto length = test::anyAngleOptimumLength(map, {1.5, 2.25}, {27.75, 18.5});
  ASSERT_TRUE(length.has_value());
  EXPECT_NEAR(*length, distance({1.5, 2.25}, {27.75, 18.5}), 1e-12);
}

TEST(AnyAngleOracle, RoundTheEndOfAWallTheOptimumTouchesBothCornersOfItsEnd) {
  OccupancyGrid map = openMap(20, 20);
  block(map, 10, 0, 10, 14);  // column 10, rows 0..14: its end is the edge (10,15)-(11,15)
  const Point2 s{5.5, 5.5}, g{15.5, 5.5};
  const double expected = distance(s, {10, 15}) + 1.0 + distance({11, 15}, g);
  const auto length = test::anyAngleOptimumLength(map, s, g);
  ASSERT_TRUE(length.has_value());
  EXPECT_NEAR(*length, expected, 1e-9);
}

TEST(AnyAngleOracle, ThroughAPinchThereIsNoWay) {
  OccupancyGrid map = openMap(2, 2);
  map.setState(0, 0, CellState::Occupied);
  map.setState(1, 1, CellState::Occupied);  // (0,1) and (1,0) touch at the vertex (1,1) only
  EXPECT_FALSE(test::anyAngleOptimumLength(map, {0.5, 1.5}, {1.5, 0.5}).has_value());
  EXPECT_FALSE(test::segmentClearOfSquares(map, {0.5, 1.5}, {1.5, 0.5}));
}

TEST(AnyAngleOracle, ARunAlongAWallIsClearButBetweenTwoBlockedPixelsItIsNot) {
  OccupancyGrid map = openMap(6, 4);
  block(map, 1, 2, 4, 2);  // a wall in row 2
  EXPECT_TRUE(test::segmentClearOfSquares(map, {1, 2}, {5, 2}));   // along its top edge
  EXPECT_FALSE(test::segmentClearOfSquares(map, {1, 2.5}, {5, 2.5}));  // through it
  block(map, 1, 1, 4, 1);  // and row 1: the line y = 2 now runs inside the blocked region
  EXPECT_FALSE(test::segmentClearOfSquares(map, {1, 2}, {5, 2}));
}

// Dense sampling agrees: a segment the oracle calls clear has no sample inside a blocked pixel
// (off the grid lines), and one with such a sample is not clear.
TEST(AnyAngleOracle, ItsSegmentTestAgreesWithDenseSamplingOffTheGridLines) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> coordinate(0.0, 12.0);
  int clear = 0, blocked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    OccupancyGrid map = openMap(12, 12);
    for (int k = 0; k < 20; ++k)
      map.setState(static_cast<int>(rng() % 12), static_cast<int>(rng() % 12),
                   CellState::Occupied);
    const Point2 a{coordinate(rng), coordinate(rng)}, b{coordinate(rng), coordinate(rng)};
    bool sampleBlocked = false;
    const int n = 4000;
    for (int i = 0; i <= n && !sampleBlocked; ++i) {
      const Point2 p = a + (b - a) * (double(i) / n);
      sampleBlocked = !map.isFree(cellOf(p));
    }
    const bool isClear = test::segmentClearOfSquares(map, a, b);
    if (isClear)
      EXPECT_FALSE(sampleBlocked) << "trial " << trial;
    ++(isClear ? clear : blocked);
  }
  EXPECT_GT(clear, 200);
  EXPECT_GT(blocked, 200);
}

}  // namespace
}  // namespace bd
