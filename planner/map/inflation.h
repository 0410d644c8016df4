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
// The square-to-square distance is the one distance field's (distance_field.h, exact on integers),
// so every cell is decided exactly; a cell exactly r away keeps the radius and stays free (a
// relative tolerance of 1e-9 on r^2 absorbs the rounding of radiusMetres / resolution).
#pragma once

#include "planner/core/occupancy_grid.h"

namespace bd {

// Throws InputError for a negative or non-finite radius. Radius 0 returns the map unchanged.
OccupancyGrid inflate(const OccupancyGrid& map, double radiusMetres, bool fromUnknown = true);

}  // namespace bd
