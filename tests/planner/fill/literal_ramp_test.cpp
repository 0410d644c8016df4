// SPDX-License-Identifier: MIT
// The paper's ramp taken literally (FillStrategy::LiteralRamp): the paper's printed blocks and
// raises, the product's own on the re-created map 4, the rule recomputed here independently on
// every raise, and the guard that stops it where it cycles.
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
#include "tests/support/build_tree.h"
#include "tests/support/random_maps.h"
#include "tests/support/reference_fill.h"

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
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/" + name);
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

// The paper's own numbers (bulldozer-paper.tex, "The Proposed Heuristic Method" and "Ramp
// Mechanism"): a 10 x 10 block figure of map 4, the goal in block 85, block 55 at 38.8 between
// 44 (67.4), 45 (43.4), 46 (45.3), 54 (62.5), 56 (40.4), 64 (96.5), 65 (94.4) and 66 (94.5); then
// "block 55 ... 1000", "block 56 is now at 997.5, followed by 57 at 996.0". No other value is
// printed (the figure's image is missing from the source). Here every other block lies above the
// printed ones and falls towards the goal (100 + its distance to block 85 in blocks), so it has no
// trap of its own. From the nine values alone: 55 is the one local minimum; once it is raised,
// 56 is the only trap (45 and 46 see 56 below them), so it is second. The third depends on 57,
// which the paper does not print: once 56 is raised, 45 (43.4, with 34-36 above it) is a trap, and
// the lowest trap is 57 only if 57 lies between 40.4 (56 was a trap beside it) and 43.4.
struct PapersFigure {
  BlockGrid blocks;
  int goal = 85;
};

PapersFigure papersFigure(double block57) {
  const OccupancyGrid open(10, 10);
  Grid2D<double> f(10, 10, 0.0);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c)
      f(c, r) = 100.0 + std::hypot(c - 4, r - 8);  // block 85: row 8, column 4
  const std::pair<int, double> printed[] = {{55, 38.8}, {44, 67.4}, {45, 43.4},
                                            {46, 45.3}, {54, 62.5}, {56, 40.4},
                                            {64, 96.5}, {65, 94.4}, {66, 94.5}};
  auto at = [&](int block) -> double& { return f((block - 1) % 10, (block - 1) / 10); };
  for (const auto& [block, value] : printed)
    at(block) = value;
  if (block57 > 0.0)
    at(57) = block57;
  return {makeBlocks(f, open, 1, Connectivity::Geometric), 85};
}

std::vector<int> raised(const FillResult& r, std::size_t count) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < std::min(count, r.trace.size()); ++i)
    ids.push_back(r.trace[i].block);
  return ids;
}

TEST(LiteralRamp, ThePapersPrintedBlocksGiveThePapersRaisesAndValues) {
  for (double block57 : {40.5, 42.0, 43.3}) {
    SCOPED_TRACE(block57);
    const PapersFigure p = papersFigure(block57);
    EXPECT_EQ(localMinima(p.blocks, p.blocks.values(), p.goal), std::vector<int>{55});
    const FillResult r = fillBlocks(p.blocks, p.goal, literal(1000.0));
    ASSERT_GE(r.trace.size(), 3u);
    EXPECT_EQ(raised(r, 3), (std::vector<int>{55, 56, 57}));
    EXPECT_EQ(r.trace[0].before, 38.8);
    EXPECT_EQ(r.trace[0].after, 1000.0);
    EXPECT_EQ(r.trace[1].before, 40.4);
    EXPECT_EQ(r.trace[1].after, 997.5);
    EXPECT_EQ(r.trace[2].after, 996.0);
    expectTheLiteralRule(r);
  }
}

// The same figure where 57 is not between 40.4 and 43.4: the third raise is 45, above 55 in the
// U's cavity, as on the re-created map 4 (next test).
TEST(LiteralRamp, ThePapersPrintedBlocksWith57Above45RaiseBlock45Third) {
  for (double block57 : {0.0, 43.5, 60.0}) {
    SCOPED_TRACE(block57);
    const PapersFigure p = papersFigure(block57);
    const FillResult r = fillBlocks(p.blocks, p.goal, literal(1000.0));
    EXPECT_EQ(raised(r, 3), (std::vector<int>{55, 56, 45}));
    ASSERT_GE(r.trace.size(), 3u);
    EXPECT_EQ(r.trace[2].after, 996.0);
  }
}

// A golden value, not the paper's: the product's own first three raises on the re-created map 4
// (maps/map4.yaml, block 10, ramp top 1000). The values are the paper's (they follow from the rule
// for any map), the blocks are 55, then 45 and 56: on the re-created field 45 (40.6) is 55's
// lowest neighbour and 56 (47.0) lies above it (README, "The published ramp"), where the paper's
// figure has 56 at 40.4 below 45 at 43.4.
TEST(LiteralRamp, OnTheRecreatedMap4RaisesBlocks55_45_56To1000_997_5_996) {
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
    const test::SmallScene scene = test::smallScene(seed);
    const Filled m = prepare(scene.map, scene.goal, Connectivity::Free);
    const FillResult fast = fillBlocks(m.blocks, m.goal, literal());
    const FillResult plain = test::referenceFill(m.blocks, m.goal, literal());
    ASSERT_EQ(fast.trace.size(), plain.trace.size()) << "seed " << seed;
    for (std::size_t k = 0; k < fast.trace.size(); ++k) {
      EXPECT_EQ(fast.trace[k].block, plain.trace[k].block) << "seed " << seed;
      EXPECT_EQ(fast.trace[k].after, plain.trace[k].after) << "seed " << seed;
    }
    ASSERT_EQ(fast.cycle.has_value(), plain.cycle.has_value()) << "seed " << seed;
    if (fast.cycle) {
      EXPECT_EQ(fast.cycle->block, plain.cycle->block);
      EXPECT_EQ(fast.cycle->iteration, plain.cycle->iteration);
      EXPECT_EQ(fast.cycle->raisedAt, plain.cycle->raisedAt);
      EXPECT_EQ(fast.cycle->value, plain.cycle->value);
    }
    EXPECT_EQ(fast.values, plain.values) << "seed " << seed;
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
    const test::SmallScene scene = test::smallScene(seed);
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
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/narrow_gap.yaml");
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
