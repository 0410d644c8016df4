// SPDX-License-Identifier: MIT
// Checks every planner runs before it searches: are start and goal valid on the (inflated) map, and
// are they in the same free component (then NoPath is known at once, without any search)?
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/planner.h"

namespace bd {

// A failed check: the status (StartInvalid, GoalInvalid or NoPath) and one sentence saying why.
struct CheckFailure {
  PlanStatus status = PlanStatus::NoPath;
  std::string message;
};

// Start and goal must lie inside the map and in a free pixel of `planningMap` (the inflated map).
// `originalMap` (may be null) only improves the message: "within the robot radius of an obstacle"
// instead of "in an obstacle".
std::optional<CheckFailure> checkEndpoints(const OccupancyGrid& planningMap, Point2 start,
                                           Point2 goal, const OccupancyGrid* originalMap = nullptr);

// Free-space components of a grid. Two free pixels are in the same component exactly when the
// 8-connected search without corner cutting (grid_dijkstra.h) can join them; a diagonal step there
// needs both side pixels free, so this is 4-connectivity.
class FreeComponents {
 public:
  FreeComponents() = default;
  explicit FreeComponents(const OccupancyGrid& grid);

  // 0 for a blocked or outside pixel, else the component's label (1-based).
  int label(Cell c) const { return m_labels.inBounds(c) ? m_labels(c) : 0; }
  int label(Point2 p) const { return label(cellOf(p)); }
  bool connected(Point2 a, Point2 b) const { return label(a) != 0 && label(a) == label(b); }
  int count() const { return m_count; }
  const Grid2D<int>& labels() const { return m_labels; }

 private:
  Grid2D<int> m_labels;
  int m_count = 0;
};

// NoPath with a message when start and goal are in different free components.
std::optional<CheckFailure> checkConnected(const FreeComponents& components, Point2 start,
                                           Point2 goal);

// Robot-radius inflation: a free pixel becomes blocked when its square lies less than
// `radiusMetres` (converted with the map's resolution) from the square of a blocked pixel
// (inflation.h), so every point of a path through free pixels keeps the radius. Unknown pixels
// count as blocked. radius <= 0 returns the map unchanged.
OccupancyGrid inflateForPlanning(const OccupancyGrid& map, double radiusMetres);

}  // namespace bd
