// SPDX-License-Identifier: MIT
// Where is the map too narrow for the robot? The narrowest passage on the widest way from start to
// goal: of all the ways through the free space, the one whose tightest spot is widest, and that
// spot (a max-min path, searched on the lattice of pixel centres, edge midpoints and corners, so an
// axis-aligned gap's width is exact).
#pragma once

#include <optional>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/planner.h"
#include "planner/paths/clearance.h"
#include "planner/core/stop_condition.h"

namespace bd {

// The tightest spot on the widest way from start to goal on `map` (as it is, not inflated).
// Clearances above capPx count as capPx (they do not matter for a robot that small). nullopt when
// start and goal are not joined by free space at all, or when stopped.
std::optional<NarrowPassage> narrowestPassage(const ClearanceField& clearance, Point2 start,
                                              Point2 goal, double capPx,
                                              const StopCondition& stop = StopCondition::never());

}  // namespace bd
