// SPDX-License-Identifier: MIT
// Metrics on every path: length (px and m), minimum clearance, number of turns, total turning and
// smoothness (turning per metre).
#pragma once

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/paths/clearance.h"

namespace bd {

struct PathMetrics {
  double lengthPx = 0.0;
  double lengthM = 0.0;
  // Smallest clearance along the path: the exact distance from the path to the nearest obstacle
  // pixel's square (clearance.h), sampled every 0.05 px; where it is. Infinity on a map without
  // blocked pixels; 0 outside the map.
  double minClearancePx = 0.0;
  double minClearanceM = 0.0;
  Point2 minClearanceAt;
  int turns = 0;                 // interior waypoints where the heading changes (by > 1e-6 rad)
  double totalTurningRad = 0.0;  // sum of the absolute heading changes
  // Smoothness: totalTurningRad / lengthM, radians of heading change per metre travelled (lower is
  // smoother; 0 for a straight path or one of no length). Unlike the number of turns it does not
  // grow when a planner samples a curve densely, so planners with few and many waypoints compare.
  double turningPerMetre = 0.0;
};

PathMetrics computePathMetrics(const OccupancyGrid& map, const Path& path);
// With a precomputed ClearanceField(map), for repeated calls.
PathMetrics computePathMetrics(const OccupancyGrid& map, const ClearanceField& clearance,
                               const Path& path);

}  // namespace bd
