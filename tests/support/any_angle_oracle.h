// SPDX-License-Identifier: MIT
// The exact any-angle shortest path on a grid, for tests (issue #25): nothing of the planner
// library is used, its segment test (line_of_sight.h) least of all.
//
// The free space is the map minus the closed squares of its blocked pixels (pixels outside the map
// are blocked): an open set, so a shortest path is an infimum that hugs obstacle corners. Its
// length is the shortest path in the visibility graph whose nodes are the two endpoints and the
// convex obstacle corners (grid vertices with exactly one blocked pixel among the four around
// them), an edge joining two nodes when the segment between them stays in the closure of the free
// space without crossing a pinch (a vertex between two diagonally touching blocked pixels) or
// the inside of the blocked region (the segment test below, written here). Only bitangent edges
// are tried (the line touches each corner it joins without entering its square), which every
// shortest path consists of. A* with the Euclidean distance, edges tested when first needed.
#pragma once

#include <cstddef>
#include <optional>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd::test {

// True when the segment a-b lies in the closure of the free space and can be moved into the free
// space by an arbitrarily small change of the path (no blocked square's inside, no run between
// two blocked pixels, no pinch vertex passed). Pure arithmetic on the crossing points with the
// grid lines; shares no code with the planner.
bool segmentClearOfSquares(const OccupancyGrid& map, Point2 a, Point2 b);

// Number of nodes the oracle's visibility graph would have (the convex corners): the caller's
// gauge of what the oracle costs.
std::size_t convexCornerCount(const OccupancyGrid& map);

// The any-angle shortest path length from a to b (both in free pixels), px; nothing when none.
std::optional<double> anyAngleOptimumLength(const OccupancyGrid& map, Point2 a, Point2 b);

}  // namespace bd::test
