// SPDX-License-Identifier: MIT
// "Linear shortcuts": drop every waypoint whose two neighbours see each other through free space
// (line_of_sight.h), until no waypoint can be dropped. The endpoints always stay.
#pragma once

#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/paths/clearance_cost.h"
#include "planner/core/planner.h"
#include "planner/core/stop_condition.h"

namespace bd {

// A waypoint the shortcuts dropped: its neighbours `from` and `to` see each other.
struct ShortcutDrop {
  int pass = 0;     // 1-based pass over the path; 0: a consecutive duplicate, removed first
  Point2 dropped;
  Point2 from, to;
};

// Removes, pass after pass, each interior waypoint i whose neighbours path[i-1] and path[i+1] see
// each other. Also removes consecutive duplicates. `kinds` (optional, one per segment) is kept in
// step: a merged segment is Straight. With a clearance cost (optional), a waypoint goes only when
// the shortcut costs no more than the two segments it replaces, so a shortcut never trades the
// clearance away for length. `drops` (optional, for teaching) receives every waypoint removed, in
// order, with its neighbours at the time. Returns the number of waypoints removed.
std::size_t applyShortcuts(const OccupancyGrid& map, Path& path,
                           std::vector<SegmentKind>* kinds = nullptr,
                           const StopCondition& stop = StopCondition::never(),
                           const ClearanceCost* cost = nullptr,
                           std::vector<ShortcutDrop>* drops = nullptr);

// Greedy string pulling: from each kept waypoint, advance while the next waypoint is in sight.
// Used for the any-angle reference length (the 8-connected Dijkstra path shortened by sight).
Path stringPull(const OccupancyGrid& map, const Path& path);

}  // namespace bd
