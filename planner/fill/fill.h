// SPDX-License-Identifier: MIT
// Backfilling local-minimum blocks until no trap remains, recorded as a steppable trace.
// The fill works on the nodes of the block graph (block_grid.h): the blocks themselves, or with
// Free connectivity their connected free parts. Every "block" id below is a node id, which is the
// block's id unless a wall cuts the block into parts.
//   PaperRamp: the paper's flowchart (find the lowest local-minimum block, raise it, search again),
//              the first raised block to the ramp top V1, each later one by a strictly smaller
//              boost.
//   PriorityFlood: Priority-Flood with epsilon (Barnes, Lehman and Mulla 2014) from the goal block
//              over the block graph: raises each trap only as far as needed, O(B log B).
#pragma once

#include <utility>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"
#include "planner/planning/stop_condition.h"

namespace bd {

enum class FillStrategy { PaperRamp, PriorityFlood };

struct FillOptions {
  FillStrategy strategy = FillStrategy::PaperRamp;
  double rampTop = 0.0;   // V1; 0 = derive from the field (documented in the .cpp)
  double epsilon = 1e-3;  // PriorityFlood's minimal rise per step
  // PaperRamp: the drain-safe base's rise per pixel of distance between block centres (see
  // fill.cpp). The planner passes the field's attraction a, so a filled basin slopes towards its
  // exits as the attraction would; 0 gives the minimal step only. PriorityFlood ignores it.
  double slope = 0.0;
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

// One iteration: node `block` was raised from `before` to `after` (k is 1-based).
struct FillEvent {
  int k = 0;
  int block = 0;
  double before = 0.0;
  double after = 0.0;
  std::vector<std::pair<int, double>> neighbours;  // (id, value) at that moment, ascending id
};

struct FillResult {
  std::vector<double> values;      // the filled block values, index id - 1
  std::vector<FillEvent> trace;    // in order
  std::vector<int> unreachable;    // passable blocks with no connected route to the goal's block
  bool stopped = false;            // the stop condition fired before the fill finished
  std::vector<int> initialMinima;  // localMinima() of the unfilled field, ascending id
  double rampTop = 0.0;            // PaperRamp: the V1 used (derived or given); 0 for PriorityFlood
};

// The fast fill: a raised block's status can only change its own and its neighbours' status, so
// the candidates live in an ordered set keyed by (value, id); O(log B) per iteration.
FillResult fillBlocks(const BlockGrid& blocks, int goalBlock, const FillOptions& options,
                      const StopCondition& stop = StopCondition::never());

// The plain reference: rescans every block for the lowest minimum at every iteration, O(B) each.
// Gives exactly the same result and trace as fillBlocks (tests compare them).
FillResult fillBlocksReference(const BlockGrid& blocks, int goalBlock, const FillOptions& options,
                               const StopCondition& stop = StopCondition::never());

// Blocks (passable, not the goal's) whose value is not above any of their passable neighbours: no
// strictly lower step leaves them. Ascending id; includes pockets unreachable from the goal.
std::vector<int> localMinima(const BlockGrid& blocks, const std::vector<double>& values,
                             int goalBlock);

// Passable blocks (and the goal's block) joined to the goal's block by the block graph.
std::vector<bool> reachableFromGoal(const BlockGrid& blocks, int goalBlock);

}  // namespace bd
