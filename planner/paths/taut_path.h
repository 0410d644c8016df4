// SPDX-License-Identifier: MIT
// A path pulled taut inside its own homotopy class: the shortest path that can be reached from it
// by sliding it through free space without jumping over an obstacle. It touches obstacle corners
// (the corners of blocked pixel squares) and is straight between them.
//
// The method ("triangle pulling"): for a waypoint p between its neighbours a and b, everything the
// two segments a-p-b can be slid onto lies in the triangle a, p, b. The shortest such path from a
// to b is the convex chain, on p's side, around the blocked squares inside the triangle (the
// convex hull of a, b and the blocked corners in the triangle, taken on p's side). Replacing a-p-b
// with that chain keeps the homotopy class (it never leaves the triangle) and shortens the path;
// repeated until no waypoint moves, the path is locally shortest, and a locally shortest path is
// the shortest of its homotopy class. The corners are taken a hair (kCornerOffsetPx) into the free
// pixel beside them, since a segment through a blocked square's corner is not free
// (line_of_sight.h), and every new segment is checked with segmentFree, so the free space is the
// planner's own: pixels of the inflated map, the radius exactly as the inflation measured it.
//
// With a clearance cost: where the two segments keep the wanted clearance, the pixels short of it
// count as blocked (the path stays comfortable); elsewhere a move is kept only when it costs no
// more than what it replaces, the shortcuts' rule, so the clearance is never traded for length.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/planner.h"
#include "planner/core/stop_condition.h"
#include "planner/paths/clearance_cost.h"
#include "planner/paths/corner_index.h"

namespace bd {

struct TautStats {
  double lengthBefore = 0.0;  // px
  double lengthAfter = 0.0;   // px
  int moves = 0;              // waypoints replaced by a shorter chain (or dropped)
  int rejected = 0;           // shorter chains refused (not free, or costing more clearance)
  int checks = 0;             // triangles examined
};

// How far into the free pixel beside a blocked corner a turning point is put, px.
inline constexpr double kCornerOffsetPx = 1e-5;

// The blocked corners a triangle is searched for (corner_index.h): of the map, and of the map with
// the pixels short of the cost's clearance blocked too. A planner that plans often on one map
// keeps them (MapCache); a missing one is built by the call that needs it.
struct TautCorners {
  const CornerIndex* map = nullptr;
  const CornerIndex* comfort = nullptr;
};
CornerIndex mapCornerIndex(const OccupancyGrid& map);
CornerIndex comfortCornerIndex(const OccupancyGrid& map, const ClearanceCost& cost);

// Pulls `path` (free on `map`, endpoints kept) taut in its homotopy class. `kinds` (optional, one
// per segment) is kept in step: a new segment is a Detour when a segment it replaces was one.
// `cost` (optional, active): the clearance rule above. `corners`: the indexes, when kept.
TautStats pullTaut(const OccupancyGrid& map, Path& path, std::vector<SegmentKind>* kinds = nullptr,
                   const StopCondition& stop = StopCondition::never(),
                   const ClearanceCost* cost = nullptr, const TautCorners& corners = {});

}  // namespace bd
