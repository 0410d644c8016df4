// SPDX-License-Identifier: MIT
// Robot-radius inflation: block every cell the robot's disc could not stand in, measured against
// the obstacle pixels' real square extent.
//
// Definition: with r = radiusMetres / resolution (in cells), a Free cell becomes Occupied when the
// distance between its closed square and the closed square of some blocked cell is < r. A path on
// the inflated map may pass anywhere inside its free pixels (shortcuts run along pixel edges), so
// the whole free square must keep the radius, not only its centre: every point of a path that stays
// in free pixels is then at least r from every obstacle's square. The price is at most one pixel
// per side (a gap needs 2r + 1 to 2r + 2 free pixels instead of 2r). Blocked cells are Occupied
// cells, and Unknown cells when `fromUnknown` (planning treats Unknown as blocked). Unknown cells
// stay Unknown. The map border is not an obstacle.
//
// Square-to-square distance is a centre-to-centre distance in disguise: the squares of cells at
// offsets (dx, dy) are max(|dx| - 1, 0), max(|dy| - 1, 0) apart per axis, which is the centre
// distance to the nearest cell of the blocked set grown by its 8 neighbours. So an exact squared
// Euclidean distance transform (Felzenszwalb and Huttenlocher 2012) on integers decides every cell
// exactly; a cell exactly r away keeps the radius and stays free (a relative tolerance of 1e-9 on
// r^2 absorbs the rounding of radiusMetres / resolution).
#pragma once

#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

// Throws InputError for a negative or non-finite radius. Radius 0 returns the map unchanged.
OccupancyGrid inflate(const OccupancyGrid& map, double radiusMetres, bool fromUnknown = true);

// Squared distance, in cells^2, from each cell's centre to the nearest blocked cell's centre
// (a huge value when the map has none).
Grid2D<double> squaredDistanceToBlocked(const OccupancyGrid& map, bool fromUnknown = true);

// Squared distance, in cells^2, between each cell's closed square and the nearest blocked cell's
// closed square (0 on and next to blocked cells, a huge value when the map has none). Every point
// of a cell's square is at least the square root of this from every obstacle: the planner's
// clearance per pixel.
Grid2D<double> squaredSquareDistanceToBlocked(const OccupancyGrid& map, bool fromUnknown = true);

}  // namespace bd
