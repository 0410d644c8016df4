// SPDX-License-Identifier: MIT
// Backfilling local-minimum blocks until no trap remains, recorded as a steppable trace.
// The fill works on the nodes of the block graph (block_grid.h): the blocks themselves, or with
// Free connectivity their connected free parts. Every "block" id below is a node id, which is the
// block's id unless a wall cuts the block into parts.
//   PaperRamp: the paper's flowchart (find the lowest local-minimum block, raise it, search again),
//              the first raised block to the ramp top V1, each later one by a strictly smaller
//              boost.
//   LiteralRamp: the published rule taken literally: the first raised block to V1, each later one
//              to a value a little below the previous one (1000, 997.5, 996.0, 994.9, ... on map 4). It
//              can re-trap a block raised before; the fill then stops and says where (cycle).
//   PriorityFlood: Priority-Flood with epsilon (Barnes, Lehman and Mulla 2014) from the goal block
//              over the block graph: raises each trap only as far as needed, O(B log B).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"
#include "planner/core/stop_condition.h"

namespace bd {

enum class FillStrategy { PaperRamp, PriorityFlood, LiteralRamp };

struct FillOptions {
  FillStrategy strategy = FillStrategy::PaperRamp;
  double rampTop = 0.0;   // V1; 0 = derive from the field (documented in the .cpp)
  double epsilon = 1e-3;  // PriorityFlood's minimal rise per step
  // PaperRamp: the drain-safe base's rise per pixel of distance between block centres (see
  // fill.cpp). The planner passes the field's attraction a, so a filled basin slopes towards its
  // exits as the attraction would; 0 gives the minimal step only. PriorityFlood ignores it.
  double slope = 0.0;
  // LiteralRamp: the first step below V1 (0 = V1 / 400, the paper's 1000 -> 997.5); the k-th
  // raised block sits 1.5 * literalStep / (k - 0.5) below the one before (997.5 -> 996.0).
  double literalStep = 0.0;
};

// The options Bulldozer fills with (the planner, `bulldozer bulldoze`, the views): `strategy`, and
// the ramp's slope equal to the field's attraction, so a filled basin drains as the attraction
// would.
inline FillOptions fillOptionsFor(FillStrategy strategy, const FieldParameters& field) {
  FillOptions o;
  o.strategy = strategy;
  o.slope = field.attraction;
  return o;
}

// "paper", "flood", "literal" (the names the planner's `fill` parameter and the CLI use). Throws
// InputError for another name.
FillStrategy fillStrategyNamed(const std::string& name);
const char* nameOf(FillStrategy strategy);

// One iteration: node `block` was raised from `before` to `after` (k is 1-based).
struct FillEvent {
  int k = 0;
  int block = 0;
  double before = 0.0;
  double after = 0.0;
  std::vector<std::pair<int, double>> neighbours;  // (id, value) at that moment, ascending id
};

// Where a fill rule cycles: at iteration `iteration` the lowest trap is `block`, which iteration
// `raisedAt` had already raised to `value`. The rule would raise it again (and again): the fill
// stops instead.
struct FillCycle {
  int block = 0;
  int iteration = 0;
  int raisedAt = 0;
  double value = 0.0;
};

struct FillResult {
  std::vector<double> values;      // the filled block values, index id - 1
  std::vector<FillEvent> trace;    // in order
  std::vector<int> unreachable;    // passable blocks with no connected route to the goal's block
  bool stopped = false;            // the stop condition fired before the fill finished
  std::vector<int> initialMinima;  // localMinima() of the unfilled field, ascending id
  double rampTop = 0.0;  // PaperRamp, LiteralRamp: the V1 used (derived or given); 0 for PriorityFlood
  std::optional<FillCycle> cycle;  // set when the rule re-trapped a raised block and stopped
};

// The fast fill: a raised block's status can only change its own and its neighbours' status, so
// the candidates live in a min-heap keyed by (value, id); O(log B) per iteration.
FillResult fillBlocks(const BlockGrid& blocks, int goalBlock, const FillOptions& options,
                      const StopCondition& stop = StopCondition::never());

// Blocks (passable, not the goal's) whose value is not above any of their passable neighbours: no
// strictly lower step leaves them. Ascending id; includes pockets unreachable from the goal.
std::vector<int> localMinima(const BlockGrid& blocks, const std::vector<double>& values,
                             int goalBlock);

// Passable blocks (and the goal's block) joined to the goal's block by the block graph.
std::vector<bool> reachableFromGoal(const BlockGrid& blocks, int goalBlock);

}  // namespace bd
