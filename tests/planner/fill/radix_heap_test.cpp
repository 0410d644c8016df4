// SPDX-License-Identifier: MIT
#include "planner/fill/radix_heap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "planner/optimizers/random.h"

namespace bd {
namespace {

TEST(RadixHeap, KeysKeepTheOrderOfDoubles) {
  const double values[] = {-1e300, -3.5, -0.0, 0.0, 1e-300, 0.5, 1.0, 1.0000000000000002, 7e9,
                           std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i + 1 < std::size(values); ++i) {
    EXPECT_LE(RadixHeap::key(values[i]), RadixHeap::key(values[i + 1])) << values[i];
    EXPECT_EQ(RadixHeap::value(RadixHeap::key(values[i])), values[i]);
  }
  EXPECT_LT(RadixHeap::key(1.0), RadixHeap::key(std::nextafter(1.0, 2.0)));
}

// A Dijkstra-like run (every pushed value at least the last popped one) against
// std::priority_queue: the same values come out in the same order.
TEST(RadixHeap, PopsWhatABinaryHeapPopsOnMonotoneRuns) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random rng(seed);
    RadixHeap radix;
    std::priority_queue<double, std::vector<double>, std::greater<>> binary;
    double last = seed % 2 ? -50.0 : 0.0;
    radix.push(last, 0);
    binary.push(last);
    int items = 1;
    while (!binary.empty()) {
      const double expected = binary.top();
      binary.pop();
      ASSERT_FALSE(radix.empty());
      const auto [got, item] = radix.pop();
      ASSERT_EQ(got, expected) << "seed " << seed;
      EXPECT_GE(item, 0);
      last = got;
      const int pushes = items < 3000 ? int(rng.uniform() * 4) : 0;
      for (int k = 0; k < pushes; ++k, ++items) {
        // Ties, tiny and large steps.
        const double r = rng.uniform();
        const double v = r < 0.2 ? last : r < 0.4 ? std::nextafter(last, 1e300) : last + r * 40;
        radix.push(v, items);
        binary.push(v);
      }
    }
    EXPECT_TRUE(radix.empty());
    EXPECT_EQ(radix.size(), 0u);
  }
}

}  // namespace
}  // namespace bd
