// SPDX-License-Identifier: MIT
// The fill (planner/fill/fill.h) written again, plainly and from its specification, for the tests
// to compare the product's fill against. It shares no code with planner/fill/fill.cpp: its own
// reachability (a breadth-first search over BlockGrid::neighbours()), its own trap test, a full
// rescan for the lowest trap at every iteration, its own Dijkstra (std::set) for the PaperRamp's
// drain-safe base F, and a Priority-Flood that takes the lowest open node by a linear scan.
// Only the block graph (BlockGrid) and the option and result types are the product's.
//
// The specification it follows (the comment at the top of fill.cpp):
//   node      the goal's node, or a passable one; edges are neighbours() between nodes.
//   trap      a node reachable from the goal, not the goal's, with no strictly lower node neighbour.
//   order     the lowest trap first, the lowest id on ties (PaperRamp, LiteralRamp).
//   K, S, g   the reachable node count, the reachable value range (1 when flat), max(epsilon, S / K).
//   w(c, n)   max(g, slope * s) between side neighbours, max(g, slope * s * sqrt 2) diagonally.
//   F         F(goal) = value(goal), F(n) = max(value(n), min over c of F(c) + w(c, n)).
//   V1        rampTop, or max(highest reachable value, highest reachable F) + S.
//   PaperRamp after_k = F(v) + D + g K / (2 (K + k - 1)), D = max(0, V1 - F(v_1) - g / 2).
//   Literal   after_1 = V1, after_k = after_(k-1) - 1.5 step / (k - 0.5), step = literalStep or V1/400.
//   cycle     the lowest trap was raised before: stop and say so.
//   Flood     from the goal, pop the lowest open node (lowest id on ties); each unvisited neighbour
//             not above it is raised to its value + epsilon (the next double when that rounds away).
// "x + w" is always taken as "strictly above x": the next double when the sum rounds back to x.
#pragma once

#include "planner/blocks/block_grid.h"
#include "planner/fill/fill.h"

namespace bd::test {

FillResult referenceFill(const BlockGrid& blocks, int goalBlock, const FillOptions& options);

}  // namespace bd::test
