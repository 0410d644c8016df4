// SPDX-License-Identifier: MIT
// The shared random maps (tests/support) are what the planners' property tests rely on: check them.
#include "tests/support/random_maps.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "planner/optimizers/random.h"
#include "tests/support/path_checks.h"

namespace bd::test {
namespace {

// FNV-1a (64 bit) over the size, every pixel's state and the endpoints' bits.
std::uint64_t checksum(const Scenario& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](std::uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      h ^= (word >> (8 * i)) & 0xff;
      h *= 0x100000001b3ull;
    }
  };
  auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  mix(static_cast<std::uint64_t>(s.map.width()));
  mix(static_cast<std::uint64_t>(s.map.height()));
  for (int r = 0; r < s.map.height(); ++r)
    for (int c = 0; c < s.map.width(); ++c)
      mix(static_cast<std::uint64_t>(s.map.state(c, r)));
  for (double v : {s.start.x, s.start.y, s.goal.x, s.goal.y})
    mix(bits(v));
  return h;
}

// The maps come from the product's xoshiro256** and its own integer and real mappings, not from
// std::uniform_*_distribution (whose numbers differ between standard libraries): the same seed
// gives these very maps with every compiler. Pinned when the maps changed to that generator; a
// change here changes every property test's maps (and the figures in BENCHMARKS.md).
TEST(RandomMaps, KnownChecksumsForSeed3) {
  const std::uint64_t expected[kMapFamilyCount] = {
      0x3e7a47f51d640766ull,  // UTrapFront
      0x90267990188401d7ull,  // UTrapInside
      0x8b074a736d1cdd62ull,  // NestedTraps
      0xda1738e61e642197ull,  // Maze
      0x4bdb1086227b367cull,  // Clutter
      0x5266cfb1db60f77eull,  // NarrowGap
      0xf6d9b8f02a1690b2ull,  // Sealed
  };
  for (int f = 0; f < kMapFamilyCount; ++f) {
    const auto s = makeScenario(static_cast<MapFamily>(f), 3);
    EXPECT_EQ(checksum(s), expected[f])
        << s.describe() << std::hex << " checksum 0x" << checksum(s);
  }
}

// The integer mapping the maps use: rejection, not a plain modulo. From the reference state
// {1, 2, 3, 4} the generator gives 11520, 0, 1509978240, 1215971899390074240 (random_test.cpp);
// 2^64 mod 7 = 2, so the draw 0 is rejected: 11520 % 7 = 5, then 1509978240 % 7 = 1, then
// 1215971899390074240 % 7 = 1 (a plain modulo would give 5, 0, 1).
TEST(RandomMaps, TheIntegerMappingRejectsTheIncompleteLastRun) {
  Random r = Random::fromState({1, 2, 3, 4});
  EXPECT_EQ(r.below(7), 5u);
  EXPECT_EQ(r.below(7), 1u);
  EXPECT_EQ(r.below(7), 1u);
  Random one(9);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(one.below(1), 0u);
}

TEST(RandomMaps, SameSeedSameMap) {
  for (int f = 0; f < kMapFamilyCount; ++f) {
    const auto a = makeScenario(static_cast<MapFamily>(f), 42);
    const auto b = makeScenario(static_cast<MapFamily>(f), 42);
    EXPECT_EQ(a.map, b.map);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal, b.goal);
  }
}

TEST(RandomMaps, SizesEndpointsAndSolvability) {
  for (int f = 0; f < kMapFamilyCount; ++f) {
    const auto family = static_cast<MapFamily>(f);
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
      const auto s = makeScenario(family, seed);
      EXPECT_GE(std::min(s.map.width(), s.map.height()), 100) << s.describe();
      EXPECT_LE(std::max(s.map.width(), s.map.height()), 400) << s.describe();
      EXPECT_TRUE(s.map.isFree(s.start)) << s.describe();
      EXPECT_TRUE(s.map.isFree(s.goal)) << s.describe();
      const bool solvable = reachable(s.map, s.start, s.goal);
      if (family == MapFamily::Sealed) {
        EXPECT_FALSE(solvable) << s.describe();
      } else if (family != MapFamily::Clutter) {
        EXPECT_TRUE(solvable) << s.describe();
      }
    }
  }
}

TEST(RandomMaps, UTrapBlocksTheStraightLineInEveryOrientation) {
  for (int o = 0; o < 4; ++o)
    for (bool inside : {false, true})
      for (std::uint64_t seed = 0; seed < 10; ++seed) {
        const auto s = makeUTrap(200, 160, o, inside, seed);
        EXPECT_TRUE(findCollision(s.map, {s.start, s.goal}).has_value())
            << "orientation " << o << " inside " << inside << " seed " << seed;
        EXPECT_TRUE(reachable(s.map, s.start, s.goal));
      }
}

}  // namespace
}  // namespace bd::test
