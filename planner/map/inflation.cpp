// SPDX-License-Identifier: MIT
#include "planner/map/inflation.h"

#include <cmath>

#include "planner/core/input_error.h"
#include "planner/map/distance_field.h"

namespace bd {

OccupancyGrid inflate(const OccupancyGrid& map, double radiusMetres, bool fromUnknown) {
  if (!std::isfinite(radiusMetres) || radiusMetres < 0.0) {
    throw InputError("robot radius must be a finite number >= 0 metres");
  }
  if (map.resolution() <= 0.0)
    throw InputError("the map's resolution must be > 0");
  OccupancyGrid out = map;
  if (radiusMetres == 0.0 || map.width() == 0 || map.height() == 0)
    return out;
  const double r = radiusMetres / map.resolution();
  const double limit = r * r * (1.0 - 1e-9);
  const Grid2D<double> dist = squaredSquareDistance(map, {fromUnknown, MapBorder::Open});
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      if (map.state(col, row) == CellState::Free && dist(col, row) < limit) {
        out.setState(col, row, CellState::Occupied);
      }
    }
  }
  return out;
}

}  // namespace bd
