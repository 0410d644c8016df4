// SPDX-License-Identifier: MIT
// Checks of planner output that do not use the planner's own code: a dense-sampling collision
// checker, a brute-force robot-radius inflation, a plain BFS reachability test, and the any-angle
// reference length (8-connected Dijkstra path shortened by line of sight).
#pragma once

#include <optional>
#include <string>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd::test {

// Samples every segment every `step` px and checks that each sample lies in a free pixel. Where two
// consecutive samples lie in diagonally adjacent pixels, bisects until it knows which side pixel
// the segment crosses; if it passes exactly through the vertex, both side pixels must be free.
// Returns a description of the first collision, or nothing when the path is free.
std::optional<std::string> findCollision(const OccupancyGrid& map, const Path& path,
                                         double step = 0.02);

// Robot-radius inflation by brute force: a free pixel is blocked when its square is less than
// radiusPx from a blocked pixel's square (the planner's rule, inflation.h). Blocked: Occupied, and
// Unknown too when `fromUnknown` (inflate()'s default).
OccupancyGrid inflateBruteForce(const OccupancyGrid& map, double radiusPx, bool fromUnknown = true);

// The distance from p to the nearest blocked pixel's square (the nearest point of each square is
// p clamped into it), over the blocked pixels within reachPx + 1 of p's pixel: infinity when none
// is that near, 0 when p is in a blocked pixel or outside the map.
double distanceToObstacleSquares(const OccupancyGrid& map, Point2 p, double reachPx);

// Samples every segment every `step` px; describes the first sample closer than minimumPx to an
// obstacle's square, or nothing.
std::optional<std::string> findClearanceBelow(const OccupancyGrid& map, const Path& path,
                                              double minimumPx, double step = 0.02);

// 4-connected BFS between the pixels that hold a and b (equivalent to 8-connected search without
// corner cutting).
bool reachable(const OccupancyGrid& map, Point2 a, Point2 b);

// 8-connected, no-corner-cutting Dijkstra between the end pixels (its own implementation), the
// polyline a, centres..., b, then greedy string pulling (advance while the next point is in sight,
// with `segmentFree` from the planner library).
// Returns the length in px, or nothing when there is no path.
std::optional<double> anyAngleReferenceLength(const OccupancyGrid& map, Point2 a, Point2 b);

}  // namespace bd::test
