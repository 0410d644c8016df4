// SPDX-License-Identifier: MIT
#include "planner/paths/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bd {

PathMetrics computePathMetrics(const OccupancyGrid& map, const Path& path) {
  return computePathMetrics(map, ClearanceField(map), path);
}

PathMetrics computePathMetrics(const OccupancyGrid& map, const ClearanceField& clearance,
                               const Path& path) {
  PathMetrics m;
  m.lengthPx = pathLength(path);
  m.lengthM = m.lengthPx * map.resolution();
  const ClearanceField::Lowest lowest = clearance.lowestAlong(path);
  m.minClearancePx = lowest.px;
  m.minClearanceM = lowest.px * map.resolution();
  m.minClearanceAt = lowest.where;

  Point2 prevDir{};
  bool havePrev = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Point2 d = path[i] - path[i - 1];
    if (d.norm() == 0.0)
      continue;
    if (havePrev) {
      double turn = std::atan2(d.y, d.x) - std::atan2(prevDir.y, prevDir.x);
      while (turn > std::numbers::pi)
        turn -= 2 * std::numbers::pi;
      while (turn < -std::numbers::pi)
        turn += 2 * std::numbers::pi;
      if (std::abs(turn) > 1e-6) {
        ++m.turns;
        m.totalTurningRad += std::abs(turn);
      }
    }
    prevDir = d;
    havePrev = true;
  }
  m.turningPerMetre = m.lengthM > 0.0 ? m.totalTurningRad / m.lengthM : 0.0;
  return m;
}

}  // namespace bd
