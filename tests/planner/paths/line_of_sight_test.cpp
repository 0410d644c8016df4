// SPDX-License-Identifier: MIT
#include "planner/paths/line_of_sight.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>

#include "tests/support/path_checks.h"

namespace bd {
namespace {

// ---- An independent implementation of the rule in line_of_sight.h, in exact integer arithmetic
// for points on the half-pixel lattice (coordinates k / 2). ----
struct IPt {
  std::int64_t x, y;
};
int orient(IPt a, IPt b, IPt c) {
  const std::int64_t v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}
bool onSegment(IPt a, IPt b, IPt p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool segmentsIntersect(IPt p1, IPt p2, IPt q1, IPt q2) {
  const int d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2), d3 = orient(p1, p2, q1),
            d4 = orient(p1, p2, q2);
  if (d1 * d2 < 0 && d3 * d4 < 0)
    return true;
  if (d1 == 0 && onSegment(q1, q2, p1))
    return true;
  if (d2 == 0 && onSegment(q1, q2, p2))
    return true;
  if (d3 == 0 && onSegment(p1, p2, q1))
    return true;
  if (d4 == 0 && onSegment(p1, p2, q2))
    return true;
  return false;
}
// Closed segment vs closed axis-aligned box [x0, x1] x [y0, y1].
bool segmentMeetsBox(IPt a, IPt b, std::int64_t x0, std::int64_t y0, std::int64_t x1,
                     std::int64_t y1) {
  auto in = [&](IPt p) { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; };
  if (in(a) || in(b))
    return true;
  const IPt c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int k = 0; k < 4; ++k)
    if (segmentsIntersect(a, b, c[k], c[(k + 1) % 4]))
      return true;
  return false;
}
// The touch set by definition: pixels whose closed square meets the segment other than only at
// its endpoints (tested on the segment shrunk by 1/M at both ends), plus the endpoints' pixels.
std::set<Cell> touchSetByDefinition(Point2 a, Point2 b, int size) {
  constexpr std::int64_t M = 1000;
  const IPt A{std::llround(a.x * 2), std::llround(a.y * 2)};
  const IPt B{std::llround(b.x * 2), std::llround(b.y * 2)};
  const IPt As{A.x * M + (B.x - A.x), A.y * M + (B.y - A.y)};
  const IPt Bs{B.x * M - (B.x - A.x), B.y * M - (B.y - A.y)};
  std::set<Cell> cells{cellOf(a), cellOf(b)};
  const bool degenerate = A.x == B.x && A.y == B.y;
  // The pixel entered just after leaving an endpoint (exact floor of the shrunk endpoint); a
  // diagonal step from the endpoint's own pixel adds both side pixels.
  auto floorDiv = [](std::int64_t v, std::int64_t d) {
    return v >= 0 ? v / d : -((-v + d - 1) / d);
  };
  auto sides = [&](Point2 p, IPt shrunk) {
    const Cell own = cellOf(p);
    const Cell entered{static_cast<int>(floorDiv(shrunk.x, 2 * M)),
                       static_cast<int>(floorDiv(shrunk.y, 2 * M))};
    if (own.col != entered.col && own.row != entered.row) {
      cells.insert({entered.col, own.row});
      cells.insert({own.col, entered.row});
    }
  };
  if (!degenerate) {
    sides(a, As);
    sides(b, Bs);
  }
  for (int r = -1; r <= size && !degenerate; ++r)
    for (int c = -1; c <= size; ++c)
      if (segmentMeetsBox(As, Bs, 2 * c * M, 2 * r * M, (2 * c + 2) * M, (2 * r + 2) * M))
        cells.insert({c, r});
  return cells;
}

TEST(LineOfSight, TouchSetMatchesTheDefinitionOnTheHalfPixelLattice) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coord(0, 24);  // half-pixel units on a 12x12 area
  for (int trial = 0; trial < 4000; ++trial) {
    const Point2 a{coord(rng) / 2.0, coord(rng) / 2.0}, b{coord(rng) / 2.0, coord(rng) / 2.0};
    std::set<Cell> visited;
    visitSegmentCells(a, b, [&](Cell c) {
      visited.insert(c);
      return true;
    });
    ASSERT_EQ(visited, touchSetByDefinition(a, b, 13))
        << "a=(" << a.x << "," << a.y << ") b=(" << b.x << "," << b.y << ")";
  }
}

TEST(LineOfSight, DiagonalBetweenCentresNeedsBothSidePixels) {
  OccupancyGrid g(3, 3);
  g.setState(1, 0, CellState::Occupied);
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {1.5, 1.5}));  // squeezes past (1, 0)'s corner
  EXPECT_TRUE(segmentFree(g, {0.5, 1.5}, {1.5, 2.5}));
  // Two diagonally touching blocked pixels: no way through their shared corner.
  OccupancyGrid h(2, 2);
  h.setState(1, 0, CellState::Occupied);
  h.setState(0, 1, CellState::Occupied);
  EXPECT_FALSE(segmentFree(h, {0.5, 0.5}, {1.5, 1.5}));
}

TEST(LineOfSight, AlongAGridLineNeedsBothSides) {
  OccupancyGrid g(4, 2);
  g.setState(2, 0, CellState::Occupied);
  EXPECT_FALSE(segmentFree(g, {0.5, 1.0}, {3.5, 1.0}));  // runs along the border of row 0 and 1
  EXPECT_TRUE(segmentFree(g, {0.5, 1.5}, {3.5, 1.5}));
}

TEST(LineOfSight, EndpointOnABorderDoesNotNeedTheNeighbourItOnlyTouches) {
  OccupancyGrid g(3, 3);
  g.setState(0, 0, CellState::Occupied);
  // From the vertex (1, 1) into pixel (1, 1): pixel (0, 0) only touches the start point.
  EXPECT_TRUE(segmentFree(g, {1.0, 1.0}, {2.5, 2.5}));
  // But leaving the vertex towards (0, 0) enters it.
  EXPECT_FALSE(segmentFree(g, {1.0, 1.0}, {0.5, 0.5}));
}

TEST(LineOfSight, LeavingAVertexDiagonallyNeedsBothSidePixels) {
  OccupancyGrid g(3, 3);
  g.setState(1, 0, CellState::Occupied);
  // The point (1, 1) lies in pixel (1, 1); going up-left it steps diagonally into (0, 0), past the
  // blocked pixel (1, 0).
  EXPECT_FALSE(segmentFree(g, {1.0, 1.0}, {0.5, 0.5}));
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {1.0, 1.0}));
  EXPECT_TRUE(segmentFree(g, {1.0, 1.0}, {0.5, 1.5}));
}

TEST(LineOfSight, OutsideTheMapIsBlocked) {
  OccupancyGrid g(4, 4);
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {-0.5, 0.5}));
  EXPECT_FALSE(segmentFree(g, {3.5, 3.5}, {4.5, 3.5}));
  EXPECT_TRUE(segmentFree(g, {0.1, 0.1}, {3.9, 3.9}));
}

TEST(LineOfSight, AgreesWithTheDenseSamplerOnRandomSegments) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(0.0, 30.0);
  for (int map = 0; map < 20; ++map) {
    OccupancyGrid g(30, 30);
    for (int k = 0; k < 90; ++k)
      g.setState(static_cast<int>(coord(rng)), static_cast<int>(coord(rng)), CellState::Occupied);
    for (int trial = 0; trial < 200; ++trial) {
      const Point2 a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
      if (!g.isFree(a) || !g.isFree(b))
        continue;
      const bool free = segmentFree(g, a, b);
      const bool denseFree = !test::findCollision(g, {a, b}, 0.05).has_value();
      ASSERT_EQ(free, denseFree) << "a=(" << a.x << "," << a.y << ") b=(" << b.x << "," << b.y
                                 << ")";
    }
  }
}

}  // namespace
}  // namespace bd
