// SPDX-License-Identifier: MIT
// The default field on the paper's maps (maps/) behaves as the paper's figures show.
#include <gtest/gtest.h>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"

namespace bd {
namespace {

struct Paper {
  LoadedMap map;
  BlockGrid blocks;
  int goal = 0;
};

Paper load(const std::string& name, Connectivity conn) {
  Paper p;
  p.map = loadMap(test::sourceDir() + "/maps/" + name);
  const FieldParameters params;
  const Grid2D<double> f = potentialField(repulsiveField(p.map.grid, params), *p.map.goal, params);
  p.blocks = makeBlocks(f, p.map.grid, 10, conn);
  p.goal = p.blocks.nodeAt(*p.map.goal);
  return p;
}

TEST(PaperMapsFill, Map4HasTheUTrapMinimumAtBlock55AndTheGoalInBlock85) {
  for (Connectivity conn : {Connectivity::Geometric, Connectivity::Free}) {
    const Paper p = load("map4.yaml", conn);
    EXPECT_EQ(p.goal, 85);
    EXPECT_EQ(localMinima(p.blocks, p.blocks.values(), p.goal), (std::vector<int>{55}));
    // The paper's figure: 55 around 38.8, its free neighbours 40..70, the U's floor far higher.
    EXPECT_GT(p.blocks.value(55), 30.0);
    EXPECT_LT(p.blocks.value(55), 45.0);
    EXPECT_GT(p.blocks.value(65), p.blocks.value(55) + 25.0);
    for (double slope : {0.0, 1.0}) {  // 1: the planner's (the attraction a)
      FillOptions o;
      o.slope = slope;
      const FillResult r = fillBlocks(p.blocks, p.goal, o);
      ASSERT_FALSE(r.trace.empty());
      EXPECT_EQ(r.trace.front().block, 55);
      EXPECT_TRUE(localMinima(p.blocks, r.values, p.goal).empty());
      o.rampTop = 1000.0;  // the paper's figure raises block 55 to 1000
      const FillResult paper = fillBlocks(p.blocks, p.goal, o);
      ASSERT_FALSE(paper.trace.empty());
      EXPECT_EQ(paper.trace.front().block, 55);
      EXPECT_DOUBLE_EQ(paper.trace.front().after, 1000.0);
    }
  }
}

TEST(PaperMapsFill, Map1HasNoTrapAndTheOthersHaveSome) {
  for (const char* name : {"map1.yaml", "map2.yaml", "map3.yaml"}) {
    const Paper p = load(name, Connectivity::Free);
    const auto minima = localMinima(p.blocks, p.blocks.values(), p.goal);
    if (std::string(name) == "map1.yaml") {
      EXPECT_TRUE(minima.empty()) << name;
    } else {
      EXPECT_FALSE(minima.empty()) << name;
    }
    for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood}) {
      FillOptions o;
      o.strategy = st;
      const FillResult r = fillBlocks(p.blocks, p.goal, o);
      EXPECT_TRUE(localMinima(p.blocks, r.values, p.goal).empty()) << name;
    }
  }
}

}  // namespace
}  // namespace bd
