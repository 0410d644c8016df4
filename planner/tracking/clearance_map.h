// SPDX-License-Identifier: MIT
// Distance from every pixel to the nearest blocked one (unknown and the outside of the map count
// as blocked), in pixels: how far a path may move sideways before it touches an obstacle. The one
// distance field's centre distances (map/distance_field.h) with the border blocked.
#pragma once

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

class ClearanceMap {
 public:
  ClearanceMap() = default;
  explicit ClearanceMap(const OccupancyGrid& map);

  // Euclidean distance (pixels) from the centre of the pixel holding p to the centre of the
  // nearest blocked pixel; 0 in a blocked pixel or outside the map.
  double at(Point2 p) const;

  // The smallest clearance sampled every `step` pixels along the segment a-b.
  double alongSegment(Point2 a, Point2 b, double step = 0.25) const;

 private:
  Grid2D<float> m_distance;
};

}  // namespace bd
