// SPDX-License-Identifier: MIT
// Clearance: how far a point, a segment or a path stays from the obstacles' real pixel squares, on
// the map as it is (not inflated). Unknown pixels count as obstacles; the map border does not.
#pragma once

#include <cstdint>
#include <limits>

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

class ClearanceField {
 public:
  ClearanceField() = default;
  explicit ClearanceField(const OccupancyGrid& map);

  // Pixels: every point of pixel c's square is at least this far from every obstacle square (the
  // exact square-to-square distance, inflation.h). 0 on and next to obstacles and outside the map;
  // infinity on a map without obstacles.
  double ofPixel(Cell c) const;
  double ofPixel(Point2 p) const { return ofPixel(cellOf(p)); }

  // Pixels: the exact distance from p to the nearest obstacle square; 0 inside one or outside the
  // map, infinity without obstacles. Where p's pixel has at least `cap` of clearance, that pixel
  // clearance (a lower bound, >= cap) instead: cheaper far from the obstacles.
  double at(Point2 p, double cap = std::numeric_limits<double>::infinity()) const;

  // A lower bound of the clearance along the segment a-b: the least pixel clearance over the
  // pixels it touches (line_of_sight.h's touch set).
  double ofSegment(Point2 a, Point2 b) const;

  struct Lowest {
    double px = 0.0;  // the smallest clearance found, exact at the samples
    Point2 where;     // where it is
  };
  // The path's smallest clearance, sampled every `step` px along every segment and at every
  // waypoint (so at most step / 2 above the true minimum). Infinity on a map without obstacles.
  Lowest lowestAlong(const Path& path, double step = 0.05) const;

  bool empty() const { return m_pixel.empty(); }
  int width() const { return m_pixel.width(); }
  int height() const { return m_pixel.height(); }

 private:
  Grid2D<std::uint8_t> m_blocked;
  Grid2D<float> m_pixel;
  bool m_anyBlocked = false;
};

}  // namespace bd
