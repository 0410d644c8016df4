// SPDX-License-Identifier: MIT
// The pipeline's field, blocks and fill stages for one goal (planner/bulldozer/stages.h,
// the same functions the planner runs), over a fresh per-map cache and the map as it is: what
// `bulldozer bulldoze` writes and the view renderer shows.
#pragma once

#include "planner/blocks/block_grid.h"
#include "planner/core/occupancy_grid.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"

namespace bd {

class PipelineObserver;

struct Bulldozed {
  GoalField field;       // F = a*E + b*sum G on demand (field.full() for every pixel)
  BlockGrid blocks;      // block means before the fill
  int goalNode = 0;      // the block graph node holding the goal
  FillResult fill;
  double fieldMs = 0.0, blocksMs = 0.0, fillMs = 0.0;
};

// Throws InputError for a bad block size or fill option. `observer` (optional) sees the state
// after each stage.
Bulldozed bulldoze(const OccupancyGrid& map, Point2 goal, int blockSize, Connectivity connectivity,
                   const FillOptions& fill, const FieldParameters& field = {},
                   PipelineObserver* observer = nullptr);

}  // namespace bd
