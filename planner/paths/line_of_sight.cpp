// SPDX-License-Identifier: MIT
#include "planner/paths/line_of_sight.h"

namespace bd {

bool visitSegmentCells(Point2 a, Point2 b, const std::function<bool(Cell)>& visit) {
  return forEachSegmentCell(a, b, [&](Cell c) { return visit(c); });
}

bool segmentFree(const OccupancyGrid& grid, Point2 a, Point2 b) {
  return forEachSegmentCell(a, b, [&](Cell c) { return grid.isFree(c); });
}

bool pathFree(const OccupancyGrid& grid, const Path& path) {
  if (path.size() == 1)
    return grid.isFree(cellOf(path.front()));
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!segmentFree(grid, path[i - 1], path[i]))
      return false;
  return true;
}

}  // namespace bd
