// SPDX-License-Identifier: MIT
// The paper's ramp taken literally (FillStrategy::LiteralRamp): the paper's values on map 4, the
// rule recomputed here independently on every raise, and the guard that stops it where it cycles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "planner/blocks/block_grid.h"
#include "planner/core/input_error.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/map/map_io.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "tests/planner/fill/random_maps.h"

namespace bd {
namespace {

struct Filled {
  BlockGrid blocks;
  int goal = 0;
};

Filled prepare(const OccupancyGrid& map, Point2 goal, Connectivity conn, int blockSize = 10) {
  const FieldParameters p;
  const Grid2D<double> f = potentialField(repulsiveField(map, p), goal, p);
  Filled s{makeBlocks(f, map, blockSize, conn), 0};
  s.goal = s.blocks.nodeAt(goal);
  return s;
}

Filled shipped(const std::string& name, Connectivity conn) {
  const LoadedMap m = loadMap(std::string(BULLDOZER_SOURCE_DIR) + "/maps/" + name);
  return prepare(m.grid, *m.goal, conn);
}

FillOptions literal(double rampTop = 0.0) {
  FillOptions o;
  o.strategy = FillStrategy::LiteralRamp;
  o.rampTop = rampTop;
  return o;
}

// The test's own reading of a trap: a node, not the goal's, with no strictly lower neighbour that
// is passable or the goal's.
bool isTrap(const BlockGrid& b, const std::vector<double>& v, int goal, int id) {
  if (id == goal)
    return false;
  for (int n : b.neighbours(id))
    if ((n == goal || b.passable(n)) && v[n - 1] < v[id - 1])
      return false;
  return true;
}

// The rule, recomputed from the trace alone: V1 first, then the k-th value (k >= 2) the previous
// one minus 1.5 (V1 / 400) / (k - 0.5): the drops 2.5, 1.5, 1.07, ... for V1 = 1000.
void expectTheLiteralRule(const FillResult& r) {
  ASSERT_FALSE(r.trace.empty());
  EXPECT_DOUBLE_EQ(r.trace[0].after, r.rampTop);
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    const double k = double(i + 1);
    const double drop = 1.5 * (std::abs(r.rampTop) / 400.0) / (k - 0.5);
    EXPECT_NEAR(r.trace[i].after, r.trace[i - 1].after - drop, 1e-9 * std::abs(r.rampTop))
        << "iteration " << i + 1;
    EXPECT_LT(r.trace[i].after, r.trace[i - 1].after) << "iteration " << i + 1;
  }
}

// The paper names blocks 55, 56 and 57; on the re-created map4 the second and third lowest traps
// are 45 (above 55, in the cavity) and 56 (beside it).
TEST(LiteralRamp, Map4GivesThePapersValues1000_997_5_996) {
  for (Connectivity conn : {Connectivity::Geometric, Connectivity::Free}) {
    const Filled m = shipped("map4.yaml", conn);
    const FillResult r = fillBlocks(m.blocks, m.goal, literal(1000.0));
    ASSERT_GE(r.trace.size(), 3u);
    EXPECT_EQ(r.trace[0].after, 1000.0);
    EXPECT_EQ(r.trace[1].after, 997.5);
    EXPECT_EQ(r.trace[2].after, 996.0);
    EXPECT_EQ(m.blocks.blockOf(r.trace[0].block), 55);
    EXPECT_EQ(m.blocks.blockOf(r.trace[1].block), 45);
    EXPECT_EQ(m.blocks.blockOf(r.trace[2].block), 56);
    expectTheLiteralRule(r);
  }
}

TEST(LiteralRamp, RaisesTheLowestTrapEachTime) {
  const Filled m = shipped("map4.yaml", Connectivity::Free);
  const FillResult r = fillBlocks(m.blocks, m.goal, literal(1000.0));
  std::vector<double> v = m.blocks.values();
  for (const FillEvent& e : r.trace) {
    ASSERT_TRUE(isTrap(m.blocks, v, m.goal, e.block)) << "iteration " << e.k;
    for (int id = 1; id <= m.blocks.nodeCount(); ++id)
      if (m.blocks.passable(id) && isTrap(m.blocks, v, m.goal, id) && id != e.block) {
        EXPECT_TRUE(v[id - 1] > v[e.block - 1] || (v[id - 1] == v[e.block - 1] && id > e.block))
            << "iteration " << e.k << ": trap " << id << " is lower than " << e.block;
      }
    EXPECT_EQ(e.before, v[e.block - 1]);
    v[e.block - 1] = e.after;
  }
}

// maps/nested_u (a U inside a U) and maps/narrow_gap: blocks whose neighbours were all raised
// before them (a corner, the inner U's floor) are set below all of them.
TEST(LiteralRamp, TheShippedMapsWhereItCyclesStopWithTheCycle) {
  for (const char* name : {"nested_u.yaml", "narrow_gap.yaml"}) {
    SCOPED_TRACE(name);
    const Filled m = shipped(name, Connectivity::Free);
    const FillResult r = fillBlocks(m.blocks, m.goal, literal(1000.0));
    ASSERT_TRUE(r.cycle.has_value());
    const FillCycle& c = *r.cycle;
    EXPECT_EQ(c.iteration, int(r.trace.size()) + 1);
    ASSERT_GE(c.raisedAt, 1);
    ASSERT_LE(c.raisedAt, int(r.trace.size()));
    EXPECT_EQ(r.trace[c.raisedAt - 1].block, c.block);
    EXPECT_EQ(r.values[c.block - 1], c.value);
    // Still (or again) a trap, and the lowest one: the literal rule would raise it next.
    EXPECT_TRUE(isTrap(m.blocks, r.values, m.goal, c.block));
    for (int id = 1; id <= m.blocks.nodeCount(); ++id)
      if (id != c.block && m.blocks.passable(id) && isTrap(m.blocks, r.values, m.goal, id)) {
        EXPECT_GE(r.values[id - 1], c.value) << "trap " << id;
      }
    expectTheLiteralRule(r);
    // The terminating default ramp fills the same map without a cycle and leaves no trap.
    const FillResult fine = fillBlocks(m.blocks, m.goal, FillOptions{});
    EXPECT_FALSE(fine.cycle.has_value());
    EXPECT_TRUE(localMinima(m.blocks, fine.values, m.goal).empty());
  }
}

TEST(LiteralRamp, FastAndReferenceAgreeIncludingTheCycle) {
  for (unsigned seed = 1; seed <= 120; ++seed) {
    const testmaps::Scene scene = testmaps::randomScene(seed);
    const Filled m = prepare(scene.map, scene.goal, Connectivity::Free);
    const FillResult fast = fillBlocks(m.blocks, m.goal, literal());
    const FillResult plain = fillBlocksReference(m.blocks, m.goal, literal());
    ASSERT_EQ(fast.trace.size(), plain.trace.size()) << "seed " << seed;
    for (std::size_t k = 0; k < fast.trace.size(); ++k) {
      EXPECT_EQ(fast.trace[k].block, plain.trace[k].block) << "seed " << seed;
      EXPECT_EQ(fast.trace[k].after, plain.trace[k].after) << "seed " << seed;
    }
    ASSERT_EQ(fast.cycle.has_value(), plain.cycle.has_value()) << "seed " << seed;
    if (fast.cycle) {
      EXPECT_EQ(fast.cycle->block, plain.cycle->block);
      EXPECT_EQ(fast.cycle->iteration, plain.cycle->iteration);
    }
    if (!fast.trace.empty()) {
      expectTheLiteralRule(fast);
    }
    // Without a cycle the literal rule, too, ends with no trap left (but in pockets the goal
    // cannot be reached from, which no fill touches).
    if (!fast.cycle) {
      for (int id : localMinima(m.blocks, fast.values, m.goal)) {
        EXPECT_NE(std::find(fast.unreachable.begin(), fast.unreachable.end(), id),
                  fast.unreachable.end())
            << "seed " << seed << ": trap " << id;
      }
    }
  }
}

TEST(LiteralRamp, TheDefaultRampNeverRaisesABlockTwice) {
  for (unsigned seed = 1; seed <= 120; ++seed) {
    const testmaps::Scene scene = testmaps::randomScene(seed);
    const Filled m = prepare(scene.map, scene.goal, Connectivity::Free);
    FillOptions o;
    o.slope = FieldParameters{}.attraction;
    const FillResult r = fillBlocks(m.blocks, m.goal, o);
    EXPECT_FALSE(r.cycle.has_value()) << "seed " << seed;
    std::set<int> raised;
    for (const FillEvent& e : r.trace)
      EXPECT_TRUE(raised.insert(e.block).second) << "seed " << seed << " block " << e.block;
  }
}

// The planner with fill = literal: where the rule cycles a trap is left, the descent is stuck in it,
// and without the fallback the status says so and names the cycle.
TEST(LiteralRamp, PlanningWithItReportsTheCycle) {
  const LoadedMap m = loadMap(std::string(BULLDOZER_SOURCE_DIR) + "/maps/narrow_gap.yaml");
  auto map = std::make_shared<const OccupancyGrid>(m.grid);
  BulldozerPlanner planner;
  const Result stuck = planner.solve(
      {map, *m.start, *m.goal, {{"fill", "literal"}, {"fallback", "false"}}}, StopCondition::never());
  EXPECT_EQ(stuck.status, PlanStatus::LocalMinimum);
  EXPECT_TRUE(stuck.path.empty());
  EXPECT_NE(stuck.message.find("literal ramp cycled at iteration"), std::string::npos)
      << stuck.message;
  EXPECT_EQ(stuck.diagnostics.at("fill_cycled"), 1.0);
  ASSERT_TRUE(stuck.artifacts);
  EXPECT_TRUE(stuck.artifacts->fill.cycle.has_value());
  const Result fine = planner.solve({map, *m.start, *m.goal, {}}, StopCondition::never());
  EXPECT_EQ(fine.status, PlanStatus::Success);
  EXPECT_EQ(fine.diagnostics.at("fill_cycled"), 0.0);
}

TEST(LiteralRamp, RejectsBadStepOptions) {
  const Filled m = shipped("map4.yaml", Connectivity::Free);
  FillOptions o = literal();
  o.literalStep = -1.0;
  EXPECT_THROW(fillBlocks(m.blocks, m.goal, o), InputError);
  o.literalStep = std::nan("");
  EXPECT_THROW(fillBlocks(m.blocks, m.goal, o), InputError);
  EXPECT_EQ(fillStrategyNamed("literal"), FillStrategy::LiteralRamp);
  EXPECT_STREQ(nameOf(FillStrategy::LiteralRamp), "literal");
  EXPECT_THROW(fillStrategyNamed("ramp"), InputError);
}

}  // namespace
}  // namespace bd
