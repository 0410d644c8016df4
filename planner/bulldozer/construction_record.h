// SPDX-License-Identifier: MIT
// How the Bulldozer pipeline built the path after the fill, stage by stage, for teaching: the
// descent through the filled blocks, the search for a point inside each block, the Dijkstra
// detours, the shortcuts and the taut path. Recorded only when asked (Problem::record); normal
// planning records nothing. Plain value types; node ids as in BlockGrid (1-based).
#pragma once

#include <cstddef>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/geometry.h"
#include "planner/optimizers/optimizer_history.h"
#include "planner/paths/grid_dijkstra.h"
#include "planner/paths/shortcuts.h"

namespace bd {

// One neighbour of the node the descent stands on, with its filled value.
struct DescentNeighbour {
  int node = 0;
  double value = 0.0;
  bool enterable = false;  // passable (and, with geometric connectivity, in the start's component)
};

// One step of the descent: from `from` to the lowest enterable neighbour that is strictly lower,
// `to`; `to` = 0 when none is (the descent is stuck there).
struct DescentStep {
  int from = 0;
  double fromValue = 0.0;
  int to = 0;
  std::vector<DescentNeighbour> neighbours;  // every neighbour of `from`, ascending id
};

// The search for the point of lowest potential inside one block of the descent.
struct BlockSearch {
  int node = 0;            // the descent's node
  BlockGrid::Rect rect;    // its block's pixel rectangle
  bool found = false;      // false when the block offered no allowed pixel
  Point2 chosen;           // the point kept (when found)
  double value = 0.0;      // the potential there
  OptimizerHistory history;
};

// One Dijkstra search of a detour, in one window.
struct DetourWindow {
  CellWindow window;
  GridDijkstra::Outcome outcome = GridDijkstra::Outcome::NotFound;
  double cost = 0.0;           // when found, pixels
  double boundOutside = 0.0;   // the least cost of any path leaving the window (infinite: whole map)
  std::vector<Cell> expanded;  // the pixels expanded, in order (at most kMaxExpandedRecorded)
  std::size_t expandedCount = 0;  // all of them, also beyond the recorded ones
  static constexpr std::size_t kMaxExpandedRecorded = 200000;
};

// A segment between two consecutive points that was not kept straight as it was.
struct DetourRecord {
  int segment = 0;  // index of the segment among the joined points (0 = from the start)
  Point2 from, to;
  std::vector<DetourWindow> windows;  // the windows tried, growing, the last one accepted
  Path detour;                        // from `from` to `to`
  bool keptStraight = false;  // free but short of clearance, and no detour cost less
  Path rejected;  // keptStraight: the detour found, which cost more than the straight segment
};

// The taut-path stage (not in the paper; planner/paths/taut_path.h): the path as the shortcuts
// left it and as it was pulled taut in its corridor.
struct TautRecord {
  bool ran = false;  // false with --stages paper or --taut false
  Path before, after;
  int moves = 0;  // waypoints replaced by a shorter chain round the corners
  double lengthBefore = 0.0, lengthAfter = 0.0;  // px
};

struct ConstructionRecord {
  std::vector<DescentStep> descent;    // in order, the last one stuck or into the goal's block
  std::vector<BlockSearch> searches;   // one per block between the start's and the goal's
  std::vector<DetourRecord> detours;   // in the order of the segments
  std::vector<ShortcutDrop> shortcuts; // in the order they were dropped
  TautRecord taut;                     // after the shortcuts
  Path joined;   // start, the chosen points, goal: before detours
  Path detoured; // after detours, before shortcuts
};

}  // namespace bd
