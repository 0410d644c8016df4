// SPDX-License-Identifier: MIT
// Is a straight segment free on a grid? An exact grid traversal (Amanatides and Woo 1987, extended
// to a supercover) that every planner and every shortcut in the product shares.
//
// The rule, precisely. A segment a-b is free when every pixel in its "touch set" is free:
//   - every pixel whose closed square [c, c+1] x [r, r+1] meets the segment anywhere other than
//     only at the endpoints a or b;
//   - the pixels that contain a and b themselves (cellOf: floor of the coordinates);
//   - when a lies on a grid vertex and the segment leaves it into the pixel diagonal to a's own
//     pixel, the two pixels beside that diagonal step (likewise for b), so that a polyline turning
//     at a vertex cannot squeeze past a blocked corner there either.
// Consequences: crossing a pixel's interior needs that pixel free; running exactly along a grid
// line needs the pixels on both sides free; passing exactly through a grid vertex needs all four
// pixels around it free, so a segment never squeezes between two diagonally touching blocked pixels
// (the 8-connected search's "no corner cutting" rule, so the two always agree). Pixels outside the
// map are blocked. Ties (a crossing exactly at a vertex) are decided by comparing products of the
// coordinate differences: exact for the half-pixel coordinates of cell centres, exact up to one
// rounding for other doubles.
#pragma once

#include <functional>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

// Calls visit(cell) for every pixel of the touch set (a pixel may be visited more than once; cells
// outside any map are visited too). Stops early and returns false as soon as visit returns false.
bool visitSegmentCells(Point2 a, Point2 b, const std::function<bool(Cell)>& visit);

// Templated traversal for hot loops (no std::function call per cell).
template <typename Visit>
bool forEachSegmentCell(Point2 a, Point2 b, Visit&& visit);

// True when the segment's whole touch set is free on `grid` (see the rule above).
bool segmentFree(const OccupancyGrid& grid, Point2 a, Point2 b);

// True when every segment of the polyline is free.
bool pathFree(const OccupancyGrid& grid, const Path& path);

}  // namespace bd

#include "planner/paths/line_of_sight_impl.h"
