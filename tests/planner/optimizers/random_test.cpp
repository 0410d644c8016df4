// SPDX-License-Identifier: MIT
#include "planner/optimizers/random.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace bd {
namespace {

// The reference implementation (xoshiro256starstar.c) from the state {1, 2, 3, 4}.
TEST(Random, MatchesTheReferenceXoshiro256StarStar) {
  Random r = Random::fromState({1, 2, 3, 4});
  EXPECT_EQ(r(), 11520u);
  EXPECT_EQ(r(), 0u);
  EXPECT_EQ(r(), 1509978240u);
  EXPECT_EQ(r(), 1215971899390074240u);
}

TEST(Random, SameSeedSameSequenceOtherSeedOtherSequence) {
  Random a(42), b(42), c(43);
  std::vector<std::uint64_t> sa, sb, sc;
  for (int i = 0; i < 100; ++i) {
    sa.push_back(a());
    sb.push_back(b());
    sc.push_back(c());
  }
  EXPECT_EQ(sa, sb);
  EXPECT_NE(sa, sc);
}

// Uniform doubles in [0, 1), and the standard distributions accept the generator.
TEST(Random, UniformIsInTheUnitIntervalAndEvenlySpread) {
  Random r(7);
  const int n = 100000;
  std::vector<int> buckets(10, 0);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ++buckets[static_cast<int>(u * 10)];
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  for (int b : buckets)
    EXPECT_NEAR(b, n / 10, n / 100);
  std::uniform_int_distribution<int> die(1, 6);
  std::vector<int> faces(7, 0);
  for (int i = 0; i < 6000; ++i)
    ++faces[die(r)];
  for (int f = 1; f <= 6; ++f)
    EXPECT_NEAR(faces[f], 1000, 150);
}

}  // namespace
}  // namespace bd
