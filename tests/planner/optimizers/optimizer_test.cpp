// SPDX-License-Identifier: MIT
#include "planner/optimizers/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace bd {
namespace {

double bowl(Point2 p, Point2 centre) {
  const Point2 d = p - centre;
  return d.x * d.x + d.y * d.y;
}

class EveryOptimizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOptimizer, FindsTheMinimumOfABowlInsideABlock) {
  OccupancyGrid map(40, 40);
  const SearchRegion region(map, 10, 20, 20, 30);
  const Point2 centre{13.3, 26.7};
  auto opt = makeOptimizer(GetParam());
  ASSERT_TRUE(opt);
  Random rng(1);
  const auto r = opt->minimise([&](Point2 p) { return bowl(p, centre); }, region,
                               OptimizerSettings{20, 30}, rng);
  ASSERT_TRUE(r.found);
  const double tolerance = GetParam() == "exact" ? 0.5 * std::sqrt(2.0) : 0.3;
  EXPECT_LT(distance(r.best, centre), tolerance)
      << GetParam() << " " << r.best.x << "," << r.best.y;
  EXPECT_DOUBLE_EQ(r.value, bowl(r.best, centre));
}

TEST_P(EveryOptimizer, RespectsTheBudgetAndCountsEveryCall) {
  OccupancyGrid map(30, 30);
  const SearchRegion region(map, 0, 0, 10, 10);
  auto opt = makeOptimizer(GetParam());
  for (int budget : {7, 50, 333}) {
    int calls = 0;
    Random rng(3);
    OptimizerSettings s{15, 40, budget};
    const auto r = opt->minimise(
        [&](Point2 p) {
          ++calls;
          return bowl(p, {5, 5});
        },
        region, s, rng);
    if (GetParam() == "exact") {
      EXPECT_EQ(calls, 100);  // every free pixel, whatever the budget
    } else {
      EXPECT_LE(calls, budget) << GetParam();
      EXPECT_LE(r.evaluations, budget);
      EXPECT_EQ(r.evaluations, budget);  // the whole budget is used
    }
  }
  // The default budget is one initialisation plus `iterations` rounds.
  int calls = 0;
  Random rng(3);
  opt->minimise(
      [&](Point2) {
        ++calls;
        return 0.0;
      },
      region, OptimizerSettings{12, 9}, rng);
  if (GetParam() != "exact") {
    EXPECT_LE(calls, 12 * 10);
  }
}

TEST_P(EveryOptimizer, SameSeedSameResult) {
  OccupancyGrid map(40, 40);
  for (int r = 12; r < 18; ++r)
    map.setState(15, r, CellState::Occupied);
  const SearchRegion region(map, 10, 10, 20, 20);
  auto f = [](Point2 p) { return std::sin(p.x) * std::cos(p.y * 0.7) + 0.01 * p.x; };
  auto opt = makeOptimizer(GetParam());
  Random a(99), b(99);
  const auto ra = opt->minimise(f, region, OptimizerSettings{10, 20}, a);
  const auto rb = opt->minimise(f, region, OptimizerSettings{10, 20}, b);
  EXPECT_EQ(ra.best, rb.best);
  EXPECT_EQ(ra.evaluations, rb.evaluations);
}

TEST_P(EveryOptimizer, TheResultLiesInAFreePixelOfTheRegion) {
  // The bowl's centre is blocked: the answer must be a free pixel next to the obstacle.
  OccupancyGrid map(20, 20);
  for (int r = 3; r < 8; ++r)
    for (int c = 3; c < 8; ++c)
      map.setState(c, r, CellState::Occupied);
  const SearchRegion region(map, 0, 0, 10, 10);
  auto opt = makeOptimizer(GetParam());
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    Random rng(seed);
    const auto r = opt->minimise(
        [](Point2 p) {
          return bowl(p, {5.0, 5.0});
        },
        region, OptimizerSettings{20, 30}, rng);
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(map.isFree(r.best)) << GetParam() << " " << r.best.x << "," << r.best.y;
    EXPECT_TRUE(region.contains(r.best));
    // The free pixels nearest to (5, 5) are about 2 px away.
    EXPECT_LT(std::sqrt(r.value), 3.5) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Optimizers, EveryOptimizer,
                         ::testing::Values("gwo", "pso", "ga", "abc", "exact"));

TEST(ExactOptimizer, IsExactOverThePixelCentres) {
  OccupancyGrid map(30, 30);
  map.setState(4, 4, CellState::Occupied);
  const SearchRegion region(map, 0, 0, 10, 10);
  auto f = [](Point2 p) { return std::cos(p.x * 1.3) + std::sin(p.y * 0.9) + 0.05 * p.y; };
  double best = std::numeric_limits<double>::infinity();
  Point2 bestPoint{};
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c)
      if (map.isFree(c, r) && f(centreOf({c, r})) < best) {
        best = f(centreOf({c, r}));
        bestPoint = centreOf({c, r});
      }
  Random rng(0);
  const auto r = makeOptimizer("exact")->minimise(f, region, {}, rng);
  EXPECT_EQ(r.best, bestPoint);
  EXPECT_EQ(r.value, best);
  EXPECT_EQ(r.evaluations, 99);
}

TEST(SearchRegion, EmptyRegionFindsNothing) {
  OccupancyGrid map(10, 10);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c)
      map.setState(c, r, CellState::Occupied);
  const SearchRegion region(map, 0, 0, 5, 5);
  EXPECT_TRUE(region.empty());
  for (const auto& name : optimizerNames()) {
    Random rng(0);
    EXPECT_FALSE(makeOptimizer(name)->minimise([](Point2) { return 0.0; }, region, {}, rng).found);
  }
  EXPECT_EQ(makeOptimizer("simplex"), nullptr);
}

TEST(SearchRegion, ClampStaysInsideTheOpenRectangle) {
  OccupancyGrid map(10, 10);
  const SearchRegion region(map, 0, 0, 5, 5);
  const Point2 p = region.clamp({7.0, 5.0});
  EXPECT_LT(p.x, 5.0);
  EXPECT_LT(p.y, 5.0);
  EXPECT_TRUE(region.contains(p));
  EXPECT_FALSE(region.contains({5.0, 1.0}));
}

}  // namespace
}  // namespace bd
