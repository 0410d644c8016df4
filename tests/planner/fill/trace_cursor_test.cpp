// SPDX-License-Identifier: MIT
#include "planner/fill/trace_cursor.h"

#include <gtest/gtest.h>

#include <random>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"

namespace bd {
namespace {

// A U-trap in front of the goal: the fill raises several blocks, one after another.
struct Filled {
  BlockGrid blocks;
  FillResult fill;
};

Filled filledU(std::uint64_t seed) {
  OccupancyGrid map(60, 60);
  std::mt19937_64 rng(seed);
  const int x0 = 15 + static_cast<int>(rng() % 5), x1 = 40 + static_cast<int>(rng() % 5);
  for (int y = 10; y < 40; ++y) {
    map.setState(x0, y, CellState::Occupied);
    map.setState(x1, y, CellState::Occupied);
  }
  for (int x = x0; x <= x1; ++x)
    map.setState(x, 40, CellState::Occupied);
  const Point2 goal{30.5, 52.5};
  const FieldParameters params;
  const auto field = potentialField(repulsiveField(map, params), goal, params);
  Filled f{makeBlocks(field, map, 5, Connectivity::Free), {}};
  f.fill = fillBlocks(f.blocks, f.blocks.nodeAt(goal), FillOptions{});
  return f;
}

TEST(TraceCursor, LastStepIsTheFilledFieldAndWalkingBackRestoresTheStart) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Filled f = filledU(seed);
    ASSERT_GE(f.fill.trace.size(), 2u) << "seed " << seed;
    TraceCursor cursor(f.blocks.values(), f.fill.trace);
    cursor.setStep(cursor.stepCount());
    EXPECT_EQ(cursor.values(), f.fill.values) << "seed " << seed;
    while (cursor.step() > 0)
      cursor.back();
    EXPECT_EQ(cursor.values(), f.blocks.values()) << "seed " << seed;
  }
}

TEST(TraceCursor, EveryStepHasTheValuesOfThatStepWhicheverWayItIsReached) {
  const Filled f = filledU(7);
  TraceCursor forward(f.blocks.values(), f.fill.trace);
  TraceCursor jumping(f.blocks.values(), f.fill.trace);
  jumping.setStep(jumping.stepCount());
  for (int k = 0; k <= forward.stepCount(); ++k) {
    forward.setStep(k);
    jumping.setStep(k);
    EXPECT_EQ(forward.values(), jumping.values()) << "step " << k;
    if (k > 0) {
      const FillEvent* e = forward.event(k);
      ASSERT_NE(e, nullptr);
      EXPECT_EQ(forward.raisedBlock(), e->block);
      EXPECT_EQ(forward.values()[e->block - 1], e->after);
    }
  }
  forward.setStep(-4);
  EXPECT_EQ(forward.step(), 0);
  forward.setStep(forward.stepCount() + 9);
  EXPECT_EQ(forward.step(), forward.stepCount());
}

}  // namespace
}  // namespace bd
