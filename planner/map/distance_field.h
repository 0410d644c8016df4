// SPDX-License-Identifier: MIT
// The one distance field of the product: exact squared Euclidean distances from every cell to the
// nearest blocked cell (Felzenszwalb and Huttenlocher 2012, on integers, so every value is exact).
// Inflation (inflation.h), the planners' clearance (paths/clearance.h), the tracking's clearance
// (tracking/clearance_map.h) and the canvas's inflation overlay all read it; what differs between
// them is said here, as options, not by a different transform:
//   - which cells block: Occupied always, Unknown when `unknownBlocks` (planning treats it so);
//   - the border: whether the outside of the map is an obstacle (`MapBorder::Blocked`: tracking,
//     where a robot must not leave the map) or not (`MapBorder::Open`: planning, where a path may
//     run along the map's edge);
//   - centre to centre (squaredCentreDistance) or pixel square to pixel square
//     (squaredSquareDistance: every point of a free pixel keeps the distance).
#pragma once

#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

enum class MapBorder {
  Open,     // the outside of the map is free space
  Blocked,  // the outside of the map is an obstacle (a blocked ring one pixel outside the map)
};

struct DistanceRule {
  bool unknownBlocks = true;
  MapBorder border = MapBorder::Open;
};

// Larger than any squared distance on a map we can hold: the value where nothing blocks.
inline constexpr double kNoObstacle = 1e20;

// Squared distance, in cells^2, from each cell's centre to the nearest blocked cell's centre (0 on
// blocked cells; kNoObstacle when nothing blocks).
Grid2D<double> squaredCentreDistance(const OccupancyGrid& map, DistanceRule rule = {});

// Squared distance, in cells^2, between each cell's closed square and the nearest blocked cell's
// closed square (0 on and next to blocked cells; kNoObstacle when nothing blocks). Every point of
// a cell's square is at least the square root of this from every obstacle square. It is the
// centre distance to the blocked set grown by its 8 neighbours: squares of cells at offsets
// (dx, dy) are max(|dx| - 1, 0), max(|dy| - 1, 0) apart per axis.
Grid2D<double> squaredSquareDistance(const OccupancyGrid& map, DistanceRule rule = {});

}  // namespace bd
