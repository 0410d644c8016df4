// SPDX-License-Identifier: MIT
#include "planner/fill/fill.h"

#include <gtest/gtest.h>

#include <map>
#include <queue>

#include "planner/core/input_error.h"
#include "planner/field/potential_field.h"
#include "tests/support/random_maps.h"
#include "tests/support/reference_fill.h"

namespace bd {
namespace {

struct Filled {
  OccupancyGrid map;
  BlockGrid blocks;
  int goal = 0;
};

Filled prepare(const test::SmallScene& scene, int blockSize, Connectivity conn) {
  FieldParameters p;
  const Grid2D<double> f = potentialField(repulsiveField(scene.map, p), scene.goal, p);
  Filled s{scene.map, makeBlocks(f, scene.map, blockSize, conn), 0};
  s.goal = s.blocks.nodeAt(scene.goal);
  return s;
}

// The test's own view of the block graph: passable blocks (and the goal's) joined by neighbours().
bool node(const BlockGrid& b, int id, int goal) {
  return id == goal || b.passable(id);
}

std::vector<bool> bfs(const BlockGrid& b, int goal) {
  std::vector<bool> seen(b.nodeCount(), false);
  std::queue<int> q;
  q.push(goal);
  seen[goal - 1] = true;
  while (!q.empty()) {
    const int c = q.front();
    q.pop();
    for (int n : b.neighbours(c))
      if (node(b, n, goal) && !seen[n - 1]) {
        seen[n - 1] = true;
        q.push(n);
      }
  }
  return seen;
}

// Steps to the lowest neighbour (lowest id on ties) from `from`; "" when it strictly decreases all
// the way to the goal, else what went wrong.
std::string descend(const BlockGrid& b, const std::vector<double>& v, int goal, int from) {
  int cur = from;
  for (int steps = 0; steps <= b.nodeCount(); ++steps) {
    if (cur == goal)
      return "";
    int best = 0;
    for (int n : b.neighbours(cur))
      if (node(b, n, goal) && (best == 0 || v[n - 1] < v[best - 1]))
        best = n;
    if (best == 0)
      return "block " + std::to_string(cur) + " has no neighbour";
    if (!(v[best - 1] < v[cur - 1]))
      return "trapped at block " + std::to_string(cur) + " (" + std::to_string(v[cur - 1]) +
             ") starting from " + std::to_string(from);
    cur = best;
  }
  return "no end";
}

void expectGuarantee(const Filled& s, const FillResult& r, const std::string& what) {
  const std::vector<bool> reach = bfs(s.blocks, s.goal);
  std::vector<int> unreachable;
  for (int id = 1; id <= s.blocks.nodeCount(); ++id) {
    ASSERT_GE(r.values[id - 1], s.blocks.value(id)) << what << ": a fill only raises";
    if (!reach[id - 1]) {
      if (s.blocks.passable(id))
        unreachable.push_back(id);
      ASSERT_EQ(r.values[id - 1], s.blocks.value(id)) << what << ": unreachable blocks stay";
      continue;
    }
    const std::string err = descend(s.blocks, r.values, s.goal, id);
    ASSERT_EQ(err, "") << what;
  }
  ASSERT_EQ(r.unreachable, unreachable) << what;
  ASSERT_FALSE(r.stopped);
  std::vector<char> raised(s.blocks.nodeCount(), 0);
  for (const FillEvent& e : r.trace) {
    ASSERT_GT(e.after, e.before) << what;
    ASSERT_FALSE(raised[e.block - 1]) << what << ": block " << e.block << " raised twice";
    raised[e.block - 1] = 1;
  }
}

FillOptions options(FillStrategy strategy) {
  FillOptions o;
  o.strategy = strategy;
  return o;
}

TEST(Fill, GuaranteeHoldsOnAThousandRandomMapsForBothStrategies) {
  std::map<std::string, int> kinds;
  long rampIterations = 0, floodIterations = 0, blocks = 0;
  for (unsigned seed = 1; seed <= 1200; ++seed) {
    const test::SmallScene scene = test::smallScene(seed);
    if (!scene.map.isFree(scene.goal))
      continue;
    ++kinds[scene.kind];
    const int s = 3 + int(seed % 8);
    const Filled setup = prepare(scene, s, Connectivity::Free);
    const std::string what =
        scene.kind + " seed " + std::to_string(seed) + " s " + std::to_string(s);
    FillOptions rampOptions = options(FillStrategy::PaperRamp);
    rampOptions.slope = seed % 2 ? 1.0 : 0.0;  // the planner's slope (a = 1) on every other map
    const FillResult ramp = fillBlocks(setup.blocks, setup.goal, rampOptions);
    expectGuarantee(setup, ramp, "ramp " + what);
    const FillResult flood =
        fillBlocks(setup.blocks, setup.goal, options(FillStrategy::PriorityFlood));
    expectGuarantee(setup, flood, "flood " + what);
    rampIterations += long(ramp.trace.size());
    if (getenv("FILL_STATS"))
      std::printf("%s %ld %d %zu %zu\n", what.c_str(), long(ramp.trace.size()),
                  setup.blocks.count(), flood.trace.size(), ramp.initialMinima.size());
    floodIterations += long(flood.trace.size());
    blocks += setup.blocks.count();
  }
  int total = 0;
  for (const auto& [kind, n] : kinds)
    total += n;
  EXPECT_GE(total, 1000);
  for (const char* k : {"u0", "u1", "u2", "u3", "nested", "maze", "clutter", "gaps"})
    EXPECT_GE(kinds[k], 50) << k;
  // The maps really have traps to fill.
  EXPECT_GT(rampIterations, total);
  EXPECT_GT(floodIterations, total);
  std::printf("maps %d blocks %ld ramp iterations %ld flood iterations %ld\n", total, blocks,
              rampIterations, floodIterations);
}

// The product's fill against tests/support/reference_fill.h, written apart from it (its own
// reachability, trap test, rescan for the lowest trap, Dijkstra and Priority-Flood): the same
// values, unreachable blocks, initial minima and trace, event by event, for every strategy.
void expectSameAsReference(const Filled& setup, const FillOptions& o, const std::string& what) {
  const FillResult fast = fillBlocks(setup.blocks, setup.goal, o);
  const FillResult slow = test::referenceFill(setup.blocks, setup.goal, o);
  ASSERT_EQ(fast.values, slow.values) << what;
  ASSERT_EQ(fast.unreachable, slow.unreachable) << what;
  ASSERT_EQ(fast.initialMinima, slow.initialMinima) << what;
  ASSERT_EQ(fast.rampTop, slow.rampTop) << what;
  ASSERT_EQ(fast.cycle.has_value(), slow.cycle.has_value()) << what;
  ASSERT_EQ(fast.trace.size(), slow.trace.size()) << what;
  for (std::size_t i = 0; i < fast.trace.size(); ++i) {
    ASSERT_EQ(fast.trace[i].k, slow.trace[i].k) << what << " event " << i;
    ASSERT_EQ(fast.trace[i].block, slow.trace[i].block) << what << " event " << i;
    ASSERT_EQ(fast.trace[i].before, slow.trace[i].before) << what << " event " << i;
    ASSERT_EQ(fast.trace[i].after, slow.trace[i].after) << what << " event " << i;
    ASSERT_EQ(fast.trace[i].neighbours, slow.trace[i].neighbours) << what << " event " << i;
  }
}

TEST(Fill, EveryStrategyGivesTheSameResultAndTraceAsTheIndependentReference) {
  long events = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const test::SmallScene scene = test::smallScene(seed);
    if (!scene.map.isFree(scene.goal))
      continue;
    for (Connectivity conn : {Connectivity::Free, Connectivity::Geometric}) {
      const Filled setup = prepare(scene, 3 + int(seed % 6), conn);
      FillOptions o;
      if (seed % 3 == 0)
        o.rampTop = 1000.0;
      o.slope = seed % 2 ? 1.0 : 0.0;
      const std::string what = "seed " + std::to_string(seed);
      expectSameAsReference(setup, o, "paper " + what);
      FillOptions flood = options(FillStrategy::PriorityFlood);
      flood.epsilon = seed % 2 ? 1e-3 : 0.5;
      expectSameAsReference(setup, flood, "flood " + what);
      events += long(fillBlocks(setup.blocks, setup.goal, o).trace.size());
    }
  }
  EXPECT_GT(events, 1000);  // the maps have traps to fill
}

// A ring (one-pixel blocks, Geometric) whose top row holds a basin between two exits: the left one
// (a hump of 23) two blocks from the start at column 4, the right one lower (20) but nine blocks
// away. The goal is at the ring's left (0, 1); a free area below makes the minimal step g small.
// With the minimal step only, the filled basin drains towards the lowest exit (the long way round);
// with slope = 1 (the attraction) towards the nearer one, as a robot should go.
TEST(Fill, SlopeMakesAFilledBasinDrainTowardsTheNearestExit) {
  const int w = 16, h = 13;
  OccupancyGrid map(w, h);
  Grid2D<double> f(w, h, 0.0);
  for (int c = 1; c < w - 1; ++c)
    map.setState(c, 1, CellState::Occupied);
  for (int r = 2; r < h; ++r)
    for (int c = 0; c < w; ++c)
      f(c, r) = c + 1 + (r - 2);  // down to the bottom row of the ring, then left to the goal
  f(0, 1) = 0.0;                  // the goal
  f(0, 0) = 1.0;
  f(1, 0) = 2.0;
  f(2, 0) = 23.0;  // the left exit: a hump
  for (int c = 3; c <= 12; ++c)
    f(c, 0) = 0.3 + 0.01 * c;  // the basin
  f(13, 0) = 20.0;             // the right exit, lower; then 19, 18 round the corner
  f(14, 0) = 19.0;
  f(15, 0) = 18.0;
  f(15, 1) = 17.0;
  const BlockGrid blocks = makeBlocks(f, map, 1, Connectivity::Geometric);
  const int goal = blocks.id(1, 0), start = blocks.id(0, 4);
  auto firstExit = [&](double slope) {
    FillOptions o;
    o.slope = slope;
    const FillResult r = fillBlocks(blocks, goal, o);
    EXPECT_TRUE(localMinima(blocks, r.values, goal).empty());
    int at = start;
    for (int steps = 0; steps < blocks.count() && at != goal; ++steps) {
      int next = 0;
      for (int n : blocks.neighbours(at))
        if (blocks.passable(n) && r.values[n - 1] < r.values[at - 1] &&
            (next == 0 || r.values[n - 1] < r.values[next - 1]))
          next = n;
      if (next == 0)
        break;
      at = next;
      if (at == blocks.id(0, 2) || at == blocks.id(0, 13))
        return blocks.colOf(at);
    }
    return -1;
  };
  EXPECT_EQ(firstExit(0.0), 13);
  EXPECT_EQ(firstExit(1.0), 2);
}

// A hand-made block grid through the public builder: values straight from `field`.
Filled fromValues(int cols, int rows, const std::vector<double>& values, int goal) {
  Grid2D<double> f(cols, rows);
  for (int i = 0; i < cols * rows; ++i)
    f.data()[i] = values[i];
  OccupancyGrid map(cols, rows);
  return {map, makeBlocks(f, map, 1, Connectivity::Geometric), goal};
}

TEST(Fill, PaperRampRaisesTheLowestMinimumToTheTopThenSlopesDown) {
  // A 5 x 3 strip: goal at block 1 (value 0); blocks 12, 13 form a basin below their neighbours.
  // Row-major ids: 1..5 / 6..10 / 11..15.
  const std::vector<double> v = {0, 5, 6, 7, 8,  //
                                 5, 6, 7, 8, 9,  //
                                 6, 7, 3, 4, 10};
  const Filled s = fromValues(5, 3, v, 1);
  FillOptions o;
  o.rampTop = 1000.0;
  const FillResult r = fillBlocks(s.blocks, 1, o);
  ASSERT_GE(r.trace.size(), 2u);
  EXPECT_EQ(r.initialMinima, (std::vector<int>{13}));
  EXPECT_EQ(r.trace[0].k, 1);
  EXPECT_EQ(r.trace[0].block, 13);
  EXPECT_EQ(r.trace[0].before, 3.0);
  EXPECT_NEAR(r.trace[0].after, 1000.0, 1e-9);
  EXPECT_EQ(r.trace[0].neighbours,
            (std::vector<std::pair<int, double>>{{7, 6}, {8, 7}, {9, 8}, {12, 7}, {14, 4}}));
  // Then 14 (4) is the minimum. It is a dead end behind 13, so the ramp rises towards it: the
  // raised region slopes down towards its exit, by a small step, far above the unraised field.
  EXPECT_EQ(r.trace[1].block, 14);
  EXPECT_GT(r.values[14 - 1], r.values[13 - 1]);
  EXPECT_LT(r.values[14 - 1], r.values[13 - 1] + 10.0);
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    EXPECT_GT(r.trace[i].after, r.trace[i].before);
  }
  expectGuarantee(s, r, "strip");
}

TEST(Fill, DerivedRampTopSitsAboveEveryReachableBlock) {
  const std::vector<double> v = {0, 5, 6, 7, 8, 5, 6, 7, 8, 9, 6, 7, 3, 4, 10};
  const Filled s = fromValues(5, 3, v, 1);
  const FillResult r = fillBlocks(s.blocks, 1, FillOptions{});
  EXPECT_DOUBLE_EQ(r.rampTop, 10.0 + 10.0);  // max + range
  EXPECT_NEAR(r.trace.front().after, 20.0, 1e-9);
}

// A dead-end pocket: the literal rule (block k set to a value a little below block k-1's) re-traps
// block 7, whose only neighbour was raised before it, and never ends.
TEST(Fill, ADeadEndThatTrapsTheLiteralRuleEndsWithEveryBlockRaisedOnce) {
  // One row: the goal (0), a barrier (50), then the pocket 5 4 3 4 6 with its dead end at 7.
  const std::vector<double> v = {0, 50, 5, 4, 3, 4, 6};
  const Filled s = fromValues(7, 1, v, 1);
  for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood}) {
    const FillResult r = fillBlocks(s.blocks, 1, options(st));
    EXPECT_EQ(r.trace.size(), 5u);  // 3..7, once each (expectGuarantee checks "once")
    expectGuarantee(s, r, "dead end");
    for (int id = 3; id <= 7; ++id)
      EXPECT_GT(r.values[id - 1], r.values[id - 2]) << id;
  }
  FillOptions o;
  o.rampTop = 1000.0;
  const FillResult r = fillBlocks(s.blocks, 1, o);
  EXPECT_EQ(r.trace[0].block, 5);  // the lowest trap first, to the ramp top
  EXPECT_NEAR(r.trace[0].after, 1000.0, 1e-9);
}

TEST(Fill, PriorityFloodRaisesEachTrapOnlyAsFarAsNeeded) {
  const std::vector<double> v = {0, 5, 6, 7, 8, 5, 6, 7, 8, 9, 6, 7, 3, 4, 10};
  const Filled s = fromValues(5, 3, v, 1);
  FillOptions o;
  o.strategy = FillStrategy::PriorityFlood;
  o.epsilon = 0.5;
  const FillResult r = fillBlocks(s.blocks, 1, o);
  // The basin 13 (3), 14 (4) spills over its lowest rim block, 7 (6): 13 just above it, 14 just
  // above 13. Nothing else moves.
  EXPECT_EQ(r.values[13 - 1], 6.5);
  EXPECT_EQ(r.values[14 - 1], 7.0);
  ASSERT_EQ(r.trace.size(), 2u);
  EXPECT_EQ(r.trace[0].block, 13);
  EXPECT_EQ(r.trace[1].block, 14);
  expectGuarantee(s, r, "flood strip");
}

TEST(Fill, UnreachablePocketsAreReportedAndLeftAlone) {
  OccupancyGrid map(30, 30);
  test::fillRect(map, 0, 12, 30, 15);  // a wall across the map
  const test::SmallScene scene{map, {5.5, 25.5}, "wall"};
  for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood}) {
    const Filled s = prepare(scene, 3, Connectivity::Free);
    const FillResult r = fillBlocks(s.blocks, s.goal, options(st));
    EXPECT_EQ(r.unreachable.size(), 40u);  // the 4 block rows above the wall, 10 each
    expectGuarantee(s, r, "wall");
  }
}

// The goal's block is a solid wall block between two rooms that no other route joins: the fill
// reaches both rooms through the goal's node (the fast fill reads the map's component labels, and
// an impassable goal node must join the components of its neighbours, as the search does).
TEST(Fill, AnImpassableGoalBlockJoinsTheRoomsOnItsSides) {
  OccupancyGrid map(30, 30);
  test::fillRect(map, 10, 0, 15, 30);  // a wall one block (s = 5) wide, top to bottom
  const test::SmallScene scene{map, {12.5, 12.5}, "wall"};
  const Filled s = prepare(scene, 5, Connectivity::Geometric);
  ASSERT_FALSE(s.blocks.passable(s.goal));
  const int left = s.blocks.id(2, 1), right = s.blocks.id(2, 3);
  ASSERT_NE(s.blocks.component(left), s.blocks.component(right));
  for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood}) {
    const FillResult r = fillBlocks(s.blocks, s.goal, options(st));
    EXPECT_TRUE(r.unreachable.empty()) << nameOf(st);
    expectGuarantee(s, r, "wall");
  }
  for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood})
    expectSameAsReference(s, options(st), nameOf(st));
}

TEST(Fill, EnclosedGoalOneBlockAndAllObstacleMapsTerminate) {
  OccupancyGrid box(30, 30);
  test::drawU(box, 0, 10, 10, 20, 20, 1);
  test::fillRect(box, 10, 10, 20, 11);  // close the U: the goal is boxed in
  const test::SmallScene enclosed{box, {15.5, 15.5}, "box"};
  OccupancyGrid one(7, 7);
  const test::SmallScene single{one, {3.5, 3.5}, "one"};
  OccupancyGrid solid(20, 20);
  test::fillRect(solid, 0, 0, 20, 20);
  const test::SmallScene walls{solid, {3.5, 3.5}, "solid"};
  for (const auto& scene : {enclosed, single, walls})
    for (Connectivity c : {Connectivity::Free, Connectivity::Geometric})
      for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood}) {
        const Filled s = prepare(scene, scene.kind == "one" ? 10 : 5, c);
        const FillResult r = fillBlocks(s.blocks, s.goal, options(st));
        EXPECT_FALSE(r.stopped);
        if (scene.kind == "one") {
          EXPECT_EQ(s.blocks.count(), 1);
        }
        if (scene.kind == "solid") {
          EXPECT_TRUE(r.trace.empty());
        }
        expectGuarantee(s, r, scene.kind);
      }
}

TEST(Fill, StopConditionIsCheckedInTheLoop) {
  const test::SmallScene scene = test::smallScene(2);  // a maze
  const Filled s = prepare(scene, 3, Connectivity::Free);
  StopCondition stop;
  stop.cancel();
  for (FillStrategy st : {FillStrategy::PaperRamp, FillStrategy::PriorityFlood}) {
    const FillResult r = fillBlocks(s.blocks, s.goal, options(st), stop);
    EXPECT_TRUE(r.stopped);
    EXPECT_TRUE(r.trace.empty());
  }
}

TEST(Fill, RejectsABadGoalBlockAndEpsilon) {
  const Filled s = fromValues(2, 2, {0, 1, 2, 3}, 1);
  EXPECT_THROW(fillBlocks(s.blocks, 0, FillOptions{}), InputError);
  EXPECT_THROW(fillBlocks(s.blocks, 5, FillOptions{}), InputError);
  FillOptions o;
  o.epsilon = 0.0;
  EXPECT_THROW(fillBlocks(s.blocks, 1, o), InputError);
}

// The paper's geometric 8-neighbourhood ignores walls inside and between blocks: after filling,
// its descent is strictly decreasing in its own graph, but it steps between blocks that no free
// path joins. The Free mode on the same map gives a drivable block route. A known limit of the
// paper.
TEST(Fill, GeometricModeStepsThroughAThinWallAKnownLimitOfThePaper) {
  OccupancyGrid map(60, 60);
  // A U opening upwards, walls 1 px thick on block borders, goal right below it.
  test::fillRect(map, 20, 40, 41, 41);
  test::fillRect(map, 20, 10, 21, 41);
  test::fillRect(map, 40, 10, 41, 41);
  const test::SmallScene scene{map, {30.5, 50.5}, "thin U"};
  const Filled geo = prepare(scene, 10, Connectivity::Geometric);
  const Filled free = prepare(scene, 10, Connectivity::Free);
  const int inside = geo.blocks.blockAt({30.5, 35.5});
  auto route = [](const Filled& s, const std::vector<double>& v, int from) {
    std::vector<int> out{from};
    while (out.back() != s.goal && out.size() < 100) {
      int best = 0;
      for (int n : s.blocks.neighbours(out.back()))
        if (node(s.blocks, n, s.goal) && (best == 0 || v[n - 1] < v[best - 1]))
          best = n;
      out.push_back(best);
    }
    return out;
  };
  const FillResult g = fillBlocks(geo.blocks, geo.goal, FillOptions{});
  expectGuarantee(geo, g, "geometric");  // fine in its own graph...
  const std::vector<int> gr = route(geo, g.values, inside);
  bool crossesWall = false;
  for (std::size_t i = 1; i < gr.size(); ++i)
    if (!free.blocks.connected(gr[i - 1], gr[i]))
      crossesWall = true;
  EXPECT_TRUE(crossesWall) << "...but its route is not drivable";
  const FillResult f = fillBlocks(free.blocks, free.goal, FillOptions{});
  expectGuarantee(free, f, "free");
  const std::vector<int> fr = route(free, f.values, inside);
  for (std::size_t i = 1; i < fr.size(); ++i)
    EXPECT_TRUE(free.blocks.connected(fr[i - 1], fr[i]));
  EXPECT_EQ(fr.back(), free.goal);
  EXPECT_GT(fr.size(), gr.size());  // the drivable route goes around the U
}

}  // namespace
}  // namespace bd
