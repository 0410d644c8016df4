// SPDX-License-Identifier: MIT
// The one distance field against brute force, under every rule: centre or square distances, the
// border open or blocked, Unknown blocking or not, on seeded random maps.
#include "planner/map/distance_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace bd {
namespace {

// Per axis, how far apart the closed squares of cells a and b are (0 when they touch).
double squareGap1d(int a, int b) { return std::max(std::abs(a - b) - 1, 0); }

struct Site {
  int c, r;
};

// Every blocked cell under the rule, the ring outside the map too when the border blocks.
std::vector<Site> sitesOf(const OccupancyGrid& map, DistanceRule rule) {
  std::vector<Site> sites;
  const int pad = rule.border == MapBorder::Blocked ? 1 : 0;
  for (int r = -pad; r < map.height() + pad; ++r)
    for (int c = -pad; c < map.width() + pad; ++c) {
      const bool outside = c < 0 || r < 0 || c >= map.width() || r >= map.height();
      const bool blocked = outside || map.state(c, r) == CellState::Occupied ||
                           (rule.unknownBlocks && map.state(c, r) == CellState::Unknown);
      if (blocked)
        sites.push_back({c, r});
    }
  return sites;
}

double bruteForce(const std::vector<Site>& sites, int c, int r, bool squares) {
  double best = kNoObstacle;
  for (const Site& s : sites) {
    const double dx = squares ? squareGap1d(c, s.c) : std::abs(c - s.c);
    const double dy = squares ? squareGap1d(r, s.r) : std::abs(r - s.r);
    best = std::min(best, dx * dx + dy * dy);
  }
  return best;
}

OccupancyGrid randomMap(std::uint32_t seed, int w, int h, double density) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OccupancyGrid map(w, h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const double x = u(rng);
      if (x < density)
        map.setState(c, r, CellState::Occupied);
      else if (x < density * 1.3)
        map.setState(c, r, CellState::Unknown);
    }
  return map;
}

TEST(DistanceField, EveryRuleMatchesBruteForceOnRandomMaps) {
  int checked = 0;
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    const OccupancyGrid map = randomMap(seed, 5 + seed % 7, 4 + seed % 5, 0.04 * (seed % 4));
    for (const bool unknownBlocks : {true, false})
      for (const MapBorder border : {MapBorder::Open, MapBorder::Blocked}) {
        const DistanceRule rule{unknownBlocks, border};
        const std::vector<Site> sites = sitesOf(map, rule);
        const Grid2D<double> centre = squaredCentreDistance(map, rule);
        const Grid2D<double> square = squaredSquareDistance(map, rule);
        ASSERT_EQ(centre.width(), map.width());
        ASSERT_EQ(square.height(), map.height());
        for (int r = 0; r < map.height(); ++r)
          for (int c = 0; c < map.width(); ++c) {
            EXPECT_EQ(centre(c, r), bruteForce(sites, c, r, false))
                << "seed " << seed << " centre at " << c << "," << r;
            EXPECT_EQ(square(c, r), bruteForce(sites, c, r, true))
                << "seed " << seed << " square at " << c << "," << r;
            ++checked;
          }
      }
  }
  EXPECT_GT(checked, 1000);
}

TEST(DistanceField, TheBorderRuleDecidesTheEdgeOfAnEmptyMap) {
  const OccupancyGrid empty(6, 4);
  EXPECT_EQ(squaredCentreDistance(empty)(0, 0), kNoObstacle) << "open: nothing blocks";
  const DistanceRule closed{true, MapBorder::Blocked};
  EXPECT_EQ(squaredCentreDistance(empty, closed)(0, 0), 1.0) << "the ring is one cell out";
  EXPECT_EQ(squaredCentreDistance(empty, closed)(2, 1), 4.0);
  EXPECT_EQ(squaredSquareDistance(empty, closed)(0, 3), 0.0) << "a border square touches it";
}

}  // namespace
}  // namespace bd
