// SPDX-License-Identifier: MIT
#include "planner/tracking/clearance_map.h"

#include <algorithm>
#include <cmath>

#include "planner/map/distance_field.h"

namespace bd {

ClearanceMap::ClearanceMap(const OccupancyGrid& map) : m_distance(map.width(), map.height(), 0.f) {
  // The outside of the map is blocked: a tracked robot must not leave it.
  const Grid2D<double> squared = squaredCentreDistance(map, {true, MapBorder::Blocked});
  for (std::size_t i = 0; i < squared.data().size(); ++i)
    m_distance.data()[i] = static_cast<float>(std::sqrt(squared.data()[i]));
}

double ClearanceMap::at(Point2 p) const {
  const Cell c = cellOf(p);
  return m_distance.inBounds(c) ? m_distance(c) : 0.0;
}

double ClearanceMap::alongSegment(Point2 a, Point2 b, double step) const {
  const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
  double lowest = at(a);
  for (int i = 1; i <= n; ++i)
    lowest = std::min(lowest, at(a + (b - a) * (double(i) / n)));
  return lowest;
}

}  // namespace bd
